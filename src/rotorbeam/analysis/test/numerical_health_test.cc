// Numerical health and plausibility checks: the mass-matrix condition estimate against the
// dense eigenvalues of the same matrix; a warning for a section property changing by more than
// 1e3 between stations (a stiffness jump of more than 1e6 also costs digits), a badly
// conditioned mass matrix, an angle beyond a full turn, a tip speed above Mach 1 and a blade
// without torsional inertia; and none for the example cases (real blades).

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/numerical_health.h"
#include "rotorbeam/io/case_reader.h"
#include "support/test_cases.h"
#include "support/source_dir.h"

namespace rotorbeam {
namespace {

// The reference: cond_2 = lambda_max / lambda_min of the Jacobi-scaled mass matrix from the
// dense symmetric eigensolver.
double DenseMassCondition(const Model& m) {
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.free_dofs());
  const Eigen::MatrixXd M(Linearize(m, z, SteadyDrive(m, 0.0)).M);
  const Eigen::VectorXd s = M.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = s.asDiagonal() * M * s.asDiagonal();
  const Eigen::VectorXd lambda =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scaled).eigenvalues();
  return lambda.maxCoeff() / lambda.minCoeff();
}

bool Mentions(const std::vector<std::string>& warnings, const std::string& text) {
  for (const std::string& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(NumericalHealth, MassConditionEstimateMatchesTheDenseEigenvalues) {
  for (const Case& c : {testing::GeneralBladeCase(), testing::UniformBeamCase({})}) {
    const Model m = BuildModel(c);
    const double exact = DenseMassCondition(m);
    const double estimate = EstimateMassCondition(m);
    EXPECT_LE(estimate, exact * (1 + 1e-9));  // Rayleigh quotients bound it from below
    EXPECT_GE(estimate, 0.9 * exact) << "exact " << exact;
  }
}

TEST(NumericalHealth, AStiffnessJumpOfMoreThanAMillionWarnsNamingBothStations) {
  testing::UniformBeam b;
  b.elements = 4;
  Case c = testing::UniformBeamCase(b);
  ASSERT_EQ(c.blade.sections.size(), 2u);
  c.blade.sections[1].GJ = c.blade.sections[0].GJ * 2e6;
  const std::vector<std::string> w = CheckNumericalHealth(c, BuildModel(c));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(Mentions(w, "blade.sections[1].GJ = 2e+10 and blade.sections[0].GJ = 10000"))
      << w[0];
  EXPECT_TRUE(Mentions(w, "factor of 2e+06")) << w[0];

  EXPECT_TRUE(Mentions(w, "costs digits")) << w[0];

  c.blade.sections[1].GJ = c.blade.sections[0].GJ * 5e2;  // under the limit
  c.blade.sections[1].EA = c.blade.sections[0].EA / 5e2;  // both directions
  EXPECT_TRUE(CheckNumericalHealth(c, BuildModel(c)).empty());
  c.blade.sections[1].EA = c.blade.sections[0].EA / 2e6;
  EXPECT_TRUE(Mentions(CheckNumericalHealth(c, BuildModel(c)), "blade.sections[1].EA"));
}

TEST(NumericalHealth, APropertyChangingByMoreThanAThousandBetweenStationsWarns) {
  testing::UniformBeam b;
  b.elements = 4;
  Case c = testing::UniformBeamCase(b);
  c.blade.sections[1].I00 = c.blade.sections[0].I00 * 2e3;  // kg/m entered as g/m, say
  c.blade.sections[1].GJ = c.blade.sections[0].GJ / 5e5;    // under 1e6: a slip, no digits lost
  const std::vector<std::string> w = CheckNumericalHealth(c, BuildModel(c));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_TRUE(Mentions(w, "blade.sections[1].I00 = 2000 and blade.sections[0].I00 = 1 differ "
                          "by a factor of 2e+03 (more than 1000): a unit slip?"))
      << w[0];
  EXPECT_TRUE(Mentions(w, "blade.sections[1].GJ = 0.02 and blade.sections[0].GJ = 10000"));
  EXPECT_FALSE(Mentions(w, "costs digits"));
}

// A changed blade is checked too: its own warnings name it and its change, the others'
// (the common blade's) are said once.
TEST(NumericalHealth, AChangedBladeIsCheckedAndNamed) {
  testing::UniformBeam b;
  b.elements = 4;
  Case c = testing::UniformBeamCase(b);
  c.rotor.blades = 3;
  Case slip = c;
  slip.blade.sections[1].I00 = slip.blade.sections[0].I00 * 2e3;
  c.blade_changes = {{1, {{"blade.sections[1].I00", "2000"}}}};
  c.changed_blades = {slip};
  const std::vector<std::string> w = CheckNumericalHealth(c, BuildModel(c));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(Mentions(w, "blade 2 (rotor.blade_changes[0]): blade.sections[1].I00 = 2000")) << w[0];
}

TEST(NumericalHealth, AJumpAtOneStationIsOnlyCheckedForItsCostInDigits) {
  // A quasi-rigid cuff beside a flexible blade (cases/propeller_moment.yaml has one): two
  // stations at one s, the mass 1e5 and the stiffness 1e5 times the blade's.
  testing::UniformBeam b;
  b.elements = 4;
  Case c = testing::UniformBeamCase(b);
  SectionStation cuff = c.blade.sections[1];
  cuff.s = 0.5;
  c.blade.sections.insert(c.blade.sections.begin() + 1, cuff);
  c.blade.sections.insert(c.blade.sections.begin() + 1, c.blade.sections[0]);
  c.blade.sections[1].s = 0.5;
  for (size_t i = 2; i < 4; ++i) {
    c.blade.sections[i].I00 *= 1e5;
    c.blade.sections[i].I20 *= 1e5;
    c.blade.sections[i].I02 *= 1e5;
    c.blade.sections[i].GJ *= 1e5;
  }
  EXPECT_TRUE(CheckNumericalHealth(c, BuildModel(c)).empty());
  c.blade.sections[2].EA *= 2e6;
  c.blade.sections[3].EA *= 2e6;
  const std::vector<std::string> w = CheckNumericalHealth(c, BuildModel(c));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(Mentions(w, "blade.sections[2].EA")) << w[0];
  EXPECT_TRUE(Mentions(w, "costs digits")) << w[0];
}

TEST(NumericalHealth, AnAngleBeyondAFullTurnWarnsNamingItsKey) {
  Case c = testing::GeneralBladeCase();
  ASSERT_EQ(c.root[2].kind, RootStep::Kind::rotate);
  EXPECT_TRUE(CheckNumericalHealth(c, BuildModel(c)).empty());
  c.root[2].angle_deg = 400.0;
  c.blade.axis[1].twist_deg = -720.5;
  c.blade.axis[2].twist_deg = 360.0;  // a full turn is still plausible
  const std::vector<std::string> w = CheckNumericalHealth(c, BuildModel(c));
  ASSERT_EQ(w.size(), 2u) << w[0];
  EXPECT_TRUE(Mentions(w, "root[2].angle_deg = 400 degrees is more than a full turn (beyond "
                          "+-360)"))
      << w[0];
  EXPECT_TRUE(Mentions(w, "blade.axis[1].twist_deg = -720.5 degrees")) << w[1];
}

TEST(NumericalHealth, ATipSpeedAboveMachOneWarns) {
  // R = 0.3 m of root offset + 2 m of axis, coned by 3 degrees, drooped and swept at the tip:
  // 2.299 m.
  Case c = testing::GeneralBladeCase(140.0);
  EXPECT_TRUE(CheckNumericalHealth(c, BuildModel(c)).empty());  // 322 m/s
  c.rotor.omega = 150.0;                                         // 345 m/s
  const std::vector<std::string> w = CheckNumericalHealth(c, BuildModel(c));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(Mentions(w, "rotor.omega = 150 rad/s gives a tip speed omega * R = 344.8 m/s "
                          "(R = 2.299 m), above Mach 1 (340 m/s): an rpm entered as rad/s?"))
      << w[0];
  // The profile of a spin-up is checked too.
  c.rotor.omega = 0.0;
  c.rotor.omega_profile.type = OmegaProfile::Type::smooth_ramp;
  c.rotor.omega_profile.omega = 300.0;
  c.rotor.omega_profile.duration = 1.0;
  EXPECT_TRUE(Mentions(CheckNumericalHealth(c, BuildModel(c)), "rotor.omega_profile.omega = 300"));
}

TEST(NumericalHealth, ABladeWithoutTorsionalInertiaWarns) {
  testing::UniformBeam b;
  b.elements = 4;
  b.I20 = b.I02 = 0.0;
  const Case c = testing::UniformBeamCase(b);
  EXPECT_TRUE(Mentions(CheckNumericalHealth(c, BuildModel(c)),
                       "blade.sections: I20 + I02 = 0 at every station while GJ > 0: the blade "
                       "has no torsional inertia, so its torsion modes vanish from the table"));
}

TEST(NumericalHealth, ABadlyConditionedMassMatrixWarns) {
  // All of a section's mass at one point 0.1 m ahead of the axis (I10^2 = I00 I20, I02 = 0,
  // at the reader's realizability limit): a flap motion -0.1 times the twist moves no mass, so
  // M is singular to round-off.
  testing::UniformBeam b;
  b.elements = 4;
  Case c = testing::UniformBeamCase(b);
  for (SectionStation& st : c.blade.sections) {
    st.I00 = 1.0;
    st.I10 = 0.1;
    st.I20 = 0.01;
    st.I02 = 0.0;
  }
  const Model m = BuildModel(c);
  const double reference = DenseMassCondition(m);
  ASSERT_TRUE(!(reference > 0) || reference > 1e12) << reference;  // the reference says so
  const std::vector<std::string> w = CheckNumericalHealth(c, m);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(Mentions(w, "the mass matrix (at rest) is")) << w[0];

  // Half the mass there, half on the axis: healthy.
  for (SectionStation& st : c.blade.sections) st.I00 = 2.0;
  EXPECT_TRUE(CheckNumericalHealth(c, BuildModel(c)).empty());
}

TEST(NumericalHealth, TheExampleCasesAreHealthy) {
  const std::filesystem::path cases = testing::SourcePath("cases");
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(cases)) {
    if (entry.path().extension() != ".yaml") continue;
    const Case c = ReadCaseFile(entry.path().string());
    const std::vector<std::string> w = CheckNumericalHealth(c, BuildModel(c));
    EXPECT_TRUE(w.empty()) << entry.path() << ": " << (w.empty() ? "" : w[0]);
    ++count;
  }
  EXPECT_GE(count, 5);
}

}  // namespace
}  // namespace rotorbeam
