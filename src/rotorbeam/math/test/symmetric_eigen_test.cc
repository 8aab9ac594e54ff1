#include "rotorbeam/math/symmetric_eigen.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace rotorbeam {
namespace {

// Two masses m1, m2 on springs k1 (to ground) and k2 (between them): the roots of
// det(K - lambda M) = 0, m1 m2 lambda^2 - (m1 k2 + m2 (k1 + k2)) lambda + k1 k2 = 0.
// Both are sums of a few products, so to 1e-13 relative.
TEST(SymmetricDefinite, TwoMassesOnSpringsHaveTheQuadraticsRoots) {
  const double m1 = 2, m2 = 0.5, k1 = 300, k2 = 40;
  Eigen::MatrixXd K(2, 2), M(2, 2);
  K << k1 + k2, -k2, -k2, k2;
  M << m1, 0, 0, m2;
  const double b = m1 * k2 + m2 * (k1 + k2), disc = std::sqrt(b * b - 4 * m1 * m2 * k1 * k2);
  const SymmetricEigenpairs e = SolveSymmetricDefinite(K, M);
  ASSERT_TRUE(e.ok);
  EXPECT_NEAR(e.lambda(0), (b - disc) / (2 * m1 * m2), 1e-13 * e.lambda(1));
  EXPECT_NEAR(e.lambda(1), (b + disc) / (2 * m1 * m2), 1e-13 * e.lambda(1));
  const SymmetricEigenpairs only = SolveSymmetricDefinite(K, M, Eigenvectors::skipped);
  ASSERT_TRUE(only.ok);
  EXPECT_EQ(only.X.size(), 0);
  EXPECT_NEAR(only.lambda(1), e.lambda(1), 1e-13 * e.lambda(1));
}

// The definition on a random pair with a spread of 1e6 in M: K X = M X diag(lambda) and
// X^T M X = I, to 1e-10 of |K| and 1e-10 (backward-stable Cholesky and QR iteration:
// errors of a few eps times the condition of M, 1e6).
TEST(SymmetricDefinite, EigenpairsSatisfyTheDefinitionAndAreMOrthonormal) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = 12;
  Eigen::MatrixXd A(n, n), B(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = u(rng), B(i, j) = u(rng);
  const Eigen::MatrixXd K = A + A.transpose();
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d(i) = std::pow(10.0, 6.0 * i / (n - 1));
  const Eigen::MatrixXd M = B * B.transpose() * 1e-3 + Eigen::MatrixXd(d.asDiagonal());
  const SymmetricEigenpairs e = SolveSymmetricDefinite(K, M);
  ASSERT_TRUE(e.ok);
  for (int i = 1; i < n; ++i) EXPECT_LE(e.lambda(i - 1), e.lambda(i));
  const Eigen::MatrixXd residual = K * e.X - M * e.X * e.lambda.asDiagonal();
  EXPECT_LT(residual.norm(), 1e-10 * K.norm() * e.X.norm());
  EXPECT_LT((e.X.transpose() * M * e.X - Eigen::MatrixXd::Identity(n, n)).norm(), 1e-10);
}

// A result that is not finite is refused rather than passed on.
TEST(SymmetricDefinite, NonFiniteInputIsNotOk) {
  Eigen::MatrixXd K = Eigen::MatrixXd::Identity(3, 3), M = Eigen::MatrixXd::Identity(3, 3);
  K(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(SolveSymmetricDefinite(K, M).ok);
}

}  // namespace
}  // namespace rotorbeam
