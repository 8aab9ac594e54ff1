// Multiblade coordinates (multiblade.h) against their definition: Q = T^-1 Z is the
// collective q_0 = (1/N) sum z_b, the cyclic q_mc, q_ms = (2/N) sum z_b cos, sin(m psi_b) and
// the differential q_d = (1/N) sum z_b (-1)^b, the support's coordinates unchanged; T's
// derivatives by psi against central differences; the eigenvalues against a system with
// known roots.

#include "rotorbeam/analysis/multiblade.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

namespace rotorbeam {
namespace {

TEST(Multiblade, TheCoordinatesAreTheirDefinitionForThreeFourAndFiveBlades) {
  const int per_blade = 2, support = 3;
  const double psi = 0.37;
  for (int N : {3, 4, 5}) {
    const MultibladeTransform t = MakeMultibladeTransform(N, per_blade, support, psi);
    const int n = N * per_blade + support;
    Eigen::VectorXd Z(n);
    for (int i = 0; i < n; ++i) Z(i) = std::sin(1.3 * i + 0.2) + 0.1 * i;
    const Eigen::VectorXd Q = t.T.partialPivLu().solve(Z);
    for (int m = 0; m < N; ++m) {
      const MultibladeCoordinate c = MultibladeCoordinateOf(N, m);
      for (int k = 0; k < per_blade; ++k) {
        double q = 0;
        for (int b = 0; b < N; ++b) {
          const double a = c.order * (psi + 2 * std::numbers::pi * b / N);
          const double f = c.order == 0              ? 1.0 / N
                           : 2 * c.order == N        ? (b % 2 == 0 ? 1.0 : -1.0) / N
                           : c.sine                  ? 2.0 / N * std::sin(a)
                                                     : 2.0 / N * std::cos(a);
          q += f * Z(b * per_blade + k);
        }
        EXPECT_NEAR(Q(m * per_blade + k), q, 1e-13) << N << " " << m << " " << k;
      }
    }
    EXPECT_LT((Q.tail(support) - Z.tail(support)).norm(), 1e-14);
    // derivatives by psi: central differences, truncation h^2/6 |T'''| ~ 1e-11
    const double h = 1e-5;
    const MultibladeTransform p = MakeMultibladeTransform(N, per_blade, support, psi + h);
    const MultibladeTransform m = MakeMultibladeTransform(N, per_blade, support, psi - h);
    EXPECT_LT((t.T_psi - (p.T - m.T) / (2 * h)).norm(), 1e-9) << N;
    EXPECT_LT((t.T_psipsi - (p.T_psi - m.T_psi) / (2 * h)).norm(), 1e-9) << N;
  }
}

TEST(Multiblade, CoordinatesOfFourBladesAreCollectiveCyclicAndDifferential) {
  EXPECT_EQ(MultibladeCoordinateOf(4, 0).order, 0);
  EXPECT_EQ(MultibladeCoordinateOf(4, 1).order, 1);
  EXPECT_FALSE(MultibladeCoordinateOf(4, 1).sine);
  EXPECT_TRUE(MultibladeCoordinateOf(4, 2).sine);
  EXPECT_EQ(MultibladeCoordinateOf(4, 3).order, 2);
  EXPECT_EQ(MultibladeCoordinateOf(5, 4).order, 2);
  EXPECT_TRUE(MultibladeCoordinateOf(5, 4).sine);
}

// Two uncoupled damped oscillators, m x'' + c x' + k x = 0: roots -c/2m +- i sqrt(k/m - (c/2m)^2).
TEST(Multiblade, SecondOrderModesAreTheOscillatorsRoots) {
  Eigen::MatrixXd M = Eigen::Vector2d(2.0, 1e-3).asDiagonal(), D = Eigen::Vector2d(0.4, 0.0).asDiagonal(),
                  K = Eigen::Vector2d(50.0, 1e9).asDiagonal();
  const Eigen::VectorXcd l = SolveSecondOrderModes(M, D, K).lambda;
  const std::complex<double> low(-0.1, std::sqrt(25.0 - 0.01)), high(0, std::sqrt(1e12));
  int found = 0;
  for (const std::complex<double>& x : l) {
    found += std::abs(x - low) < 1e-12 * std::abs(low) || std::abs(x - std::conj(low)) < 1e-12 * std::abs(low);
    found += std::abs(std::abs(x) - std::abs(high)) < 1e-9 * std::abs(high);
  }
  EXPECT_EQ(found, 4);
}

}  // namespace
}  // namespace rotorbeam
