// The coupled rotor against Coleman's theory of ground resonance: four blades on lag hinges
// (a stiff beam each, rigid to 1e-7 at these frequencies) on a hub supported in x and y, at
// constant speed. rotorbeam's rotor linearized about its steady state (EvaluateRotor), taken
// to multiblade coordinates (multiblade.h), against the same transformation of the classical
// equations derived independently (reference/ground_resonance.h): the transformed systems
// are time invariant and their eigenvalues (the lag and support modes in the non-rotating
// frame) agree over a speed range through the unstable one.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <vector>

#include "reference/ground_resonance.h"
#include "rotorbeam/analysis/multiblade.h"
#include "rotorbeam/analysis/rotor_system.h"
#include "support/test_cases.h"

namespace rotorbeam {
namespace {

constexpr double kHinge = 0.3, kLength = 4.0, kMassPerLength = 10.0;

// The rotor of the reference, and the same as a rotorbeam case.
GroundResonanceRotor Reference(double c_zeta, double c_support) {
  GroundResonanceRotor r;
  r.blades = 4;
  r.e = kHinge;
  r.m_b = kMassPerLength * kLength;
  r.S = kMassPerLength * kLength * kLength / 2;
  r.I = kMassPerLength * kLength * kLength * kLength / 3;
  r.c_zeta = c_zeta;
  r.M_s = 400.0;
  r.k_x = 4.0e5;
  r.k_y = 3.0e5;
  r.c_x = r.c_y = c_support;
  return r;
}

Case RotorbeamCase(const GroundResonanceRotor& r) {
  testing::UniformBeam b;
  b.length = kLength;
  b.I00 = kMassPerLength;
  b.EA = 1e13;
  b.EI_flap = b.EI_lag = 1e12;
  b.GJ = 1e10;
  b.I20 = b.I02 = 1e-9;  // the sections' own lag inertia, 4e-9 kg m^2 of I = 213 kg m^2
  b.elements = 4;
  Case c = testing::UniformBeamCase(b);
  c.rotor.blades = r.blades;
  c.root = {testing::Offset(r.e), testing::Hinge(HingeAxis::lag, r.k_zeta, r.c_zeta)};
  c.support = {{SupportDirection::x, r.M_s, r.k_x, r.c_x}, {SupportDirection::y, r.M_s, r.k_y, r.c_y}};
  return c;
}

struct Multiblade {
  MultibladeSystem system;
  Eigen::VectorXcd eigenvalues;
};

// rotorbeam's rotor at speed omega about its steady state, at hub angle psi, in multiblade
// coordinates.
Multiblade RotorbeamMultiblade(const Model& model, double omega, double psi) {
  BladeDrive hub;
  hub.omega = omega;
  hub.azimuth = psi;
  const RotorStatic st = SolveRotorSteadyState(model, hub, {}).rotor;
  EXPECT_TRUE(st.converged) << st.message;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(st.Z.size());
  const RotorEvaluation e = EvaluateRotor(model, st.Z, zero, zero, hub, Jacobians::all);
  Multiblade out;
  out.system = ToMultiblade(Eigen::MatrixXd(e.M), Eigen::MatrixXd(e.D), Eigen::MatrixXd(e.K),
                            model.blade_count(), model.free_dofs(), model.support_count(), psi,
                            omega);
  out.eigenvalues = SecondOrderEigenvalues(out.system.M, out.system.D, out.system.K);
  return out;
}

Multiblade ReferenceMultiblade(const GroundResonanceRotor& r, double omega, double psi) {
  const GroundResonanceMatrices g = GroundResonanceEquations(r, psi, omega);
  Multiblade out;
  out.system = ToMultiblade(g.M, g.D, g.K, r.blades, 1, 2, psi, omega);
  out.eigenvalues = SecondOrderEigenvalues(out.system.M, out.system.D, out.system.K);
  return out;
}

// The largest relative distance from a reference eigenvalue to the nearest of rotorbeam's.
double EigenvalueError(const Eigen::VectorXcd& reference, const Eigen::VectorXcd& ours) {
  double worst = 0;
  for (const std::complex<double>& l : reference) {
    double nearest = 1e300;
    for (const std::complex<double>& x : ours) nearest = std::min(nearest, std::abs(x - l));
    worst = std::max(worst, nearest / std::abs(l));
  }
  return worst;
}

// The largest real part among the eigenvalues below `limit` in magnitude [rad/s]: the rotor's
// modes, not the stiff blades' elastic ones (above 6e4 rad/s).
double LargestRealPart(const Eigen::VectorXcd& l, double limit = 1e3) {
  double m = -1e300;
  for (const std::complex<double>& x : l)
    if (std::abs(x) < limit) m = std::max(m, x.real());
  return m;
}

// In multiblade coordinates both systems have constant coefficients: the same at another hub
// angle (to round-off; the reference's exactly as the transformation's definition demands,
// rotorbeam's through its blade-support coupling blocks turning with each blade).
TEST(GroundResonance, MultibladeCoordinatesMakeTheRotorTimeInvariant) {
  const GroundResonanceRotor r = Reference(300.0, 1000.0);
  const Model model = BuildModel(RotorbeamCase(r));
  const double omega = 40.0;
  for (const auto& [a, b] :
       {std::pair{ReferenceMultiblade(r, omega, 0.0), ReferenceMultiblade(r, omega, 0.4)},
        std::pair{RotorbeamMultiblade(model, omega, 0.0), RotorbeamMultiblade(model, omega, 0.4)}}) {
    EXPECT_LT((a.system.M - b.system.M).norm(), 1e-10 * a.system.M.norm());
    EXPECT_LT((a.system.D - b.system.D).norm(), 1e-10 * a.system.D.norm());
    EXPECT_LT((a.system.K - b.system.K).norm(), 1e-10 * a.system.K.norm());
  }
}

// Over 20 to 60 rad/s, through the crossing of the regressing lag mode (1 - nu) Omega with
// the support's modes (27 and 23 rad/s): the reference's eigenvalues (2 (N + 2) = 12) among
// rotorbeam's to 1e-6 relative, and rotorbeam has no other mode below 1000 rad/s; so the two
// are unstable at the same speeds with the same growth rate. With the dampers (lag 300
// N m s/rad, support 1000 N s/m, too weak) and without, each has an unstable range through
// the crossing and is stable (undamped: neutral) at 20 and 60 rad/s. The largest difference
// measured is 5.9e-8: the blades' elasticity (their lowest bending frequency is ~2500 times
// the lag and support frequencies) and round-off.
TEST(GroundResonance, EigenvaluesMatchColemansEquationsOverTheSpeedRange) {
  for (const double damping : {1.0, 0.0}) {  // with the dampers, and without
    const GroundResonanceRotor r = Reference(300.0 * damping, 1000.0 * damping);
    const Model model = BuildModel(RotorbeamCase(r));
    int unstable = 0;
    for (const double omega : {20.0, 30.0, 34.0, 38.0, 42.0, 50.0, 60.0}) {
      const Eigen::VectorXcd reference = ReferenceMultiblade(r, omega, 0.0).eigenvalues;
      const Eigen::VectorXcd ours = RotorbeamMultiblade(model, omega, 0.0).eigenvalues;
      EXPECT_LT(EigenvalueError(reference, ours), 1e-6) << "omega " << omega << ", damping " << damping;
      int below = 0;
      for (const std::complex<double>& x : ours) below += std::abs(x) < 1e3;
      EXPECT_EQ(below, reference.size()) << omega;
      const double growth = LargestRealPart(reference);
      const double scale = reference.cwiseAbs().maxCoeff();  // [1/s]
      EXPECT_NEAR(LargestRealPart(ours), growth, 1e-6 * scale) << omega;
      unstable += growth > 1e-3 * scale;
      if (omega == 20.0 || omega == 60.0) {  // stable, or neutral undamped (round-off)
        EXPECT_LT(growth, 1e-10 * scale) << omega << ", damping " << damping;
      }
    }
    EXPECT_GT(unstable, 0) << "damping " << damping << ": no unstable range";
  }
}

}  // namespace
}  // namespace rotorbeam
