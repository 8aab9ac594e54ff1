// Articulated blades: the rigid flap and lag modes of a uniform blade on a hinge with offset
// against the classical results, with and without hinge springs; and N blades on one hub.
//
// Reference (e.g. Johnson, Helicopter Theory, ch. 9; Bramwell's Helicopter Dynamics): a
// uniform rigid blade of mass m per length from the hinge at e R to the tip R, spinning at
// Omega, has the flap and lag frequencies (rotating frame)
//   nu_flap^2 = 1 + 3 e / (2 (1 - e)) + k_flap / (I_b Omega^2)
//   nu_lag^2  =     3 e / (2 (1 - e)) + k_lag  / (I_b Omega^2),   I_b = m (R - e R)^3 / 3.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/modes.h"
#include "support/test_cases.h"

namespace rotorbeam {
namespace {

constexpr double kOmega = 30.0, kE = testing::RigidArticulated::e;

Case RigidArticulatedCase(double k_flap, double k_lag) {
  return testing::RigidArticulatedCase(kOmega, k_flap, k_lag);
}

double HingeInertia() { return testing::RigidArticulated::HingeInertia(); }

// The rigid modes' per-rev frequencies by their largest energy fraction.
void RigidFrequencies(const Case& c, double* nu_flap, double* nu_lag) {
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, kOmega);
  ASSERT_TRUE(eq.converged) << eq.message;
  const ModesResult modes = SolveModes(m, eq.q, kOmega, 4);
  ASSERT_TRUE(modes.ok) << modes.message;
  const double rev_hz = kOmega / (2 * std::numbers::pi);
  *nu_flap = *nu_lag = -1;
  for (const Mode& mode : modes.modes) {
    if (!mode.rigid) continue;
    double& nu = mode.energy.flap > mode.energy.lag ? *nu_flap : *nu_lag;
    if (nu < 0) nu = mode.frequency_hz / rev_hz;
  }
}

TEST(ArticulatedBlade, RigidFlapAndLagFrequenciesMatchTheHingeOffsetFormulas) {
  double nu_flap, nu_lag;
  RigidFrequencies(RigidArticulatedCase(0.0, 0.0), &nu_flap, &nu_lag);
  const double offset = 1.5 * kE / (1 - kE);
  // the section rotary inertia (I20, I02 = 1e-3 kg m) adds ~2e-5 to the blade's inertia
  EXPECT_NEAR(nu_flap, std::sqrt(1 + offset), 1e-4 * std::sqrt(1 + offset));
  EXPECT_NEAR(nu_lag, std::sqrt(offset), 1e-4 * std::sqrt(offset));
}

TEST(ArticulatedBlade, HingeSpringsAddTheirStiffnessOverTheBladeInertia) {
  const double I_b = HingeInertia(), w2 = kOmega * kOmega;
  const double k_flap = 0.3 * I_b * w2, k_lag = 0.6 * I_b * w2;
  double nu_flap, nu_lag;
  RigidFrequencies(RigidArticulatedCase(k_flap, k_lag), &nu_flap, &nu_lag);
  const double offset = 1.5 * kE / (1 - kE);
  const double flap = std::sqrt(1 + offset + 0.3), lag = std::sqrt(offset + 0.6);
  EXPECT_NEAR(nu_flap, flap, 1e-4 * flap);
  EXPECT_NEAR(nu_lag, lag, 1e-4 * lag);
}

// At rest, with neither springs nor gravity, each free hinge's equation is I beta'' = 0: a
// double root lambda = 0 with one eigenvector, the hinge's own rotation. So one
// zero-frequency rigid mode per hinge, each with its hinge alone (the two together are the
// null space of K, which one Krylov vector per distinct eigenvalue would not separate).
TEST(ArticulatedBlade, AtRestEachFreeHingeHasOneZeroFrequencyMode) {
  const Case c = testing::RigidArticulatedCase(0.0, 0.0, 0.0);
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, 0.0);
  ASSERT_TRUE(eq.converged) << eq.message;
  const ModesResult modes = SolveModes(m, eq.q, 0.0, 4);
  ASSERT_TRUE(modes.ok) << modes.message;
  int zero = 0, hinges = 0;
  for (const Mode& mode : modes.modes) {
    if (mode.frequency_hz != 0.0) continue;
    ++zero;
    EXPECT_TRUE(mode.rigid);
    EXPECT_EQ(mode.damping_ratio, 0.0);
    for (int j = 0; j < m.hinge_count(); ++j) {
      // 1 at its hinge, the other hinge and the (stiff, unloaded) blade at round-off
      if (std::abs(mode.shape(m.HingeIndex(j)) - 1.0) < 1e-9) hinges |= 1 << j;
      else EXPECT_LT(std::abs(mode.shape(m.HingeIndex(j))), 1e-9);
    }
    EXPECT_LT(mode.shape.head(m.flexible_dofs()).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_EQ(zero, 2);
  EXPECT_EQ(hinges, 0b11) << "one mode per hinge";
}

TEST(ArticulatedBlade, FourBladesGiveFourCopiesOfEachSingleBladeFrequency) {
  // The flexible articulated blade with gravity along the shaft (each blade cones under it).
  Case c = testing::ArticulatedBladeCase(40.0);
  const Model one = BuildModel(c);
  const std::vector<EquilibriumResult> eq1 = SolveRotorEquilibrium(one, 40.0);
  ASSERT_TRUE(eq1.back().converged) << eq1.back().message;
  const ModesResult m1 = SolveRotorModes(one, {eq1[0].q}, 40.0, 6);
  ASSERT_TRUE(m1.ok) << m1.message;

  c.rotor.blades = 4;
  const Model four = BuildModel(c);
  const std::vector<EquilibriumResult> eq4 = SolveRotorEquilibrium(four, 40.0);
  ASSERT_EQ(eq4.size(), 4u);
  std::vector<Eigen::VectorXd> q;
  for (const EquilibriumResult& e : eq4) {
    ASSERT_TRUE(e.converged) << e.message;
    q.push_back(e.q);
  }
  const ModesResult m4 = SolveRotorModes(four, q, 40.0, 6);
  ASSERT_TRUE(m4.ok) << m4.message;
  ASSERT_EQ(m4.modes.size(), 4 * m1.modes.size());
  for (size_t k = 0; k < m1.modes.size(); ++k) {
    const double f = m1.modes[k].frequency_hz;
    int blades = 0;
    for (size_t i = 4 * k; i < 4 * k + 4; ++i) {
      // the same equations at another azimuth: equal to round-off of the eigen-solver
      EXPECT_NEAR(m4.modes[i].frequency_hz, f, 1e-8 * f);
      blades |= 1 << m4.modes[i].blade;
    }
    EXPECT_EQ(blades, 0b1111) << "each copy belongs to another blade";
  }
}

}  // namespace
}  // namespace rotorbeam
