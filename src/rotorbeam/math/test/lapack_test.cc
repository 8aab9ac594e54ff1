#include "rotorbeam/math/lapack.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

namespace rotorbeam {
namespace {

// A random diagonally dominant band matrix (n = 30, kl = 2, ku = 3) with three right-hand
// sides: the band solution equals the dense LU's to 1e-13 relative (both backward stable,
// and the matrix's condition number is below 10).
TEST(Lapack, BandLuSolvesLikeTheDenseLu) {
  const int n = 30, kl = 2, ku = 3, nrhs = 3, ldab = 2 * kl + ku + 1;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - ku); i <= std::min(n - 1, j + kl); ++i)
      A(i, j) = i == j ? 8 + u(rng) : u(rng);
  // Band storage: A(i, j) at row kl + ku + i - j of column j (LAPACK's dgbtrf layout).
  std::vector<double> ab(ldab * n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - ku); i <= std::min(n - 1, j + kl); ++i)
      ab[(kl + ku + i - j) + j * ldab] = A(i, j);
  const Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(n, nrhs, [&] { return u(rng); });
  std::vector<int> ipiv(n);
  ASSERT_EQ(BandLuFactor(n, kl, ku, ab.data(), ldab, ipiv.data()), 0);
  Eigen::MatrixXd X = B;
  ASSERT_EQ(BandLuSolve(n, kl, ku, nrhs, ab.data(), ldab, ipiv.data(), X.data(), n), 0);
  const Eigen::MatrixXd expected = A.partialPivLu().solve(B);
  EXPECT_LT((X - expected).norm(), 1e-13 * expected.norm());
}

// A zero column makes U singular: info names the first zero pivot (1-based).
TEST(Lapack, ASingularBandReportsItsZeroPivot) {
  const int n = 5, kl = 1, ku = 1, ldab = 2 * kl + ku + 1;
  std::vector<double> ab(ldab * n, 0.0);
  for (int j = 0; j < n; ++j)
    if (j != 2)
      for (int i = std::max(0, j - ku); i <= std::min(n - 1, j + kl); ++i)
        ab[(kl + ku + i - j) + j * ldab] = i == j ? 2.0 : -1.0;
  std::vector<int> ipiv(n);
  EXPECT_EQ(BandLuFactor(n, kl, ku, ab.data(), ldab, ipiv.data()), 3);
}

}  // namespace
}  // namespace rotorbeam
