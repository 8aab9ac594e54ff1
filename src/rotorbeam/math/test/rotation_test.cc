#include "rotorbeam/math/rotation.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>

namespace rotorbeam {
namespace {

constexpr double kTol = 1e-14;

TEST(Rotation, SkewIsTheCrossProductOfEq3) {
  const Eigen::Vector3d a(0.3, -1.2, 2.0), b(-0.7, 0.4, 1.1);
  EXPECT_LT((Skew<double>(a) * b - a.cross(b)).norm(), kTol);
}

TEST(Rotation, RodriguesMatchesAngleAxis) {
  for (const Eigen::Vector3d& theta :
       {Eigen::Vector3d(0.3, -0.2, 0.5), Eigen::Vector3d(1e-5, 2e-5, -1e-5),
        Eigen::Vector3d(0, 0, 2.5), Eigen::Vector3d(0, 0, 0)}) {
    const double angle = theta.norm();
    const Eigen::Matrix3d expected =
        angle > 0 ? Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix()
                  : Eigen::Matrix3d::Identity();
    EXPECT_LT((RotationFromVector<double>(theta) - expected).norm(), kTol) << theta.transpose();
  }
}

TEST(Rotation, RotationVectorInvertsRodrigues) {
  for (const Eigen::Vector3d& theta :
       {Eigen::Vector3d(0.3, -0.2, 0.5), Eigen::Vector3d(1e-6, 2e-6, -1e-6),
        Eigen::Vector3d(0.0, 1.2, 0.0), Eigen::Vector3d(0, 0, 0)}) {
    EXPECT_LT((RotationVectorFromMatrix<double>(RotationFromVector<double>(theta)) - theta).norm(),
              1e-13)
        << theta.transpose();
  }
}

TEST(Rotation, RotateByVectorIsTheRotationMatrixTimesTheVector) {
  const Eigen::Vector3d v(0.4, -1.3, 0.7);
  for (const Eigen::Vector3d& theta :
       {Eigen::Vector3d(0.3, -0.2, 0.5), Eigen::Vector3d(1e-5, 2e-5, -1e-5),
        Eigen::Vector3d(0, 0, 2.5), Eigen::Vector3d(0, 0, 0)}) {
    EXPECT_LT((RotateByVector<double>(theta, v) - RotationFromVector<double>(theta) * v).norm(),
              kTol)
        << theta.transpose();
  }
}

// Up to 180 degrees; at 180 the vector's sign is a choice, so its rotation is compared.
TEST(Rotation, RotationVectorOfAnyAngleInvertsRodrigues) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (double angle : {0.0, 1e-7, 0.3, 1.5, M_PI / 2, 2.5, 3.1, M_PI - 1e-6}) {
    const Eigen::Vector3d theta = angle * axis;
    EXPECT_LT((RotationVectorOfAnyAngle<double>(RotationFromVector<double>(theta)) - theta).norm(),
              1e-9 * std::max(angle, 1e-7))
        << angle;
  }
  const Eigen::Vector3d axes[] = {axis, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()};
  for (const Eigen::Vector3d& a : axes) {
    const Eigen::Matrix3d R = RotationFromVector<double>(Eigen::Vector3d(M_PI * a));
    const Eigen::Vector3d theta = RotationVectorOfAnyAngle<double>(R);
    EXPECT_NEAR(theta.norm(), M_PI, 1e-12);
    EXPECT_LT((RotationFromVector<double>(theta) - R).norm(), 1e-12);
  }
}

TEST(Rotation, AxisRotationsAreRightHanded) {
  // About +x: y goes to z (docs/case-file.md: positive pitch puts the leading edge up).
  EXPECT_LT((RotX(M_PI / 2) * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), kTol);
  EXPECT_LT((RotY(M_PI / 2) * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(), kTol);
  EXPECT_LT((RotZ(M_PI / 2) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), kTol);
}

// J_l against its definition: R(theta + h e_k) R(theta)^T = I + h (J_l e_k)~ + O(h^2), by
// central differences (error h^2 and eps / h: 1e-10 at h = 1e-5; tolerance 1e-9).
TEST(SO3LeftJacobian, MatchesCentralDifferencesOfTheRotation) {
  // a large rotation, both sides of the series switch at 0.1 rad, and a tiny one (the series
  // of the Rodrigues coefficients too)
  const Eigen::Vector3d axis = Eigen::Vector3d(0.06, -0.05, 0.0663).normalized();
  for (const Eigen::Vector3d& theta :
       {Eigen::Vector3d(0.6, -0.8, 0.5), Eigen::Vector3d(0.0999 * axis),
        Eigen::Vector3d(0.1001 * axis), Eigen::Vector3d(3e-5, -5e-5, 2e-5)}) {
    const Eigen::Matrix3d J = SO3LeftJacobian(theta);
    const Eigen::Matrix3d Rt = RotationFromVector<double>(theta).transpose();
    const double h = 1e-5;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(k);
      const Eigen::Matrix3d dR = (RotationFromVector<double>(Eigen::Vector3d(theta + e)) -
                                  RotationFromVector<double>(Eigen::Vector3d(theta - e))) *
                                 Rt / (2 * h);
      const Eigen::Vector3d dphi(dR(2, 1), dR(0, 2), dR(1, 0));
      EXPECT_LT((J.col(k) - dphi).norm(), 1e-9) << "|theta| = " << theta.norm() << ", k = " << k;
    }
  }
}

}  // namespace
}  // namespace rotorbeam
