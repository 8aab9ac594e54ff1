#pragma once
// The inertial and gravitational loads of one section's particles (paper eqs. 14, 15 before
// the projection with S), for any scalar type (automatic differentiation); their analytic
// Jacobians are in point_load_jacobian.h.

#include "rotorbeam/ffr/section_moments.h"

namespace rotorbeam {

/// The FFR's motion (FFR components): origin acceleration a, angular velocity omega and
/// acceleration alpha, gravitational acceleration g.
template <typename T>
struct FrameMotionT {
  Vec3<T> a, omega, alpha, g;
};

/// Force on the section's particles and moment about its reference point, FFR components.
template <typename T>
struct SectionLoads {
  Vec3<T> force;             ///< int rho (g - acc) dA
  Vec3<T> moment_gravity;    ///< int rho u_A~ g dA
  Vec3<T> moment_inertial;   ///< -int rho u_A~ acc dA
};

namespace detail {
// int rho u_A x (B u_A) dA for a 3x3 matrix B, from U2 = int rho u_A u_A^T dA:
// with C = B U2, (u x B u)_i = eps_ijk C_kj.
template <typename T>
Vec3<T> CrossMoment(const Mat3<T>& B, const Mat3<T>& U2) {
  const Mat3<T> C = B * U2;
  return Vec3<T>(C(2, 1) - C(1, 2), C(0, 2) - C(2, 0), C(1, 0) - C(0, 1));
}
}  // namespace detail

/// Eq. (15) with the alpha term, and eq. (14), at a section point from the reference point's
/// position u_m (FFR, from the origin), its section moments sm (eqs. 5-7, rotated by the
/// flexible rotation), the rates du_m and omega_flex; the relative acceleration (the
/// M_ff r_I'' part) is not in. The particle at u_m + u_A accelerates by
/// acc = a + (alpha~ + omega~ omega~)(u_m + u_A) + 2 omega~ (du_m + omega_flex~ u_A);
/// integrated over the section with the moments of eqs. (5)-(7).
template <typename T>
SectionLoads<T> CalcSectionLoads(const SectionPoint& p, const SectionMomentsFFR<T>& sm,
                                 const Vec3<T>& u_m, const Vec3<T>& du_m,
                                 const Vec3<T>& omega_flex, const FrameMotionT<T>& m) {
  const Mat3<T> W = Skew<T>(m.omega);
  const Mat3<T> B = Skew<T>(m.alpha) + W * W;
  const T I00(p.I00);
  const Vec3<T> acc = m.a + B * u_m + T(2) * (W * du_m);  // of the reference point
  SectionLoads<T> out;
  out.force = I00 * (m.g - acc) - B * sm.s1 - T(2) * (W * omega_flex.cross(sm.s1));
  out.moment_gravity = sm.s1.cross(m.g);
  out.moment_inertial = -(sm.s1.cross(acc) + detail::CrossMoment<T>(B, sm.U2) +
                          T(2) * detail::CrossMoment<T>(Mat3<T>(W * Skew<T>(omega_flex)), sm.U2));
  return out;
}

/// The same at the flexible rotation theta [rad] (T(r_I) exact): the form that automatic
/// differentiation passes through.
template <typename T>
SectionLoads<T> CalcSectionLoads(const SectionPoint& p, const Vec3<T>& u_m, const Vec3<T>& theta,
                                 const Vec3<T>& du_m, const Vec3<T>& omega_flex,
                                 const FrameMotionT<T>& m) {
  return CalcSectionLoads<T>(p, RotateSectionMoments<T>(p, theta), u_m, du_m, omega_flex, m);
}

}  // namespace rotorbeam
