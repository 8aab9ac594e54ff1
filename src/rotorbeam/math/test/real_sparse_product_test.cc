#include "rotorbeam/math/real_sparse_product.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace rotorbeam {
namespace {

// Against the dense complex product, on a random unsymmetric sparse matrix with an empty
// row and column: the same sums in another order, so to 1e-14 of the column norms.
TEST(RealSparseTimes, EqualsTheDenseComplexProduct) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = 37, m = 5;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != 3 && j != 11 && std::abs(i - j) < 4 + (i % 3)) t.emplace_back(i, j, u(rng));
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::MatrixXcd X(n, m);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < m; ++c) X(i, c) = {u(rng), u(rng)};
  const Eigen::MatrixXcd expected = Eigen::MatrixXd(A).cast<std::complex<double>>() * X;
  const Eigen::MatrixXcd got = RealSparseTimes(A, X);
  ASSERT_EQ(got.rows(), n);
  ASSERT_EQ(got.cols(), m);
  for (int c = 0; c < m; ++c)
    EXPECT_LT((got.col(c) - expected.col(c)).norm(), 1e-14 * expected.col(c).norm()) << c;
  EXPECT_EQ(got.row(3).norm(), 0.0);
}

}  // namespace
}  // namespace rotorbeam
