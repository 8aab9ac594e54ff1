// docs/case-file.md, "Frames and signs": a straight blade whose axis is entered swept (or coned) by an
// angle is the same structure as the straight blade behind a root `rotate: sweep` (or
// `cone`) of that angle, and gives the same results: frequencies and elastic twist equal,
// tip displacements equal once expressed in the same frame, on a cantilevered and
// on an articulated root.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/math/rotation.h"
#include "support/test_cases.h"

namespace rotorbeam {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// The general blade's sections on a straight 2 m axis, twisted, with all offsets.
Case StraightBlade() {
  Case c = testing::GeneralBladeCase(40.0);
  c.rotor.gravity.setZero();
  const double L = 2.0;
  c.blade.axis = {{Eigen::Vector3d::Zero(), 4.0}, {Eigen::Vector3d(L, 0, 0), -6.0}};
  c.blade.sections.back().s = L;
  c.blade.point_masses.front().s = 1.9;
  return c;
}

struct Results {
  std::vector<double> f;
  double twist;
  Eigen::Vector3d tip_H;  // tip displacement in the hub frame
};

Results Run(const Case& c) {
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, c.rotor.omega);
  EXPECT_TRUE(eq.converged) << eq.message;
  Results r;
  for (const Mode& mode : SolveModes(m, eq.q, c.rotor.omega, 8).modes) r.f.push_back(mode.frequency_hz);
  r.twist = TipElasticTwist(m, eq.q);
  r.tip_H = m.R_HF * TipDisplacement(m, eq.q);
  return r;
}

void ExpectSame(const Results& a, const Results& b) {
  ASSERT_EQ(a.f.size(), b.f.size());
  for (size_t i = 0; i < a.f.size(); ++i) EXPECT_NEAR(a.f[i], b.f[i], 1e-8 * a.f[i]) << i;
  EXPECT_NEAR(a.twist, b.twist, 1e-9 * std::abs(a.twist) + 1e-14);
  EXPECT_LT((a.tip_H - b.tip_H).norm(), 1e-8 * a.tip_H.norm());
}

// The straight axis behind a last root turn R, versus the axis points entered as R x (the
// turn axis normal to x, so that the smallest rotation taking x onto R x is R itself).
void Compare(RotateAxis axis, double angle_deg, const Eigen::Matrix3d& R) {
  Case behind = StraightBlade();
  RootStep turn;
  turn.kind = RootStep::Kind::rotate;
  turn.rotate = axis;
  turn.angle_deg = angle_deg;
  behind.root.push_back(turn);
  Case entered = StraightBlade();
  for (AxisPoint& p : entered.blade.axis) p.position = R * p.position;
  ExpectSame(Run(behind), Run(entered));
}

TEST(BentAxis, SweptAxisEqualsRootSweep) { Compare(RotateAxis::sweep, 12.0, RotZ(-12.0 * kDeg)); }

TEST(BentAxis, ConedAxisEqualsRootCone) { Compare(RotateAxis::cone, 7.0, RotY(-7.0 * kDeg)); }

// The same on the articulated blade (an articulated hub): flap, lag and pitch hinges with
// springs, a lag damper and a rigid body ahead of the turn, structural damping, gravity (in
// the hub frame, so that it loads both blades alike). Beside the frequencies, the damping
// ratios, the hinge angles and the root loads of the equilibrium are the same; the root
// loads are in the FFR, compared in the hub frame. Tolerances as above: the two models differ
// in the rounding of their section frames and root-chain products only, so the Newton
// solutions (to 1e-10 of the load scale) and shift-invert eigenvalues agree to ~1e-9.
Case StraightArticulatedBlade() {
  Case c = testing::ArticulatedBladeCase(40.0);
  const Case straight = StraightBlade();
  c.blade = straight.blade;
  return c;
}

struct FullResults {
  Results r;
  std::vector<double> zeta;
  std::vector<double> hinge_angles;
  Eigen::Vector3d root_force_H, root_moment_H;
};

FullResults RunFull(const Case& c) {
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, c.rotor.omega);
  EXPECT_TRUE(eq.converged) << eq.message;
  FullResults f;
  for (const Mode& mode : SolveModes(m, eq.q, c.rotor.omega, 8).modes) {
    f.r.f.push_back(mode.frequency_hz);
    f.zeta.push_back(mode.damping_ratio);
  }
  f.r.twist = TipElasticTwist(m, eq.q);
  f.r.tip_H = m.R_HF * TipDisplacement(m, eq.q);
  for (int j = 0; j < m.hinge_count(); ++j) f.hinge_angles.push_back(eq.q(m.HingeIndex(j)));
  const RootLoads loads = CalcRootLoads(m, eq.q, SteadyDrive(m, c.rotor.omega));
  f.root_force_H = m.R_HF * loads.force;
  f.root_moment_H = m.R_HF * loads.moment;
  return f;
}

void CompareArticulated(RotateAxis axis, double angle_deg, const Eigen::Matrix3d& R) {
  Case behind = StraightArticulatedBlade();
  RootStep turn;
  turn.kind = RootStep::Kind::rotate;
  turn.rotate = axis;
  turn.angle_deg = angle_deg;
  behind.root.push_back(turn);
  Case entered = StraightArticulatedBlade();
  for (AxisPoint& p : entered.blade.axis) p.position = R * p.position;
  const FullResults a = RunFull(behind), b = RunFull(entered);
  ExpectSame(a.r, b.r);
  ASSERT_EQ(a.zeta.size(), b.zeta.size());
  for (size_t i = 0; i < a.zeta.size(); ++i) EXPECT_NEAR(a.zeta[i], b.zeta[i], 1e-8) << i;
  ASSERT_EQ(a.hinge_angles.size(), 3u);
  ASSERT_EQ(b.hinge_angles.size(), 3u);
  for (size_t j = 0; j < 3; ++j) {
    EXPECT_GT(std::abs(a.hinge_angles[j]), 1e-5) << "hinge " << j << ": a loaded hinge";
    EXPECT_NEAR(a.hinge_angles[j], b.hinge_angles[j], 1e-9 * std::abs(a.hinge_angles[j]) + 1e-13)
        << "hinge " << j;
  }
  EXPECT_LT((a.root_force_H - b.root_force_H).norm(), 1e-8 * a.root_force_H.norm());
  EXPECT_LT((a.root_moment_H - b.root_moment_H).norm(), 1e-8 * a.root_moment_H.norm());
}

TEST(BentAxis, SweptAxisEqualsRootSweepOnTheArticulatedBlade) {
  CompareArticulated(RotateAxis::sweep, 12.0, RotZ(-12.0 * kDeg));
}

TEST(BentAxis, ConedAxisEqualsRootConeOnTheArticulatedBlade) {
  CompareArticulated(RotateAxis::cone, 7.0, RotY(-7.0 * kDeg));
}

}  // namespace
}  // namespace rotorbeam
