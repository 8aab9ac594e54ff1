#include "rotorbeam/math/jet2.h"

#include <gtest/gtest.h>

#include <unsupported/Eigen/AutoDiff>

#include "rotorbeam/math/rotation.h"

namespace rotorbeam {
namespace {

using J3 = Jet2<3>;

// Every operation of Jet2 in one function of three variables, both branches of the
// rotation formulas aside (below).
template <typename T>
T Mixed(const Eigen::Matrix<T, 3, 1>& x) {
  using std::asin;
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T a = sin(x(0) * x(1)) / sqrt(T(1) + x(2) * x(2));
  const T b = asin(T(0.5) * x(0)) - cos(x(1)) * x(2) / (T(2) + x(0));
  // atan2 in its branches: |y| > |x|, and x < 0 with |y| <= |x|
  const T c = atan2(x(1), x(0)) + atan2(x(2) * x(0), x(1) - T(2));
  return a + b * b + c - T(3) / (x(0) + T(4)) + x.squaredNorm() - T(2) * x(1);
}

Eigen::Vector3d Gradient(const Eigen::Vector3d& x) {
  using AD = Eigen::AutoDiffScalar<Eigen::Vector3d>;
  Eigen::Matrix<AD, 3, 1> a;
  for (int i = 0; i < 3; ++i) a(i) = AD(x(i), 3, i);
  return Mixed<AD>(a).derivatives();
}

// Value, gradient and Hessian against central differences of the value (step 1e-4: the
// truncation error ~h^2 f'''' ~ 1e-8, the round-off ~1e-16/h^2 ~ 1e-8 for the second
// differences; tolerance 1e-6).
TEST(Jet2, GradientAndHessianMatchCentralDifferences) {
  const Eigen::Vector3d x(0.4, -0.7, 1.3);
  Eigen::Matrix<J3, 3, 1> a;
  for (int i = 0; i < 3; ++i) a(i) = J3::Variable(x(i), i);
  const J3 f = Mixed<J3>(a);
  EXPECT_DOUBLE_EQ(f.v, Mixed<double>(x));
  const double h = 1e-4;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(i);
    EXPECT_NEAR(f.g(i), (Mixed<double>(x + e) - Mixed<double>(x - e)) / (2 * h), 1e-6) << i;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(j);
      const double fd = (Mixed<double>(x + e + d) - Mixed<double>(x + e - d) -
                         Mixed<double>(x - e + d) + Mixed<double>(x - e - d)) /
                        (4 * h * h);
      EXPECT_NEAR(f.h(i, j), fd, 1e-6) << i << ", " << j;
    }
  }
}

// The Hessian against first-order AD of the gradient (Eigen's AutoDiff, an independent
// implementation) with central differences (step 1e-6: error ~1e-10), and symmetric.
TEST(Jet2, HessianIsTheJacobianOfTheGradient) {
  const Eigen::Vector3d x(-0.9, 0.3, 0.2);
  Eigen::Matrix<J3, 3, 1> a;
  for (int i = 0; i < 3; ++i) a(i) = J3::Variable(x(i), i);
  const J3 f = Mixed<J3>(a);
  EXPECT_LT((f.g - Gradient(x)).norm(), 1e-14 * Gradient(x).norm());
  const double h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(j);
    const Eigen::Vector3d col = (Gradient(x + d) - Gradient(x - d)) / (2 * h);
    EXPECT_LT((f.h.col(j) - col).norm(), 1e-8) << j;
  }
  EXPECT_LT((f.h - f.h.transpose()).norm(), 1e-15 * f.h.norm());
}

// Through the rotation formulas of math/rotation.h, both of their branches (the series below
// a squared angle of 1e-6 and the closed form above), against nested first-order AD.
TEST(Jet2, RotationFormulasAgreeWithNestedAutoDiff) {
  using Inner = Eigen::AutoDiffScalar<Eigen::Vector3d>;
  using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, 3, 1>>;
  for (const Eigen::Vector3d& theta :
       {Eigen::Vector3d(0.3, -0.2, 0.5), Eigen::Vector3d(2e-4, -1e-4, 3e-4)}) {
    Vec3<J3> tj;
    Vec3<Outer> tn;
    for (int i = 0; i < 3; ++i) {
      tj(i) = J3::Variable(theta(i), i);
      tn(i).value() = Inner(theta(i), 3, i);
      tn(i).derivatives().resize(3);
      for (int k = 0; k < 3; ++k)
        tn(i).derivatives()(k) = Inner(i == k ? 1.0 : 0.0, Eigen::Vector3d::Zero());
    }
    // A rotation vector out of a rotated matrix: R(theta) R(c) with c fixed, back to a vector.
    const Eigen::Matrix3d Rc = RotationFromVector<double>(Eigen::Vector3d(0.1, 0.05, -0.2));
    const Vec3<J3> vj =
        RotationVectorFromMatrix<J3>(Mat3<J3>(RotationFromVector<J3>(tj) * Rc.cast<J3>()));
    const Vec3<Outer> vn = RotationVectorFromMatrix<Outer>(
        Mat3<Outer>(RotationFromVector<Outer>(tn) * Rc.cast<Outer>()));
    const Mat3<J3> Rj = RotationFromVector<J3>(tj);
    const Mat3<Outer> Rn = RotationFromVector<Outer>(tn);
    const auto compare = [&](const J3& a, const Outer& b) {
      EXPECT_NEAR(a.v, b.value().value(), 1e-15);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(a.g(i), b.value().derivatives()(i), 1e-14);
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(a.h(i, k), b.derivatives()(i).derivatives()(k), 1e-13);
      }
    };
    for (int i = 0; i < 3; ++i) {
      compare(vj(i), vn(i));
      for (int k = 0; k < 3; ++k) compare(Rj(i, k), Rn(i, k));
    }
  }
}

}  // namespace
}  // namespace rotorbeam
