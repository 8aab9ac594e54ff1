#include "rotorbeam/ffr/point_load_jacobian.h"

#include <cmath>

namespace rotorbeam {

// Notation: W = omega~, B = alpha~ + W W, K = B + 2 W omega_flex~, acc the reference point's
// acceleration. The loads of CalcSectionLoads (eqs. 14, 15 with eqs. 5-7) read
//   acc   = a + B u_m + 2 W du_m                                                   (1)
//   force = I00 (g - acc) - K s1                                                   (2)
//   M_g   = s1~ g                                                                  (3)
//   M_i   = -(s1~ acc + CM(K, U2)),  CM(K, U2) = int rho u_A x (K u_A) dA          (4)
// CM is linear in K, with the closed forms
//   CM(alpha~, U2) = J2 alpha,  CM(W W, U2) = -W U2 omega,
//   CM(W omega_flex~, U2) = (U2 omega)~ omega_flex = -omega_flex~ U2 omega         (5)
// (u x (omega x (w x u)) = (u x w)(omega . u) for any u, w). The flexible rotation turns the
// section moments: s1 = R s1_0, U2 = R U0 R^T with R = R(theta) R0; a change dtheta rotates
// R by dphi = J_l(theta) dtheta (left Jacobian), so
//   ds1 = dphi x s1 = -s1~ dphi,  dU2 = dphi~ U2 - U2 dphi~.                       (6)
SectionLoadsAndJacobians CalcSectionLoadsAndJacobians(const SectionPoint& p,
                                                      const Eigen::Vector3d& u_m,
                                                      const Eigen::Vector3d& theta,
                                                      const Eigen::Vector3d& du_m,
                                                      const Eigen::Vector3d& omega_flex,
                                                      const FrameMotion& m) {
  using Eigen::Matrix3d;
  using Eigen::Vector3d;
  SectionLoadsAndJacobians out;
  out.moments = RotateSectionMoments<double>(p, theta);
  out.loads = CalcSectionLoads<double>(p, out.moments, u_m, du_m, omega_flex,
                                       FrameMotionT<double>{m.a, m.omega, m.alpha, m.g});
  const Vector3d& s1 = out.moments.s1;
  const Matrix3d& U2 = out.moments.U2;
  const double I00 = p.I00;
  const Matrix3d I = Matrix3d::Identity();
  const Matrix3d W = Skew<double>(m.omega), s1x = Skew<double>(s1), um_x = Skew<double>(u_m);
  const Matrix3d wf_x = Skew<double>(omega_flex);
  const Matrix3d B = Skew<double>(m.alpha) + W * W;
  const Matrix3d K = B + 2 * W * wf_x;
  const Vector3d acc = m.a + B * u_m + 2 * (W * du_m);  // (1)

  SectionLoadDerivatives& ds = out.d_state;
  ds.setZero();
  // u_m, by (1), (2), (4)
  ds.block<3, 3>(0, 0) = -I00 * B;
  ds.block<3, 3>(6, 0) = -s1x * B;
  // theta, by (6) for dphi, then J_l
  Matrix3d f_phi = K * s1x;                            // (2)
  Matrix3d mg_phi = Skew<double>(m.g) * s1x;           // (3): -g~ ds1
  Matrix3d mi_phi = -Skew<double>(acc) * s1x;          // (4): -ds1~ acc = acc~ ds1
  for (int k = 0; k < 3; ++k) {                        // (4): -CM(K, dU2) for dphi = e_k
    const Matrix3d E = Skew<double>(Vector3d(I.col(k)));
    mi_phi.col(k) -= detail::CrossMoment<double>(K, Matrix3d(E * U2 - U2 * E));
  }
  const Matrix3d J_l = SO3LeftJacobian(theta);
  ds.block<3, 3>(0, 3) = f_phi * J_l;
  ds.block<3, 3>(3, 3) = mg_phi * J_l;
  ds.block<3, 3>(6, 3) = mi_phi * J_l;
  // du_m, by (1)
  ds.block<3, 3>(0, 6) = -2 * I00 * W;
  ds.block<3, 3>(6, 6) = -2 * s1x * W;
  // omega_flex, by (2) and (5): K s1 has 2 W (omega_flex x s1) = -2 W s1~ omega_flex
  ds.block<3, 3>(0, 9) = 2 * W * s1x;
  ds.block<3, 3>(6, 9) = -2 * Skew<double>(Vector3d(U2 * m.omega));

  SectionLoadDerivatives& dm = out.d_frame;
  dm.setZero();
  // a
  dm.block<3, 3>(0, 0) = -I00 * I;
  dm.block<3, 3>(6, 0) = -s1x;
  // omega: d(B x)/d omega = -(omega x x)~ - W x~; d(W x)/d omega = -x~
  const Matrix3d acc_w = -Skew<double>(Vector3d(m.omega.cross(u_m))) - W * um_x -
                         2 * Skew<double>(du_m);  // (1)
  dm.block<3, 3>(0, 3) = -I00 * acc_w + Skew<double>(Vector3d(m.omega.cross(s1))) + W * s1x +
                         2 * Skew<double>(Vector3d(omega_flex.cross(s1)));  // (2)
  dm.block<3, 3>(6, 3) = -s1x * acc_w - Skew<double>(Vector3d(U2 * m.omega)) + W * U2 +
                         2 * wf_x * U2;  // (4) with (5)
  // alpha
  dm.block<3, 3>(0, 6) = I00 * um_x + s1x;                // (1), (2)
  dm.block<3, 3>(6, 6) = s1x * um_x - out.moments.J2;     // (4) with (5)
  // g
  dm.block<3, 3>(0, 9) = I00 * I;
  dm.block<3, 3>(3, 9) = s1x;
  return out;
}

}  // namespace rotorbeam
