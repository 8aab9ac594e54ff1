// Structural damping D_ff (model.structural_damping) in the eigen-analysis of a cantilever at
// rest (no gyroscopic terms): modal damping gives each of the lowest clamped modes its ratio
// and the others none; stiffness-proportional damping D = beta K gives zeta_i = beta w_i / 2.

#include <gtest/gtest.h>

#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/modes.h"
#include "support/test_cases.h"

namespace rotorbeam {
namespace {

ModesResult CantileverModes(const StructuralDampingSpec& d) {
  Case c = testing::UniformBeamCase(testing::SlenderCantilever(12));
  c.model.structural_damping = d;
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, 0.0);
  EXPECT_TRUE(eq.converged);
  ModesResult modes = SolveModes(m, eq.q, 0.0, 4);
  EXPECT_TRUE(modes.ok) << modes.message;
  return modes;
}

TEST(StructuralDamping, ModalRatiosGoToTheLowestModesAndNoneToTheOthers) {
  StructuralDampingSpec d;
  d.type = StructuralDampingSpec::Type::modal;
  d.ratios = {0.01, 0.03, 0.05};
  const ModesResult m = CantileverModes(d);
  ASSERT_EQ(m.modes.size(), 4u);
  // exact in the discrete model (D diagonal in its modes) up to the eigen-solver tolerance
  // (1e-10 on the Arnoldi residual) and the entries of D below 1e-14 of its largest: 1e-6
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(m.modes[i].damping_ratio, d.ratios[i], 1e-6);
  EXPECT_NEAR(m.modes[3].damping_ratio, 0.0, 1e-6);
}

TEST(StructuralDamping, StiffnessProportionalDampingGrowsWithFrequency) {
  StructuralDampingSpec d;
  d.type = StructuralDampingSpec::Type::stiffness_proportional;
  d.beta = 2e-4;
  const ModesResult m = CantileverModes(d);
  for (const Mode& mode : m.modes) {
    // zeta = beta w_n / 2 with the undamped w_n = |lambda|
    EXPECT_NEAR(mode.damping_ratio, 0.5 * d.beta * std::abs(mode.lambda), 1e-8);
  }
}

}  // namespace
}  // namespace rotorbeam
