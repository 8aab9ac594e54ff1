// Campbell sweeps: branches keep their identity through a crossing, the paper's torsion
// branch rises as the propeller moment says, per-rev values and labels are right.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "reference/rotating_cantilever.h"
#include "rotorbeam/analysis/campbell.h"
#include "rotorbeam/io/case_reader.h"
#include "rotorbeam/report/result_json.h"
#include "support/test_cases.h"
#include "support/source_dir.h"

namespace rotorbeam {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

std::vector<double> Speeds(double stop, int count) {
  std::vector<double> w(count);
  for (int i = 0; i < count; ++i) w[i] = stop * i / (count - 1);
  return w;
}

const CampbellBranch* Find(const CampbellResult& r, const std::string& label) {
  for (const CampbellBranch& b : r.branches)
    if (b.label == label) return &b;
  return nullptr;
}

// A flat section: torsion (5 Hz at rest) stiffened by the propeller moment,
// omega_T^2 = omega_T0^2 + Omega^2 (I20 - I02)/(I20 + I02), overtakes the first lag mode
// (10 Hz at rest, slowly stiffened) near Omega = 60 rad/s. No coupling at zero pitch: a true
// crossing, which tracking by MAC must follow without swapping the branches.
TEST(Campbell, BranchesKeepTheirIdentityThroughACrossing) {
  testing::UniformBeam b;
  b.length = 1.0;
  b.I00 = 1.0;
  b.I20 = 0.01;
  b.I02 = 1e-4;
  b.GJ = std::pow(4 * 5.0, 2) * (b.I20 + b.I02);  // quarter wave at 5 Hz
  b.EI_lag = std::pow(10.0 / 0.5596, 2);
  b.EI_flap = std::pow(30.0 / 0.5596, 2);
  b.EA = 1e7;
  b.elements = 12;
  const Model m = BuildModel(testing::UniformBeamCase(b));
  const CampbellResult r = SolveCampbell(m, Speeds(100.0, 26), 3);
  ASSERT_TRUE(r.ok) << r.message;
  const CampbellBranch* t = Find(r, "T1");
  const CampbellBranch* l = Find(r, "L1");
  ASSERT_TRUE(t && l);
  EXPECT_LT(t->frequency_hz.front(), l->frequency_hz.front());  // below at rest ...
  EXPECT_GT(t->frequency_hz.back(), l->frequency_hz.back());    // ... above at 100 rad/s
  for (size_t k = 0; k < r.omega.size(); ++k) {
    EXPECT_GT(t->energy[k].torsion, 0.9) << "omega " << r.omega[k];
    EXPECT_GT(l->energy[k].lag, 0.9) << "omega " << r.omega[k];
    if (k > 0) {
      EXPECT_GT(t->frequency_hz[k], t->frequency_hz[k - 1]);  // monotonic rise
    }
  }
}

// A rigid blade on a free lag hinge with a damper c, from rest: I beta'' + c beta' +
// I nu_lag^2 Omega^2 beta = 0, lambda = -c/(2I) +- sqrt((c/2I)^2 - nu_lag^2 Omega^2): two
// real roots (0 and -c/I at rest) that merge into one oscillating pair at
// nu_lag Omega = c/(2I), then the damped frequency sqrt(nu_lag^2 Omega^2 - (c/2I)^2). The
// two branches that start at the real roots end on that pair: one lag branch, which follows
// the formula at every speed; no branch jumps to another mode.
TEST(Campbell, ADampedLagHingeFromRestBecomesOneBranchAtTheDampedFrequency) {
  const double I = testing::RigidArticulated::HingeInertia(), e = testing::RigidArticulated::e;
  const double nu2 = 1.5 * e / (1 - e), omega_max = 30.0;
  const double half = std::sqrt(nu2) * 10.0;  // c/(2I): the pair forms at 10 rad/s
  Case c = testing::RigidArticulatedCase(0.0, 0.0, 0.0);
  c.root.back().damping = 2 * I * half;
  const CampbellResult r = SolveCampbell(BuildModel(c), Speeds(omega_max, 31), 4);
  ASSERT_TRUE(r.ok) << r.message;
  int lag_hinge = 0;
  for (const CampbellBranch& br : r.branches) {
    // continuous: per 1 rad/s the hinge modes move by < 0.3 Hz, the stiff blade's elastic
    // ones (above 100 Hz) by far less; a branch that lost its mode would jump
    for (size_t k = 1; k < r.omega.size(); ++k)
      EXPECT_LT(std::abs(br.frequency_hz[k] - br.frequency_hz[k - 1]), 1.0) << br.label;
    if (br.frequency_hz.back() > 2 * omega_max / kTwoPi) continue;  // the elastic modes
    if (br.energy.back().lag < 0.9) continue;                       // the flap hinge
    ++lag_hinge;
    for (size_t k = 0; k < r.omega.size(); ++k) {
      const double stiffness = nu2 * r.omega[k] * r.omega[k];
      const double w = kTwoPi * br.frequency_hz[k];
      // In squares, which the square root does not amplify at the merge: the rigid-blade
      // formula, which the section rotary inertia and the blade's elasticity change by
      // ~1e-4 of nu^2 (ArticulatedBlade tests), and 0 Hz while overdamped.
      EXPECT_NEAR(w * w, std::max(0.0, stiffness - half * half), 2e-4 * stiffness + 1e-12)
          << "omega " << r.omega[k];
    }
  }
  EXPECT_EQ(lag_hinge, 1);
}

// The general articulated blade with its lag hinge free behind a damper so strong
// (c = 4 I Omega_max, I the blade's lag inertia about the hinge) that the lag hinge's motion
// is two real roots at every speed: an overdamped root is a decay rate (real_part), no
// 0 Hz oscillation, and it takes no branch's place. The sweep's branches at each speed are
// the lowest oscillating modes that `modes` finds there, as many as asked for, and the
// overdamped root is listed by `modes` besides them.
TEST(Campbell, AnOverdampedLagHingeIsNoBranchAndTakesNoBranchsPlace) {
  Case c = testing::ArticulatedBladeCase();
  for (RootStep& step : c.root)
    if (step.kind == RootStep::Kind::hinge && step.hinge == HingeAxis::lag) {
      step.stiffness = 0;
      step.damping = 2.0e4;
    }
  const Model m = BuildModel(c);
  const std::vector<double> omega = {10.0, 20.0, 30.0, 40.0};
  const int count = 6;
  const CampbellResult r = SolveCampbell(m, omega, count);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(static_cast<int>(r.branches.size()), count);
  bool torsion = false;
  for (const CampbellBranch& b : r.branches) torsion = torsion || b.type == ModeType::torsion;
  EXPECT_TRUE(torsion);
  for (size_t k = 0; k < omega.size(); ++k) {
    const EquilibriumResult eq = SolveEquilibrium(m, omega[k]);
    ASSERT_TRUE(eq.converged);
    const ModesResult modes = SolveModes(m, eq.q, omega[k], count);
    ASSERT_TRUE(modes.ok);
    std::vector<double> oscillating, branches;
    int overdamped = 0;
    for (const Mode& mode : modes.modes) {
      if (!mode.overdamped()) {
        oscillating.push_back(mode.frequency_hz);
        continue;
      }
      ++overdamped;
      EXPECT_LT(mode.real_part(), 0);
      EXPECT_EQ(mode.frequency_hz, 0);
      EXPECT_EQ(mode.type, ModeType::lag);
    }
    EXPECT_GE(overdamped, 1) << omega[k];
    ASSERT_EQ(static_cast<int>(oscillating.size()), count) << omega[k];
    for (const CampbellBranch& b : r.branches) {
      EXPECT_FALSE(b.overdamped[k]) << b.label;
      branches.push_back(b.frequency_hz[k]);
    }
    std::sort(branches.begin(), branches.end());
    for (int i = 0; i < count; ++i)
      EXPECT_NEAR(branches[i], oscillating[i], 1e-6 * oscillating[i]) << omega[k] << " " << i;
  }
}

// Labels as fan plots count them, hinge modes with the elastic ones: on the articulated
// blade the flap hinge mode is F1 and the first elastic flap mode F2, the lag hinge mode L1;
// on the stiff blade on the same hinges the hinge modes are rigid (their strain energy under
// 1% of the potential energy) and still F1 and L1. Every type is a direction of motion.
TEST(Campbell, HingeModesCountAsTheFirstOfTheirType) {
  const CampbellResult r =
      SolveCampbell(BuildModel(testing::ArticulatedBladeCase()), {20.0, 30.0, 40.0}, 5);
  ASSERT_TRUE(r.ok) << r.message;
  const CampbellBranch* f1 = Find(r, "F1");
  const CampbellBranch* f2 = Find(r, "F2");
  const CampbellBranch* l1 = Find(r, "L1");
  ASSERT_TRUE(f1 && f2 && l1);
  EXPECT_EQ(f1->type, ModeType::flap);
  EXPECT_EQ(f2->type, ModeType::flap);
  EXPECT_EQ(l1->type, ModeType::lag);
  EXPECT_LT(f1->frequency_hz.back(), f2->frequency_hz.back());
  for (const CampbellBranch& b : r.branches) EXPECT_NE(b.label.front(), 'R') << b.label;
  const double I = testing::RigidArticulated::HingeInertia();
  const CampbellResult stiff = SolveCampbell(
      BuildModel(testing::RigidArticulatedCase(0.0, 0.3 * I * 900, 0.3 * I * 900)),
      {10.0, 20.0, 30.0}, 3);
  ASSERT_TRUE(stiff.ok) << stiff.message;
  const CampbellBranch* hinge_flap = Find(stiff, "F1");
  const CampbellBranch* hinge_lag = Find(stiff, "L1");
  ASSERT_TRUE(hinge_flap && hinge_lag);
  EXPECT_TRUE(hinge_flap->rigid && hinge_lag->rigid);
  EXPECT_EQ(hinge_flap->type, ModeType::flap);
  EXPECT_EQ(hinge_lag->type, ModeType::lag);
}

// The paper's case from 0 to 100 rad/s: T1 from 9.10 Hz to 18.2 Hz.
TEST(Campbell, PaperTorsionBranchRisesFrom9p10To18p2Hz) {
  const Case c = ReadCaseFile(testing::SourcePath("cases/propeller_moment.yaml"));
  const CampbellResult r = SolveCampbell(BuildModel(c), Speeds(100.0, 11), 2);
  ASSERT_TRUE(r.ok) << r.message;
  const CampbellBranch* t = Find(r, "T1");
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->frequency_hz.front(), 9.10, 0.005);
  EXPECT_NEAR(t->frequency_hz.back(), 18.2, 0.01);
}

// Rotating uniform cantilever: per rev = omega_bar / lambda (with L = m = EI = 1 the speeds
// are lambda); flap branches labelled F1, F2 in order.
TEST(Campbell, PerRevValuesAndLabelsOfTheRotatingCantilever) {
  const CampbellResult r = SolveCampbell(
      BuildModel(testing::UniformBeamCase(testing::NondimensionalCantilever(16))),
                                         {0.0, 2.0, 4.0, 6.0}, 2);
  ASSERT_TRUE(r.ok) << r.message;
  const CampbellBranch* f1 = Find(r, "F1");
  const CampbellBranch* f2 = Find(r, "F2");
  ASSERT_TRUE(f1 && f2);
  const nlohmann::json j = ToJson(r);
  ASSERT_EQ(j["modes"].size(), 2u);
  EXPECT_TRUE(j["modes"][0]["frequency_per_rev"][0].is_null());  // at rest
  for (const RotatingCantileverRow& row : kRotatingCantileverFlap) {
    for (size_t k = 1; k < r.omega.size(); ++k) {
      if (row.lambda != r.omega[k]) continue;
      const double per_rev = j["modes"][0]["frequency_per_rev"][k];
      EXPECT_NEAR(per_rev, row.omega_bar[0] / row.lambda, 2e-4 * per_rev) << row.lambda;
      EXPECT_NEAR(kTwoPi * f2->frequency_hz[k], row.omega_bar[1], 2e-4 * row.omega_bar[1]);
    }
  }
  EXPECT_EQ(j["modes"][0]["label"], "F1");
}

}  // namespace
}  // namespace rotorbeam
