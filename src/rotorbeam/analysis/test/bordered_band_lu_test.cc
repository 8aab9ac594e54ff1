// The bordered banded LU against dense LU (random matrices with pivoting forced), against
// its backward-error guarantee, and against the general sparse LU on a blade's own matrices.

#include "rotorbeam/analysis/bordered_band_lu.h"

#include <Eigen/SparseLU>
#include <gtest/gtest.h>
#include <cstdlib>
#include <limits>
#include <link.h>
#include <random>
#include <string>

#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "support/test_cases.h"

namespace rotorbeam {
namespace {

// A random n x n matrix banded (kl, ku) but for `border` full rows and columns at the end,
// with a small diagonal so that partial pivoting must interchange rows.
Eigen::SparseMatrix<double> RandomBordered(int n, int kl, int ku, int border, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Triplet<double>> t;
  const int nb = n - border;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const bool band = i < nb && j < nb && i - j <= kl && j - i <= ku;
      if (band || i >= nb || j >= nb) t.emplace_back(i, j, (i == j ? 1e-3 : 1.0) * u(gen));
    }
  Eigen::SparseMatrix<double> P(n, n);
  P.setFromTriplets(t.begin(), t.end());
  return P;
}

double InfNorm(const Eigen::MatrixXd& A) { return A.cwiseAbs().rowwise().sum().maxCoeff(); }

// The normwise backward error ||b - P x|| / (||P|| ||x|| + ||b||), infinity norm.
double BackwardError(const Eigen::MatrixXd& P, const Eigen::VectorXd& x,
                     const Eigen::VectorXd& b) {
  return InfNorm(b - P * x) / (InfNorm(P) * InfNorm(x) + InfNorm(b));
}

// The guarantee of the bordered banded LU (bordered_band_lu.h): every solution has a backward
// error of at most kBackwardError, whichever LAPACK does the band's arithmetic, and so a
// forward error within the perturbation bound 2 cond(P) eta / (1 - cond(P) eta) [Higham 2002,
// Theorem 7.2] of the exact solution, as dense partial-pivoting LU's is: the two agree within
// the sum of those bounds. (A fixed 1e-10 was tighter than that: these matrices have cond(P)
// up to ~1e5.) Random bordered band matrices with a small diagonal (pivoting forced), among
// them some whose banded block A is far worse conditioned than P (cond(A) ~ 1e8 beside
// cond(P) ~ 1e3: A nearly singular in a direction the border sees), where the first banded
// solve misses the bound and is refined.
TEST(BorderedBandLU, BackwardErrorIsWithinItsBoundForEveryBorderAndBandwidth) {
  int refined = 0;
  for (int border : {0, 1, 3, 4}) {
    for (auto [kl, ku] : {std::pair{1, 1}, {3, 7}, {7, 3}, {15, 15}}) {
      const int n = 60;
      const Eigen::SparseMatrix<double> P = RandomBordered(n, kl, ku, border, 17 * border + kl);
      const Eigen::MatrixXd P_dense(P);
      const double cond_P = InfNorm(P_dense) * InfNorm(P_dense.inverse());
      const std::string where = "border " + std::to_string(border) + ", kl " +
                                std::to_string(kl) + ", ku " + std::to_string(ku);
      BorderedBandLU lu;
      ASSERT_TRUE(lu.Factorize(P, border)) << where;
      EXPECT_EQ(lu.lower_bandwidth(), kl) << where;
      EXPECT_EQ(lu.upper_bandwidth(), ku) << where;
      const Eigen::PartialPivLU<Eigen::MatrixXd> dense(P_dense);
      for (const Eigen::VectorXd& b :
           {Eigen::VectorXd(Eigen::VectorXd::LinSpaced(n, -1, 2)),
            Eigen::VectorXd(Eigen::VectorXd::Ones(n)),
            Eigen::VectorXd(Eigen::VectorXd::Unit(n, n - 1)),
            Eigen::VectorXd(Eigen::VectorXd::LinSpaced(n, 0, n - 1).array().sin())}) {
        const Eigen::VectorXd x = lu.Solve(b);
        const double eta = BackwardError(P_dense, x, b);
        EXPECT_LE(eta, BorderedBandLU::kBackwardError) << where;
        const Eigen::VectorXd ref = dense.solve(b);
        const double eta_ref = BackwardError(P_dense, ref, b);
        auto bound = [&](double e) { return 2 * cond_P * e / (1 - cond_P * e); };
        EXPECT_LE(InfNorm(x - ref), (bound(eta) + bound(eta_ref)) * InfNorm(ref)) << where;
      }
      refined += lu.refinements() > 0;
    }
  }
  EXPECT_GE(refined, 1);
}

// A banded block with a pivot of 1e-300 (cond(A) ~ 1e300) beside a border that sees that
// DOF and makes P regular (cond(P) ~ 10): the elimination's Schur complement is ~1e300
// and x1 = A^-1 (b1 - B x2) cancels numbers of that size, so that no refinement recovers
// it; the general LU takes over in the first solve and meets the bound. (Nearly singular A
// of cond ~1e16 from round-off alone, tried, are recovered by one refinement step.)
TEST(BorderedBandLU, AnEliminationThatRefinementCannotRecoverFallsBackToTheGeneralLU) {
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(6, 6);
  dense.diagonal() << 2.1, 1.3e-300, 1.7, 2.3, 1.9, 0;
  dense(3, 2) = dense(2, 3) = 0.7;
  dense(0, 5) = dense(5, 0) = 0.3;
  dense(1, 5) = dense(5, 1) = 1.1;
  const Eigen::SparseMatrix<double> P = dense.sparseView();
  BorderedBandLU lu;
  ASSERT_TRUE(lu.Factorize(P, 1));
  EXPECT_TRUE(lu.banded());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(6, 1, 6).array().sin();
  const Eigen::VectorXd x = lu.Solve(b);
  EXPECT_LE(BackwardError(dense, x, b), BorderedBandLU::kBackwardError);
  EXPECT_FALSE(lu.banded());
  EXPECT_EQ(lu.refinements(), BorderedBandLU::kMaxRefinements);
}

// The LAPACK the test runs with is the one the environment names (CTest's lapack_* tests put
// each implementation first on the library path; outside them there is nothing to check).
// It is loaded on the first factorization.
TEST(BorderedBandLU, LapackIsTheOneNamed) {
  const char* expected = std::getenv("ROTORBEAM_EXPECT_LAPACK");
  if (expected == nullptr) GTEST_SKIP() << "ROTORBEAM_EXPECT_LAPACK is not set";
  BorderedBandLU lu;
  ASSERT_TRUE(lu.Factorize(RandomBordered(20, 2, 2, 1, 5), 1));
  ASSERT_TRUE(lu.banded());
  std::string loaded;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        const std::string name = info->dlpi_name;
        if (name.find("liblapack.so") != std::string::npos) *static_cast<std::string*>(out) = name;
        return 0;
      },
      &loaded);
  EXPECT_EQ(loaded.rfind(expected, 0), 0u) << "loaded " << loaded << ", expected in " << expected;
}

// A singular banded block beside a border that makes P regular: the general LU solves it;
// a singular P is refused.
TEST(BorderedBandLU, ASingularBandedBlockFallsBackToTheGeneralLU) {
  Eigen::SparseMatrix<double> P = RandomBordered(20, 2, 2, 1, 5);
  for (int i = 0; i < 19; ++i) P.coeffRef(i, 4) = 0;  // column 4 of A zero, not of the border
  P.coeffRef(19, 4) = 1.0;
  P.prune(0.0);
  BorderedBandLU lu;
  ASSERT_TRUE(lu.Factorize(P, 1));
  EXPECT_FALSE(lu.banded());
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(20);
  EXPECT_LT((P * lu.Solve(b) - b).norm(), 1e-12 * b.norm() * P.norm());
  P.coeffRef(19, 4) = 0;
  P.prune(0.0);
  EXPECT_FALSE(lu.Factorize(P, 1));
}

// An articulated blade's shifted stiffness K + sigma D + sigma^2 M (three hinges as the
// border): the same solution as the general sparse LU to 1e-12 relative.
TEST(BorderedBandLU, AgreesWithSparseLUOnAnArticulatedBlade) {
  const Model m = BuildModel(testing::ArticulatedBladeCase());
  const EquilibriumResult eq = SolveEquilibrium(m, 40.0, EquilibriumOptions{}, nullptr);
  ASSERT_TRUE(eq.converged);
  const Linearization lin = Linearize(m, eq.q, SteadyDrive(m, 40.0));
  const double sigma = -3.0;
  const Eigen::SparseMatrix<double> P = lin.K + sigma * lin.D + sigma * sigma * lin.M;
  BorderedBandLU lu;
  ASSERT_TRUE(lu.Factorize(P, m.hinge_count()));
  EXPECT_TRUE(lu.banded());
  EXPECT_LT(lu.lower_bandwidth() + lu.upper_bandwidth(), 40);
  Eigen::SparseLU<Eigen::SparseMatrix<double>> sparse(P);
  ASSERT_EQ(sparse.info(), Eigen::Success);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(P.rows(), 1, -1);
  const Eigen::VectorXd x = lu.Solve(b);
  const Eigen::VectorXd ref = sparse.solve(b);
  EXPECT_LT((x - ref).norm(), 1e-12 * ref.norm());
  EXPECT_LT((P * x - b).norm(), 1e-12 * (P.norm() * x.norm()));
}

}  // namespace
}  // namespace rotorbeam
