// Floquet analysis (analysis/floquet.h) of periodic systems whose exponents are known: a
// constant system in coordinates Q seen through a periodic change of coordinates X = T(psi) Q
// (the multiblade transformation of three blades and a support coordinate) has periodic
// matrices, and its characteristic exponents are the constant system's eigenvalues, with the
// frequencies that Q shows.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "rotorbeam/analysis/floquet.h"
#include "rotorbeam/analysis/multiblade.h"

namespace rotorbeam {
namespace {

constexpr int kBlades = 3, kSupport = 1, kN = kBlades + kSupport;
constexpr double kOmega = 10.0;  // [rad/s]

// A constant, damped, gyroscopic system in Q, with the frequencies `w` [rad/s].
struct Constant {
  Eigen::MatrixXd M, D, K;
};
Constant MakeConstant(const Eigen::Vector4d& w) {
  Constant q;
  q.M = Eigen::MatrixXd::Identity(kN, kN);
  q.M(0, 3) = q.M(3, 0) = 0.2;
  q.K = w.cwiseAbs2().asDiagonal();
  q.D = 0.02 * w.asDiagonal().toDenseMatrix();
  q.D(1, 2) = 0.5 * kOmega;  // gyroscopic coupling of the cyclic pair
  q.D(2, 1) = -0.5 * kOmega;
  return q;
}

// The same system in X = T(psi) Q at psi (the inverse of ToMultiblade's formulas).
struct Matrices {
  Eigen::MatrixXd M, D, K;
};
Matrices InX(const Constant& q, double psi) {
  const MultibladeTransform t = MakeMultibladeTransform(kBlades, 1, kSupport, psi);
  const Eigen::MatrixXd Ti = t.T.inverse();
  Matrices x;
  x.M = t.T * q.M * Ti;
  x.D = (t.T * q.D - 2 * kOmega * x.M * t.T_psi) * Ti;
  x.K = (t.T * q.K - kOmega * kOmega * x.M * t.T_psipsi - kOmega * x.D * t.T_psi) * Ti;
  return x;
}

PeriodicSystem Periodic(const Constant& q) {
  std::vector<Eigen::MatrixXd> M, D, K;
  for (int k = 0; k < 8; ++k) {
    const Matrices x = InX(q, 2 * std::numbers::pi * k / 8);
    M.push_back(x.M);
    D.push_back(x.D);
    K.push_back(x.K);
  }
  PeriodicSystem s;
  s.omega = kOmega;
  double beyond = 1;
  s.M = FourierSeries(M, 3, &beyond);
  EXPECT_LT(beyond, 1e-14);
  s.D = FourierSeries(D, 3, &beyond);
  EXPECT_LT(beyond, 1e-14);
  s.K = FourierSeries(K, 3, &beyond);
  EXPECT_LT(beyond, 1e-14);
  return s;
}

Eigen::VectorXcd ConstantEigenvalues(const Constant& q) {
  return SolveSecondOrderModes(q.M, q.D, q.K).lambda;
}

// The series through 8 samples reproduces the periodic matrices at any hub angle (they have
// harmonics up to 2) to round-off, and says where content lies beyond its order.
TEST(Floquet, FourierSeriesIsExactForTheHarmonicsItHolds) {
  const Constant q = MakeConstant(Eigen::Vector4d(3.0, 7.0, 9.0, 12.0));
  const PeriodicSystem s = Periodic(q);
  for (const double psi : {0.3, 1.7, 4.0}) {
    const Matrices x = InX(q, psi);
    EXPECT_LT((s.K(psi) - x.K).norm(), 1e-12 * x.K.norm()) << psi;
    EXPECT_LT((s.D(psi) - x.D).norm(), 1e-12 * x.D.norm()) << psi;
  }
  std::vector<Eigen::MatrixXd> five;  // a 5/rev content the series to 3/rev cannot hold
  for (int k = 0; k < 16; ++k) five.push_back(Eigen::MatrixXd::Constant(1, 1, std::cos(5 * 2 * std::numbers::pi * k / 16)));
  double beyond = 0;
  FourierSeries(five, 3, &beyond);
  EXPECT_GT(beyond, 0.9);
}

// The largest relative distance from each of `reference` to the nearest exponent.
double ExponentError(const Eigen::VectorXcd& reference, const FloquetResult& f) {
  double worst = 0;
  for (const std::complex<double>& l : reference) {
    double nearest = 1e300;
    for (const FloquetExponent& e : f.exponents) nearest = std::min(nearest, std::abs(e.lambda - l));
    worst = std::max(worst, nearest / std::abs(l));
  }
  return worst;
}

FloquetResult Solve(const Constant& q, int steps) {
  return SolveFloquet(
      Periodic(q), steps,
      [](double psi) -> Eigen::MatrixXd {
        return MakeMultibladeTransform(kBlades, 1, kSupport, psi).T.inverse();
      },
      Eigen::VectorXd::Ones(kN));
}

// The exponents, frequencies resolved, equal the constant system's eigenvalues: the Magnus
// integrator, the multipliers' logarithms and the harmonics seen in Q. Every coefficient turns
// here at 1/rev and 2/rev, and in the second system a mode at 9.3 per rev is coupled with the
// others (the estimate from the solution's rate picks the harmonic the steps alone could not
// reach); in the third all frequencies are shifted, so that the resolution does not depend on
// where Im ln(mu) / T falls. At 256 steps per revolution to 1e-7 (measured 8e-14, 8e-9,
// 1e-11); and the integrator is of sixth order: halving the steps from 256 to 128 makes the
// error 64 times larger (measured 64.2 and 64.2, held above 40) where it is above round-off.
TEST(Floquet, ExponentsOfASystemPeriodicByACoordinateChangeAreItsConstantEigenvalues) {
  for (const Eigen::Vector4d& w : {Eigen::Vector4d(3.0, 7.0, 9.0, 12.0),
                                   Eigen::Vector4d(3.0, 7.0, 93.0, 12.0),
                                   Eigen::Vector4d(13.0, 27.0, 49.0, 62.0)}) {
    const Constant q = MakeConstant(w);
    const Eigen::VectorXcd reference = ConstantEigenvalues(q);
    const FloquetResult f = Solve(q, 256), coarse = Solve(q, 128);
    ASSERT_TRUE(f.ok) << f.message;
    ASSERT_EQ(f.exponents.size(), 2u * kN);
    EXPECT_EQ(f.unresolved, 0);
    const double error = ExponentError(reference, f), coarse_error = ExponentError(reference, coarse);
    EXPECT_LT(error, 1e-7) << w.transpose();
    if (coarse_error > 1e-10) {
      EXPECT_GT(coarse_error / error, 40.0) << w.transpose();
    }
  }
}

// A mode that decays by more than 1e8 over a revolution is left out and counted, the others
// kept.
TEST(Floquet, AModeDecayingFasterThanItsMultiplierResolvesIsLeftOut) {
  Constant q = MakeConstant(Eigen::Vector4d(3.0, 7.0, 9.0, 12.0));
  q.D(3, 3) = 80.0;  // the support coordinate overdamped: lambda near -1.8 and -78 1/s
  const FloquetResult f = Solve(q, 64);
  ASSERT_TRUE(f.ok) << f.message;
  EXPECT_GT(f.unresolved, 0);
  EXPECT_EQ(f.exponents.size() + f.unresolved, 2u * kN);
  for (const FloquetExponent& e : f.exponents) EXPECT_GT(e.lambda.real(), -18.4 * kOmega / (2 * std::numbers::pi));
}

}  // namespace
}  // namespace rotorbeam
