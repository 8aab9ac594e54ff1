// The coupled rotor (rotor_system.h): three articulated blades with force elements on a hub
// supported in all five directions. Its Jacobians against central differences of its
// residual, and its structure: the blades meet only in the support's rows and columns.

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rotorbeam/analysis/rotor_system.h"
#include "support/differences.h"
#include "support/test_cases.h"

namespace rotorbeam {
namespace {

// Every direction, with masses and springs of a small rotor's support.
std::vector<SupportAxisSpec> FullSupport() {
  return {{SupportDirection::x, 40.0, 2.0e5, 300.0},
          {SupportDirection::y, 55.0, 1.5e5, 200.0},
          {SupportDirection::z, 60.0, 4.0e5, 0.0},
          {SupportDirection::roll, 3.0, 8.0e4, 20.0},
          {SupportDirection::pitch, 4.0, 6.0e4, 0.0}};
}

Case SupportedRotorCase() {
  Case c = testing::ArticulatedBladeCase();
  c.rotor.blades = 3;
  c.support = FullSupport();
  ForceElementSpec link;  // from the hub to the pitch horn (the frame after root[5])
  link.type = ForceElementSpec::Type::spring_damper;
  link.name = "pitch_link";
  link.from = testing::AtFrame(-1, Eigen::Vector3d(0.3, 0.1, -0.2));
  link.to = testing::AtFrame(5, Eigen::Vector3d(0.0, 0.1, 0.0));
  link.elastic.coefficient = 1.0e6;
  link.damping.coefficient = 50.0;
  c.force_elements.push_back(link);
  return c;
}

struct RotorState {
  Model model;
  Eigen::VectorXd Z, Zd, Zdd;
  BladeDrive hub;
};

RotorState SomeRotorState() {
  RotorState s{BuildModel(SupportedRotorCase()), {}, {}, {}, {}};
  const int n = RotorDofs(s.model);
  s.Z = testing::Wavy(n, 1e-3, 0.3);
  s.Zd = testing::Wavy(n, 2e-2, 1.1);
  s.Zdd = Eigen::VectorXd::Zero(n);
  for (int b = 0; b < s.model.blade_count(); ++b)
    for (int j = 0; j < s.model.hinge_count(); ++j) {
      const int i = BladeOffset(s.model, b) + s.model.HingeIndex(j);
      s.Z(i) = 0.05 * (j + 1) - 0.02 * b;
      s.Zd(i) = -0.4 * (j + 1) + 0.1 * b;
    }
  const int os = SupportOffset(s.model);
  s.Z.tail(5) << 2e-3, -1e-3, 5e-4, 0.01, -0.02;
  s.Zd.tail(5) << 0.05, 0.03, -0.02, 0.2, 0.1;
  EXPECT_EQ(os + 5, n);
  s.hub.omega = 40.0;
  s.hub.omega_dot = 15.0;
  s.hub.azimuth = 0.7;
  s.hub.time = 0.1;
  return s;
}

Eigen::MatrixXd Differences(const RotorState& s, int which, double h) {
  return testing::CentralDifferences(
      [&](const Eigen::VectorXd& Z, const Eigen::VectorXd& Zd, const Eigen::VectorXd& Zdd) {
        return EvaluateRotor(s.model, Z, Zd, Zdd, s.hub, Jacobians::none).residual;
      },
      {s.Z, s.Zd, s.Zdd}, which, h);
}

// Whole, and in the support's rows and columns against their own size (the blades' elastic
// stiffness would hide an error there); tol of the size or the differences' round-off
// eps |R| / h, whichever is larger.
void ExpectClose(const Eigen::MatrixXd& A, const Eigen::MatrixXd& fd, int ns, double tol,
                 double h, const Eigen::VectorXd& r0, const char* what) {
  const double round_off = 10 * std::numeric_limits<double>::epsilon() * r0.norm() * 3 / h;
  EXPECT_LT((A - fd).norm(), tol * A.norm()) << what;
  EXPECT_LT((A - fd).bottomRows(ns).norm(), std::max(tol * A.bottomRows(ns).norm(), round_off))
      << what << ", support rows";
  EXPECT_LT((A - fd).rightCols(ns).norm(), std::max(tol * A.rightCols(ns).norm(), round_off))
      << what << ", support columns";
}

TEST(RotorSystem, JacobiansMatchCentralDifferencesWithAHubSupport) {
  const RotorState s = SomeRotorState();
  const RotorEvaluation e = EvaluateRotor(s.model, s.Z, s.Zd, s.Zdd, s.hub, Jacobians::all);
  const Eigen::VectorXd r0 = e.residual;
  const Eigen::MatrixXd K = e.K, D = e.D, M = e.M;
  // steps and tolerances as for one blade (multibody_test.cc): K by h = 1e-7, truncation
  // and round-off ~1e-7 relative; R is quadratic in Z' and linear in Z'', so large steps there
  ExpectClose(K, Differences(s, 0, 1e-7), 5, 1e-6, 1e-7, r0, "K");
  ExpectClose(D, Differences(s, 1, 1e-2), 5, 1e-9, 1e-2, r0, "D");
  ExpectClose(M, Differences(s, 2, 1.0), 5, 1e-9, 1.0, r0, "M");
  // the blades meet in the support alone: no entry between two blades' coordinates
  const int nz = s.model.free_dofs();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      if (a == b) continue;
      EXPECT_EQ(K.block(a * nz, b * nz, nz, nz).norm(), 0.0);
      EXPECT_EQ(M.block(a * nz, b * nz, nz, nz).norm(), 0.0);
    }
  EXPECT_GT(M.bottomLeftCorner(5, 3 * nz).norm(), 0.0);
}

// With the support at rest the blades' equations are those of the hub held fixed: the
// extended coordinates change nothing but add rows.
TEST(RotorSystem, ASupportAtRestLeavesEachBladeAsOnAFixedHub) {
  const Model model = BuildModel(SupportedRotorCase());
  const int nz = model.free_dofs();
  const Eigen::VectorXd z = testing::Wavy(nz, 1e-3, 0.3), zd = testing::Wavy(nz, 2e-2, 1.1),
                        zdd = testing::Wavy(nz, 0.5, 2.0);
  BladeDrive drive;
  drive.omega = 40.0;
  drive.omega_dot = 15.0;
  drive.azimuth = 0.7;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.support_count());
  const auto extend = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd e(model.extended_dofs());
    e << x, zero;
    return e;
  };
  const Linearization fixed = EvaluateBlade(model, z, zd, zdd, drive, Jacobians::all);
  const Linearization extended =
      EvaluateBlade(model, extend(z), extend(zd), extend(zdd), drive, Jacobians::all);
  EXPECT_LT((extended.residual.head(nz) - fixed.residual).norm(), 1e-12 * fixed.residual.norm());
  EXPECT_LT((Eigen::MatrixXd(extended.K).topLeftCorner(nz, nz) - Eigen::MatrixXd(fixed.K)).norm(),
            1e-12 * fixed.K.norm());
  EXPECT_LT((Eigen::MatrixXd(extended.M).topLeftCorner(nz, nz) - Eigen::MatrixXd(fixed.M)).norm(),
            1e-12 * fixed.M.norm());
  EXPECT_NEAR(extended.drive_torque, fixed.drive_torque, 1e-12 * std::abs(fixed.drive_torque));
}

}  // namespace
}  // namespace rotorbeam
