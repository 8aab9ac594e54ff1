#pragma once
// Rotations: the cross-product (tilde) operator of paper eq. (3), the exact rotation of a
// rotation vector (Rodrigues) and its inverse. Templated on the scalar so that automatic
// differentiation (Eigen AutoDiff) passes through; written without a square root at zero.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace rotorbeam {

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

/// a~ of paper eq. (3): Skew(a) * b = a x b.
template <typename T>
Mat3<T> Skew(const Vec3<T>& a) {
  Mat3<T> m;
  m << T(0), -a(2), a(1), a(2), T(0), -a(0), -a(1), a(0), T(0);
  return m;
}

/// Rotation about x, y, z by angle [rad] (right-handed, active).
inline Eigen::Matrix3d RotX(double a) {
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
inline Eigen::Matrix3d RotY(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
inline Eigen::Matrix3d RotZ(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}

namespace detail {
// sin(t)/t and (1-cos t)/t^2 as functions of t^2, smooth through t = 0.
template <typename T>
void RodriguesCoefficients(const T& t2, T* a, T* b) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (t2 < 1e-6) {
    *a = T(1) - t2 / T(6) + t2 * t2 / T(120);
    *b = T(0.5) - t2 / T(24) + t2 * t2 / T(720);
  } else {
    const T t = sqrt(t2);
    *a = sin(t) / t;
    *b = (T(1) - cos(t)) / t2;
  }
}
}  // namespace detail

/// Exact rotation matrix of the rotation vector theta (axis * angle [rad]), Rodrigues:
/// R = I + sin(t)/t theta~ + (1-cos t)/t^2 theta~ theta~.
template <typename T>
Mat3<T> RotationFromVector(const Vec3<T>& theta) {
  T a, b;
  detail::RodriguesCoefficients(T(theta.squaredNorm()), &a, &b);
  const Mat3<T> k = Skew<T>(theta);
  return Mat3<T>::Identity() + a * k + b * (k * k);
}

/// R(theta) v without the matrix (Rodrigues on the vector): v + sin(t)/t theta x v +
/// (1-cos t)/t^2 theta x (theta x v).
template <typename T>
Vec3<T> RotateByVector(const Vec3<T>& theta, const Vec3<T>& v) {
  T a, b;
  detail::RodriguesCoefficients(T(theta.squaredNorm()), &a, &b);
  const Vec3<T> tv = theta.cross(v);
  return v + a * tv + b * theta.cross(tv);
}

/// The left Jacobian of SO(3) at the rotation vector theta [rad]: a change dtheta turns
/// R(theta) into R(theta + dtheta) = R(dphi) R(theta) with dphi = J_l dtheta, to first order;
/// J_l = I + (1-cos t)/t^2 theta~ + (t - sin t)/t^3 theta~^2. (t - sin t)/t^3 as a function
/// of t^2: the difference t - sin t cancels about log10(6/t^2) digits (3 at t = 0.1, all at
/// t = 1e-8), so below t = 0.1 its series, whose first neglected term t^10/13! is below
/// 2e-20 there.
inline Eigen::Matrix3d SO3LeftJacobian(const Eigen::Vector3d& theta) {
  const double t2 = theta.squaredNorm();
  double a, b, c;
  detail::RodriguesCoefficients(t2, &a, &b);  // b = (1 - cos t)/t^2
  if (t2 < 1e-2) {
    c = 1.0 / 6 - t2 / 120 * (1 - t2 / 42 * (1 - t2 / 72 * (1 - t2 / 110)));
  } else {
    const double t = std::sqrt(t2);
    c = (t - std::sin(t)) / (t2 * t);
  }
  const Eigen::Matrix3d k = Skew<double>(theta);
  return Eigen::Matrix3d::Identity() + b * k + c * (k * k);
}

/// Rotation vector of a rotation matrix whose angle is below 90 degrees (the deformational
/// rotations of an element): theta = asin(s)/s * vee(skew part), s = |vee|.
namespace detail {
// vee of the skew part (r - r^T)/2: sin(t) times the axis.
template <typename T>
Vec3<T> SkewVee(const Mat3<T>& r) {
  return Vec3<T>(T(0.5) * (r(2, 1) - r(1, 2)), T(0.5) * (r(0, 2) - r(2, 0)),
                 T(0.5) * (r(1, 0) - r(0, 1)));
}
// asin(s)/s = t / sin(t) by its series in s^2 = sin^2(t), for s^2 below 1e-6 (the first
// neglected term, 5 s^6 / 112, below 5e-20).
template <typename T>
T SmallAngleRatio(const T& s2) {
  return T(1) + s2 / T(6) + T(3) * s2 * s2 / T(40);
}
}  // namespace detail

template <typename T>
Vec3<T> RotationVectorFromMatrix(const Mat3<T>& r) {
  using std::asin;
  using std::sqrt;
  const Vec3<T> v = detail::SkewVee(r);
  const T s2 = v.squaredNorm();
  if (s2 < 1e-6) return detail::SmallAngleRatio(s2) * v;
  const T s = sqrt(s2);
  return asin(s) / s * v;
}

/// Rotation vector of any rotation matrix, its angle t in [0, pi], t = atan2(sin t, cos t)
/// from the skew part's size and the trace. Up to 90 degrees t / sin(t) times vee(skew part)
/// (near t = 0 the series of asin(s)/s, as RotationVectorFromMatrix); beyond, where the skew
/// part shrinks to nothing at 180 degrees, the axis a from the symmetric part,
/// (R + R^T)/2 - cos(t) I = (1 - cos t) a a^T, its sign that of the skew part.
template <typename T>
Vec3<T> RotationVectorOfAnyAngle(const Mat3<T>& r) {
  using std::atan2;
  using std::sqrt;
  const Vec3<T> v = detail::SkewVee(r);
  const T c = T(0.5) * (r(0, 0) + r(1, 1) + r(2, 2) - T(1));
  const T s2 = v.squaredNorm();
  if (!(c < 0.0)) {
    if (s2 < 1e-6) return detail::SmallAngleRatio(s2) * v;
    const T s = sqrt(s2);
    return atan2(s, c) / s * v;
  }
  int k = 0;  // the largest diagonal entry of a a^T, at least 1/3
  for (int i = 1; i < 3; ++i)
    if (r(k, k) - r(i, i) < 0.0) k = i;
  const Mat3<T> aa = (T(0.5) * (r + r.transpose()) - c * Mat3<T>::Identity()) / (T(1) - c);
  Vec3<T> a = aa.col(k) / sqrt(aa(k, k));
  if (a.dot(v) < 0.0) a = -a;
  return atan2(sqrt(s2), c) * a;
}

}  // namespace rotorbeam
