// The blade on its root chain (hinges with springs and dampers, a rigid body, structural
// damping): the Jacobians K, D, M of the residual against central differences, in a moving
// state with a spinning-up hub, and the structure of M.

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "rotorbeam/analysis/blade_system.h"
#include "support/differences.h"
#include "support/test_cases.h"

namespace rotorbeam {
namespace {

struct MovingState {
  Model model;
  Eigen::VectorXd z, zd, zdd;
  BladeDrive drive;
};

MovingState SomeMovingState(const Case& c = testing::ArticulatedBladeCase()) {
  MovingState s{BuildModel(c), {}, {}, {}, {}};
  const int n = s.model.free_dofs();
  s.z = testing::Wavy(n, 1e-3, 0.3);
  s.zd = testing::Wavy(n, 2e-2, 1.1);
  s.zdd = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < s.model.hinge_count(); ++j) {
    s.z(s.model.HingeIndex(j)) = 0.05 * (j + 1);
    s.zd(s.model.HingeIndex(j)) = -0.4 * (j + 1);
  }
  s.drive.omega = 40.0;
  s.drive.omega_dot = 15.0;
  s.drive.azimuth = 0.7;  // gravity at an angle to the blade
  s.drive.time = 0.1;
  return s;
}

// Central differences of R in the coordinate set `which` (0: z, 1: z', 2: z''), by default
// with the steps of the tests below.
Eigen::MatrixXd Differences(const MovingState& s, int which, double step = 0.0) {
  const double h = step > 0.0 ? step : which == 0 ? 1e-7 : which == 1 ? 1e-2 : 1.0;
  return testing::CentralDifferences(
      [&](const Eigen::VectorXd& z, const Eigen::VectorXd& zd, const Eigen::VectorXd& zdd) {
        return EvaluateBlade(s.model, z, zd, zdd, s.drive, Jacobians::none).residual;
      },
      {s.z, s.zd, s.zdd}, which, h);
}

// A Jacobian against its central differences of step h, whole and in its hinge rows and
// hinge columns each against their own size: the elastic stiffness dominates the whole K by
// orders of magnitude, so that an error in the hinge terms alone could hide in it. A block
// is held to tol of its size or to the differences' round-off, whichever is larger: each of
// its columns has the error eps |R| / h (R the residual, r0 at the state), its rows less.
void ExpectClose(const Eigen::MatrixXd& A, const Eigen::MatrixXd& fd, int hinges, double tol,
                 double h, const Eigen::VectorXd& r0, const char* what) {
  const double round_off =
      10 * std::numeric_limits<double>::epsilon() * r0.norm() * std::sqrt(hinges) / h;
  EXPECT_LT((A - fd).norm(), tol * A.norm()) << what;
  EXPECT_LT((A - fd).bottomRows(hinges).norm(),
            std::max(tol * A.bottomRows(hinges).norm(), round_off))
      << what << ", hinge rows";
  EXPECT_LT((A - fd).rightCols(hinges).norm(),
            std::max(tol * A.rightCols(hinges).norm(), round_off))
      << what << ", hinge columns";
}

TEST(Multibody, JacobiansMatchCentralDifferencesWithHingesAndARigidBody) {
  // with a point load at s = 1.2 m (of 2.0), whose moments about the hinges move with the
  // blade's deflection and the hinge axes
  Case c = testing::ArticulatedBladeCase();
  ExternalLoad load;
  load.s = 1.2;
  load.force = Eigen::Vector3d(30.0, -200.0, 500.0);
  load.moment = Eigen::Vector3d(40.0, 15.0, -25.0);
  c.blade.loads.push_back(load);
  const MovingState s = SomeMovingState(c);
  ASSERT_EQ(s.model.hinge_count(), 3);
  ASSERT_EQ(s.model.loads.size(), 1u);
  const Linearization lin = EvaluateBlade(s.model, s.z, s.zd, s.zdd, s.drive, Jacobians::all);
  const Eigen::VectorXd r0 =
      EvaluateBlade(s.model, s.z, s.zd, s.zdd, s.drive, Jacobians::none).residual;
  EXPECT_LT((lin.residual - r0).norm(), 1e-12 * r0.norm());
  const Eigen::MatrixXd K = lin.K, D = lin.D, M = lin.M;
  // K by h = 1e-7 (truncation and round-off both ~1e-7 relative). R is quadratic in z' and
  // linear in z'', so central differences have no truncation error there: large steps
  // (1e-2, 1) leave only the round-off of R (|R| ~ 1e4 N), ~1e-10 relative.
  ExpectClose(K, Differences(s, 0), 3, 1e-6, 1e-7, r0, "K");
  ExpectClose(D, Differences(s, 1), 3, 1e-9, 1e-2, r0, "D");
  ExpectClose(M, Differences(s, 2), 3, 1e-9, 1.0, r0, "M");
  // the hinge rows and columns are really there
  const int nf = s.model.flexible_dofs();
  EXPECT_GT(K.bottomRows(3).norm(), 0.0);
  EXPECT_GT(M.bottomRightCorner(3, 3).norm(), 0.0);
  EXPECT_GT(M.topRightCorner(nf, 3).norm(), 0.0);
}

// Other hinge counts, the chain of any length: the articulated blade's chain cut to its flap
// hinge, to flap and lag, and with one or three more hinges (flap, lag, flap) outboard of the
// pitch hinge, each behind an offset; tolerances as above.
TEST(Multibody, JacobiansMatchCentralDifferencesWithOneTwoFourAndSixHinges) {
  const Case full = testing::ArticulatedBladeCase();
  const auto is_hinge = [](const RootStep& r) { return r.kind == RootStep::Kind::hinge; };
  const HingeAxis outboard[] = {HingeAxis::flap, HingeAxis::lag, HingeAxis::flap};
  for (int count : {1, 2, 4, 6}) {
    Case c = full;
    c.root.clear();
    int hinges = 0;
    for (const RootStep& r : full.root) {
      if (is_hinge(r) && ++hinges > count) continue;
      c.root.push_back(r);
      if (is_hinge(r) && r.hinge == HingeAxis::pitch) {
        for (int k = 0; k < count - 3; ++k) {
          c.root.push_back(testing::Offset(0.1, 0.0, 0.01 * (k + 1)));
          c.root.push_back(testing::Hinge(outboard[k], 3.0e4 * (k + 1), 50.0, 1.5));
        }
      }
    }
    const MovingState s = SomeMovingState(c);
    ASSERT_EQ(s.model.hinge_count(), count);
    const Linearization lin = EvaluateBlade(s.model, s.z, s.zd, s.zdd, s.drive, Jacobians::all);
    const Eigen::VectorXd r0 =
        EvaluateBlade(s.model, s.z, s.zd, s.zdd, s.drive, Jacobians::none).residual;
    EXPECT_LT((lin.residual - r0).norm(), 1e-12 * r0.norm()) << count << " hinges";
    const Eigen::MatrixXd K = lin.K, D = lin.D, M = lin.M;
    SCOPED_TRACE(std::to_string(count) + " hinges");
    ExpectClose(K, Differences(s, 0), count, 1e-6, 1e-7, r0, "K");
    ExpectClose(D, Differences(s, 1), count, 1e-9, 1e-2, r0, "D");
    ExpectClose(M, Differences(s, 2), count, 1e-9, 1.0, r0, "M");
    const int nf = s.model.flexible_dofs();
    EXPECT_GT(K.bottomRows(count).norm(), 0.0);
    EXPECT_GT(M.topRightCorner(nf, count).norm(), 0.0);
  }
}

// The articulated blade with force elements: a pitch link with tables from the hub to the
// pitch horn, a bushing from the hub to the frame after the lag hinge, a linear
// spring_damper between that frame and the horn, and two on blade sections; tolerances as
// above.
TEST(Multibody, JacobiansMatchCentralDifferencesWithForceElements) {
  Case c = testing::ArticulatedBladeCase();
  ASSERT_EQ(c.root[3].kind, RootStep::Kind::hinge);
  ASSERT_EQ(c.root[5].kind, RootStep::Kind::hinge);
  c.root[3].name = "cuff";
  c.root[5].name = "horn";
  ForceElementSpec link;
  link.from = testing::AtFrame(-1, Eigen::Vector3d(0.3, 0.1, -0.2));
  link.to = testing::AtFrame(5, Eigen::Vector3d(0.0, 0.1, 0.0));
  link.elastic.table = {{-0.01, -2.0e4}, {0.0, 0.0}, {0.01, 5.0e4}};
  link.damping.table = {{-1.0, -300.0}, {0.0, 0.0}, {1.0, 100.0}};
  ForceElementSpec bushing;
  bushing.type = ForceElementSpec::Type::bushing;
  bushing.from = testing::AtFrame(-1, Eigen::Vector3d(0.25, 0.0, 0.0));
  bushing.to = testing::AtFrame(3, Eigen::Vector3d::Zero());
  bushing.stiffness << 1e5, 2e5, 3e5, 2e3, 3e3, 4e3;
  bushing.damping6 << 10.0, 20.0, 30.0, 5.0, 6.0, 7.0;
  ForceElementSpec damper;
  damper.from = testing::AtFrame(3, Eigen::Vector3d(0.02, -0.05, 0.0));
  damper.to = testing::AtFrame(5, Eigen::Vector3d(0.1, -0.08, 0.01));
  damper.elastic.coefficient = 3e4;
  damper.damping.coefficient = 200.0;
  // on the blade (its axis is 2 m long, twisted and bent): a spring_damper from the hub to a
  // section point at 1.2 m, a bushing from the horn to the section at 0.4 m, both off the axis
  ForceElementSpec tip;
  tip.from = testing::AtFrame(-1, Eigen::Vector3d(1.2, 0.3, -0.5));
  tip.to = testing::OnBlade(1.2, 0.05, -0.02);
  tip.elastic.coefficient = 2e4;
  tip.damping.coefficient = 50.0;
  tip.free_length_reference = false;
  tip.free_length = 0.5;
  ForceElementSpec root_bearing;
  root_bearing.type = ForceElementSpec::Type::bushing;
  root_bearing.from = testing::AtFrame(5, Eigen::Vector3d(0.1, 0.0, 0.0));
  root_bearing.to = testing::OnBlade(0.4, -0.03, 0.01);
  root_bearing.stiffness << 1e5, 2e5, 3e5, 2e3, 3e3, 4e3;
  root_bearing.damping6 << 10.0, 20.0, 30.0, 5.0, 6.0, 7.0;
  c.force_elements = {link, bushing, damper, tip, root_bearing};
  const MovingState s = SomeMovingState(c);
  ASSERT_EQ(s.model.force_elements.size(), 5u);
  ASSERT_EQ(s.model.force_elements[3].variable_count(), 3 + 16);
  const Linearization lin = EvaluateBlade(s.model, s.z, s.zd, s.zdd, s.drive, Jacobians::all);
  const Eigen::VectorXd r0 =
      EvaluateBlade(s.model, s.z, s.zd, s.zdd, s.drive, Jacobians::none).residual;
  // the force elements are in the residual: without them it differs in the hinge rows alone
  Case bare = c;
  bare.force_elements.clear();
  const MovingState sb = SomeMovingState(bare);
  const Eigen::VectorXd rb =
      EvaluateBlade(sb.model, s.z, s.zd, s.zdd, s.drive, Jacobians::none).residual;
  const int nf = s.model.flexible_dofs();
  EXPECT_GT((r0 - rb).head(nf).norm(), 0.0);  // the blade markers' elements
  EXPECT_GT((r0 - rb).tail(3).norm(), 1e-3 * r0.tail(3).norm());
  // D by steps of 1e-4 here: the link's damping table is piecewise linear in the rates
  ExpectClose(lin.K, Differences(s, 0), 3, 1e-6, 1e-7, r0, "K");
  ExpectClose(lin.D, Differences(s, 1, 1e-4), 3, 1e-7, 1e-4, r0, "D");
  ExpectClose(lin.M, Differences(s, 2), 3, 1e-9, 1.0, r0, "M");
}

TEST(Multibody, MassMatrixWithHingesIsSymmetricPositiveDefinite) {
  const MovingState s = SomeMovingState();
  const Eigen::MatrixXd M =
      EvaluateBlade(s.model, s.z, s.zd, s.zdd, s.drive, Jacobians::all).M;
  EXPECT_LT((M - M.transpose()).norm(), 1e-13 * M.norm());
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
}

}  // namespace
}  // namespace rotorbeam

namespace rotorbeam {
namespace {

TEST(Multibody, MessagesNameTheCoordinateWhereNaNAppears) {
  const Model m = BuildModel(testing::ArticulatedBladeCase());
  // Generalized coordinates: element 1's differential DOFs first (the root node is clamped),
  // then node 1, ...; the hinges last.
  EXPECT_EQ(DescribeDof(m, 0), "element 1, axial strain at end A");
  EXPECT_EQ(DescribeDof(m, 4), "node 1, translation x");
  EXPECT_EQ(DescribeDof(m, 8), "node 1, rotation y");
  EXPECT_EQ(DescribeDof(m, m.HingeIndex(1)), "hinge lag");
  Eigen::VectorXd v = Eigen::VectorXd::Zero(m.free_dofs());
  EXPECT_EQ(FirstNonFinite(m, v), "");
  v(14) = std::numeric_limits<double>::quiet_NaN();  // full index 20: node 2
  EXPECT_EQ(FirstNonFinite(m, v), "node 2, translation x");
}

}  // namespace
}  // namespace rotorbeam
