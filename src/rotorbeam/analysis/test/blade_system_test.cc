// The assembled blade equations: linearization against central differences of the
// residual, and the structure of the matrices (symmetry, definiteness, skew gyroscopics).

#include "rotorbeam/analysis/blade_system.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "rotorbeam/analysis/equilibrium.h"
#include "support/test_cases.h"

namespace rotorbeam {
namespace {

Eigen::VectorXd SomeState(int n) {
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q(i) = 1e-3 * std::sin(0.7 * i + 0.3);
  return q;
}

TEST(BladeSystem, TangentStiffnessMatchesCentralDifferencesOfTheResidual) {
  for (ShapeFunctions sf : {ShapeFunctions::complemented, ShapeFunctions::translational}) {
    Case c = testing::GeneralBladeCase();
    c.model.shape_functions = sf;
    const Model m = BuildModel(c);
    const BladeDrive mo = SteadyDrive(m, c.rotor.omega);
    const Eigen::VectorXd q = SomeState(m.free_dofs());
    const Linearization lin = Linearize(m, q, mo);
    const Eigen::MatrixXd K = lin.K;
    EXPECT_LT((lin.residual - CalcResidual(m, q, mo)).norm(), 1e-12 * lin.residual.norm());
    Eigen::MatrixXd fd(m.free_dofs(), m.free_dofs());
    const double h = 1e-7;
    for (int j = 0; j < m.free_dofs(); ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp(j) += h;
      qm(j) -= h;
      fd.col(j) = (CalcResidual(m, qp, mo) - CalcResidual(m, qm, mo)) / (2 * h);
    }
    // central differences with h = 1e-7: truncation and round-off both ~1e-7 relative
    EXPECT_LT((K - fd).norm(), 1e-6 * K.norm());
  }
}

TEST(BladeSystem, MassMatrixIsSymmetricPositiveDefinite) {
  const Case c = testing::GeneralBladeCase();
  const Model m = BuildModel(c);
  const Linearization lin =
      Linearize(m, SomeState(m.free_dofs()), SteadyDrive(m, c.rotor.omega));
  const Eigen::MatrixXd M = lin.M;
  EXPECT_LT((M - M.transpose()).norm(), 1e-14 * M.norm());
  Eigen::LLT<Eigen::MatrixXd> llt(M);
  EXPECT_EQ(llt.info(), Eigen::Success);
}

TEST(BladeSystem, GyroscopicMatrixOfTheComplementedFormulationIsSkew) {
  // D = 2 int rho S^T omega~ S dV is skew-symmetric for the complemented S.
  const Case c = testing::GeneralBladeCase();
  const Model m = BuildModel(c);
  const Linearization lin =
      Linearize(m, SomeState(m.free_dofs()), SteadyDrive(m, c.rotor.omega));
  const Eigen::MatrixXd D = lin.D;
  EXPECT_GT(D.norm(), 0.0);
  EXPECT_LT((D + D.transpose()).norm(), 1e-12 * D.norm());
}

TEST(BladeSystem, NonRotatingTangentStiffnessIsSymmetric) {
  Case c = testing::GeneralBladeCase(0.0);
  c.rotor.gravity.setZero();
  const Model m = BuildModel(c);
  const Linearization lin = Linearize(m, SomeState(m.free_dofs()), SteadyDrive(m, 0.0));
  const Eigen::MatrixXd K = lin.K;
  EXPECT_LT((K - K.transpose()).norm(), 1e-10 * K.norm());
}

TEST(BladeSystem, EquilibriumOfTheGeneralBladeConverges) {
  for (ShapeFunctions sf : {ShapeFunctions::complemented, ShapeFunctions::translational}) {
    Case c = testing::GeneralBladeCase(60.0);
    c.model.shape_functions = sf;
    const Model m = BuildModel(c);
    const EquilibriumResult eq = SolveEquilibrium(m, c.rotor.omega);
    ASSERT_TRUE(eq.converged) << eq.message;
    const BladeDrive mo = SteadyDrive(m, c.rotor.omega);
    const double scale = CalcResidual(m, eq.q, SteadyDrive(m, 0.0, 0.0)).norm();
    EXPECT_LT(CalcResidual(m, eq.q, mo).norm(), 1e-9 * scale);
  }
}

TEST(BladeSystem, RootLoadsBalanceTheCentrifugalForceOfARigidlySpinningBlade) {
  // A stiff straight blade from r0 to r0 + L spinning at omega: the blade pulls the root
  // outward with m omega^2 r_cg (Newton's second law for the whole blade).
  testing::UniformBeam b;
  b.EA = 1e12;
  b.EI_flap = b.EI_lag = 1e10;
  Case c = testing::UniformBeamCase(b, 30.0);
  RootStep off;
  off.kind = RootStep::Kind::offset;
  off.offset = Eigen::Vector3d(0.5, 0, 0);
  c.root = {off};
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, 30.0);
  ASSERT_TRUE(eq.converged);
  const RootLoads r = CalcRootLoads(m, eq.q, SteadyDrive(m, 30.0));
  const double expected = b.I00 * b.length * 900.0 * (0.5 + 0.5 * b.length);
  EXPECT_NEAR(r.force(0), expected, 1e-6 * expected);
  EXPECT_LT(r.force.tail<2>().norm(), 1e-6 * expected);
}

}  // namespace
}  // namespace rotorbeam

namespace rotorbeam {
namespace {

// No load on a bent axis: the internal force of the undeformed state is round-off, not 0;
// the equilibrium is the undeformed state (a regression: the relative test alone never
// converged there).
TEST(BladeSystem, UnloadedBentBladeIsInEquilibriumUndeformed) {
  Case c = testing::GeneralBladeCase(0.0);
  c.rotor.gravity.setZero();
  const Model m = BuildModel(c);
  const EquilibriumResult eq = SolveEquilibrium(m, 0.0);
  ASSERT_TRUE(eq.converged) << eq.message;
  EXPECT_LT(eq.q.lpNorm<Eigen::Infinity>(), 1e-12);
}

}  // namespace
}  // namespace rotorbeam
