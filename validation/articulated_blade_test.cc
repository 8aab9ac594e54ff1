// Articulated blades: the rigid flap and lag modes of a uniform blade on a hinge with offset
// against the classical results, with and without hinge springs; and N blades on one hub.
//
// Reference (e.g. Johnson, Helicopter Theory, ch. 9; Bramwell's Helicopter Dynamics): a
// uniform rigid blade of mass m per length from the hinge at e R to the tip R, spinning at
// Omega, has the flap and lag frequencies (rotating frame)
//   nu_flap^2 = 1 + 3 e / (2 (1 - e)) + k_flap / (I_b Omega^2)
//   nu_lag^2  =     3 e / (2 (1 - e)) + k_lag  / (I_b Omega^2),   I_b = m (R - e R)^3 / 3.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/report/result_tables.h"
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
    // The blade turned about one hinge: that hinge's angle is 1 / (R - e R) (the shape is
    // normalized to a tip translation of 1 m), the other hinge and the (stiff, unloaded)
    // blade's own deformation at round-off.
    const double angle = 1 / (testing::RigidArticulated::R * (1 - testing::RigidArticulated::e));
    for (int j = 0; j < m.hinge_count(); ++j) {
      if (std::abs(std::abs(mode.shape(m.HingeIndex(j))) - angle) < 1e-9) hinges |= 1 << j;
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

// Dissimilar blades: four blades, blade 3's lag damper removed (`rotor.blade_changes`). The
// rotor's modes are three copies of the common blade's and blade 3's own, each equal to the
// modes of a one-blade rotor of that blade (blade 3 at its own azimuth: gravity is along the
// shaft, so azimuth does not matter), to the eigen-solver's round-off.
TEST(ArticulatedBlade, ABladeChangedHasItsOwnModesBesideTheOthersCopies) {
  Case c = testing::ArticulatedBladeCase(40.0);
  c.rotor.blades = 4;
  Case undamped = c;
  undamped.root[3].damping = 0.0;
  ASSERT_GT(c.root[3].damping, 0.0);
  c.blade_changes = {{2, {{"root[3].damping", "0.0"}}}};
  c.changed_blades = {undamped};
  const Model four = BuildModel(c);
  const std::vector<EquilibriumResult> eq = SolveRotorEquilibrium(four, 40.0);
  std::vector<Eigen::VectorXd> q;
  for (const EquilibriumResult& e : eq) {
    ASSERT_TRUE(e.converged) << e.message;
    q.push_back(e.q);
  }
  const ModesResult all = SolveRotorModes(four, q, 40.0, 6);
  ASSERT_TRUE(all.ok) << all.message;
  const auto alone = [](Case one) {
    one.rotor.blades = 1;
    one.blade_changes.clear();
    one.changed_blades.clear();
    const Model m = BuildModel(one);
    const EquilibriumResult e = SolveEquilibrium(m, 40.0);
    return SolveModes(m, e.q, 40.0, 6);
  };
  const ModesResult common = alone(c), changed = alone(undamped);
  ASSERT_EQ(all.modes.size(), 4 * common.modes.size());
  const auto expect_modes_of = [&](int blade, const ModesResult& reference) {
    std::vector<const Mode*> mine;
    for (const Mode& m : all.modes)
      if (m.blade == blade) mine.push_back(&m);
    ASSERT_EQ(mine.size(), reference.modes.size()) << blade;
    for (size_t k = 0; k < mine.size(); ++k) {
      EXPECT_NEAR(mine[k]->frequency_hz, reference.modes[k].frequency_hz,
                  1e-8 * reference.modes[k].frequency_hz) << blade << " " << k;
      EXPECT_NEAR(mine[k]->damping_ratio, reference.modes[k].damping_ratio, 1e-8) << blade << " " << k;
    }
  };
  for (int b : {0, 1, 3}) expect_modes_of(b, common);
  expect_modes_of(2, changed);
  // the lowest lag mode: damped by the lag damper on the others, much less on blade 3
  const auto lag = [](const ModesResult& r) {
    for (const Mode& m : r.modes)
      if (m.type == ModeType::lag) return m.damping_ratio;
    return -1.0;
  };
  EXPECT_GT(lag(common), 10 * std::abs(lag(changed)));
}

// The rows of mode_shapes.csv as numbers by column name (the type column left out).
std::vector<std::vector<double>> CsvRows(const std::string& text,
                                         std::vector<std::string>* header) {
  std::istringstream in(text);
  std::string line, cell;
  std::getline(in, line);
  std::istringstream h(line);
  while (std::getline(h, cell, ',')) header->push_back(cell);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::vector<double> row;
    while (std::getline(r, cell, ','))
      row.push_back(ParseName<ModeType>(cell) ? 0.0 : std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

// The mode shapes are the blade's motion in the hub frame, hinges included: the stiff
// blade's flap hinge mode is a straight line through the hinge (u_flap = beta (r - e R),
// rot_flap = beta, the slope, at every node; before, the flexible DOFs alone were written
// and the line was flat), its lag motion nil; the shape normalized to a tip translation of
// 1 m, so that beta = 1 / (R - e R) and the generalized mass is beta^2 I_b = m (R - e R) / 3
// (the rotary inertia of 1e-3 kg m and the blade's elastic deformation add ~1e-4 of it).
TEST(ArticulatedBlade, ModeShapesAreTheMotionInTheHubFrameHingesIncluded) {
  const Model m = BuildModel(RigidArticulatedCase(0.3 * HingeInertia() * kOmega * kOmega, 0.0));
  const EquilibriumResult eq = SolveEquilibrium(m, kOmega);
  ASSERT_TRUE(eq.converged);
  const ModesResult modes = SolveRotorModes(m, {eq.q}, kOmega, 3);
  ASSERT_TRUE(modes.ok);
  std::vector<std::string> header;
  const auto rows = CsvRows(ModeShapesCsv(m, modes), &header);
  const auto col = [&](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  int flap_mode = 0;
  for (size_t k = 0; k < modes.modes.size(); ++k)
    if (modes.modes[k].type == ModeType::flap && modes.modes[k].rigid)
      flap_mode = static_cast<int>(k + 1);
  ASSERT_GT(flap_mode, 0);
  const double length = testing::RigidArticulated::R * (1 - kE);
  std::vector<const std::vector<double>*> r;
  for (const auto& row : rows)
    if (static_cast<int>(row[col("mode")]) == flap_mode) r.push_back(&row);
  const double sign = r.back()->at(col("u_flap")) > 0 ? 1.0 : -1.0;  // the tip's, |1|
  const int nodes = static_cast<int>(r.size());
  // 5e-5: the CSV's 6 digits (5e-7) and the stiff blade's own small share of bending in
  // the mode (~1e-5 of the hinge motion, measured), far below the flat line (0) or a shape
  // normalized by the hinge angle (s instead of s / length) that the test tells apart.
  for (const std::vector<double>* row : r) {
    const double s = row->at(col("s_m"));
    EXPECT_NEAR(row->at(col("u_flap")), sign * s / length, 5e-5) << s;
    EXPECT_NEAR(row->at(col("rot_flap")), sign / length, 5e-5) << s;
    EXPECT_NEAR(row->at(col("u_lag")), 0.0, 5e-5) << s;
    EXPECT_NEAR(row->at(col("rot_lag")), 0.0, 5e-5) << s;
    EXPECT_NEAR(row->at(col("generalized_mass")), testing::RigidArticulated::mass * length / 3,
                2e-4 * testing::RigidArticulated::mass * length / 3);
  }
  EXPECT_EQ(nodes, m.element_count() + 1);
}

// A changed blade's mode shapes are in its own frame: blade 2 pitched by 30 deg through a
// blade change has the mode-shape rows of a one-blade rotor pitched so (frequencies and the
// motion along its own span basis), not those of blade 1's basis.
TEST(ArticulatedBlade, AChangedBladesModeShapesAreInItsOwnFrame) {
  RootStep pitch;
  pitch.kind = RootStep::Kind::rotate;
  pitch.rotate = RotateAxis::pitch;
  Case base = RigidArticulatedCase(0.3 * HingeInertia() * kOmega * kOmega, 0.0);
  base.root.push_back(pitch);
  Case pitched = base;
  pitched.root.back().angle_deg = 30.0;
  Case c = base;
  c.rotor.blades = 2;
  c.blade_changes = {{1, {{"root[3].angle_deg", "30.0"}}}};
  c.changed_blades = {pitched};
  // the rows (after the mode, blade and multiplicity columns) of one blade's modes
  const auto rows_of = [](const Case& rotor, int blade) {
    const Model m = BuildModel(rotor);
    std::vector<Eigen::VectorXd> q;
    for (const EquilibriumResult& e : SolveRotorEquilibrium(m, kOmega)) q.push_back(e.q);
    const ModesResult modes = SolveRotorModes(m, q, kOmega, 3);
    std::vector<std::string> header;
    std::vector<std::vector<double>> out;
    for (const auto& row : CsvRows(ModeShapesCsv(m, modes), &header))
      if (static_cast<int>(row[1]) == blade + 1) out.emplace_back(row.begin() + 3, row.end());
    return out;
  };
  const auto changed = rows_of(c, 1), alone = rows_of(pitched, 0);
  ASSERT_EQ(changed.size(), alone.size());
  ASSERT_FALSE(changed.empty());
  for (size_t i = 0; i < changed.size(); ++i)
    for (size_t j = 0; j < changed[i].size(); ++j)
      EXPECT_NEAR(changed[i][j], alone[i][j], 1e-6 * (1 + std::abs(alone[i][j]))) << i << " " << j;
}

// The slopes of a bending mode: rot_flap = d(u_flap)/ds and rot_lag = d(u_lag)/ds (central
// differences of the nodal translations, to the mesh's O(h^2)), on the cantilever's first
// flap and first lag modes. (The two columns were swapped.)
TEST(ArticulatedBlade, ModeShapeRotationsAreTheSlopesOfTheirTranslations) {
  const Model m = BuildModel(testing::UniformBeamCase(testing::SlenderCantilever(40)));
  const EquilibriumResult eq = SolveEquilibrium(m, 0.0);
  const ModesResult modes = SolveRotorModes(m, {eq.q}, 0.0, 4);
  ASSERT_TRUE(modes.ok);
  std::vector<std::string> header;
  const auto rows = CsvRows(ModeShapesCsv(m, modes), &header);
  const auto col = [&](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  for (ModeType type : {ModeType::flap, ModeType::lag}) {
    size_t k = 0;
    while (modes.modes[k].type != type) ++k;
    const std::string u = type == ModeType::flap ? "u_flap" : "u_lag";
    const std::string rot = type == ModeType::flap ? "rot_flap" : "rot_lag";
    std::vector<const std::vector<double>*> r;
    for (const auto& row : rows)
      if (static_cast<size_t>(row[col("mode")]) == k + 1) r.push_back(&row);
    for (size_t i = 1; i + 1 < r.size(); ++i) {
      const double slope = ((*r[i + 1])[col(u)] - (*r[i - 1])[col(u)]) /
                           ((*r[i + 1])[col("s_m")] - (*r[i - 1])[col("s_m")]);
      EXPECT_NEAR((*r[i])[col(rot)], slope, 2e-3 * std::abs(slope) + 1e-3) << u << " node " << i;
    }
  }
}

// The deformed blade of equilibrium --out in the hub frame: the stiff blade drooping under
// gravity on its flap hinge (spring k, at 30 rad/s) is the straight blade turned about the
// hinge at e R by the flap angle beta: its nodes at (e R + s cos beta, 0, s sin beta), the
// undeformed ones at (e R + s, 0, 0); the stiff blade's own bending adds < 1e-7 m.
TEST(ArticulatedBlade, DeflectionIsTheBladeTurnedAboutItsHinge) {
  Case c = RigidArticulatedCase(0.3 * HingeInertia() * kOmega * kOmega, 1e6);
  c.rotor.gravity = Eigen::Vector3d(0, 0, -9.81);
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, kOmega);
  ASSERT_TRUE(eq.converged);
  const double beta = eq.q(m.HingeIndex(0)), eR = kE * testing::RigidArticulated::R;
  ASSERT_LT(beta, -1e-3);  // it droops
  std::vector<std::string> header;
  const auto rows = CsvRows(DeflectionCsv(m, eq.q), &header);
  const auto col = [&](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  ASSERT_EQ(rows.size(), static_cast<size_t>(m.element_count() + 1));
  for (const auto& row : rows) {
    const double s = row[col("s_m")];
    EXPECT_NEAR(row[col("x0_m")], eR + s, 1e-12) << s;
    EXPECT_NEAR(row[col("x_m")], eR + s * std::cos(beta), 1e-6) << s;
    EXPECT_NEAR(row[col("y_m")], 0.0, 1e-6) << s;
    EXPECT_NEAR(row[col("z_m")], s * std::sin(beta), 1e-6) << s;
  }
}

// N identical blades (gravity along the shaft) have the same modes: the table lists each
// once, with the multiplicity N, and the copies keep their blade.
TEST(ArticulatedBlade, IdenticalBladesModesAreListedOnceWithTheirMultiplicity) {
  Case c = testing::ArticulatedBladeCase(40.0);
  c.rotor.blades = 3;
  const Model m = BuildModel(c);
  const std::vector<EquilibriumResult> eq = SolveRotorEquilibrium(m, 40.0);
  std::vector<Eigen::VectorXd> q;
  for (const EquilibriumResult& e : eq) q.push_back(e.q);
  const ModesResult modes = SolveRotorModes(m, q, 40.0, 4);
  ASSERT_TRUE(modes.ok);
  int listed = 0, copies = 0;
  for (const Mode& mode : modes.modes) {
    listed += mode.multiplicity == 3;
    copies += mode.multiplicity == 0;
  }
  EXPECT_EQ(listed, 4);
  EXPECT_EQ(copies, 8);
  std::vector<std::string> header;
  const auto rows = CsvRows(ModeShapesCsv(m, modes), &header);
  EXPECT_EQ(rows.size(), 4u * (m.element_count() + 1));
}

}  // namespace
}  // namespace rotorbeam
