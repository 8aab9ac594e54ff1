#pragma once
// One FFR beam element's share of eq. (1), in one pass over its mass points: the rows of the
// floating frame's rigid-body coordinates (the origin's translation R and the frame's
// rotation theta) and of the element's flexible DOFs, for the mass matrix (eqs. 11-13) and
// the inertial and gravitational loads (eqs. 14, 15), with their exact first derivatives by
// the element's DOFs and rates and by the frame's motion. The blocks of the latter by the
// origin's acceleration a and the angular acceleration alpha are the rigid-body mass terms
// m_RR, S_t and J_theta_theta of eqs. (8)-(10): -dQ_R/da = m_RR 1, -dQ_R/dalpha = -S_t~,
// -dQ_theta/da = S_t~, -dQ_theta/dalpha = J_theta_theta.

#include <Eigen/Core>

#include "rotorbeam/beam/beam_element.h"
#include "rotorbeam/ffr/frame_motion.h"
#include "rotorbeam/ffr/shape_function_choice.h"

namespace rotorbeam {

/// Rows of ElementTerms: R (0-2, forces), theta (3-5, moments about the FFR origin), then
/// the element's 16 flexible DOFs.
constexpr int kRigidRows = 6;
constexpr int kBodyRows = kRigidRows + kElementDofs;
/// Columns of the frame-motion Jacobian: a (0-2), omega (3-5), alpha (6-8), g (9-11).
constexpr int kFrameMotionVars = 12;

/// What CalcElementTerms computes besides the loads Q.
enum class ElementDerivatives {
  none,  ///< Q alone (a residual)
  /// and the flexible rows of M, dQ/dq, dQ/dqd, their rigid-body rows left zero (a
  /// linearization on a frame of prescribed motion, whose rigid-body rows are reactions)
  flexible_state,
  /// and every row of M, dQ/dq, dQ/dqd and dQ/d(frame motion) (a frame that moves with
  /// hinge angles)
  state_and_frame
};

struct ElementTerms {
  using Rows = Eigen::Matrix<double, kBodyRows, kElementDofs>;
  /// Q_v + Q_g (eqs. 14, 15, with the alpha term) less the relative-acceleration loads
  /// M r_I''. Rows R and theta are complete; the flexible rows project the inertial loads
  /// Q_v^f with the chosen S (eq. 15), the gravity and relative-acceleration loads always
  /// with the complemented S.
  Eigen::Matrix<double, kBodyRows, 1> Q = Eigen::Matrix<double, kBodyRows, 1>::Zero();
  /// The coefficient of r_I'' in eq. (1): rows S_bar (eq. 11), J_theta_f (eq. 12), M_ff
  /// (eq. 13).
  Rows M = Rows::Zero();
  /// dQ/dq and dQ/dqd at r_I'' = 0 (the terms M(q) r_I'' are not differentiated).
  Rows dQ_dq = Rows::Zero(), dQ_dqd = Rows::Zero();
  /// dQ/d(a, omega, alpha, g), in FFR components.
  Eigen::Matrix<double, kBodyRows, kFrameMotionVars> dQ_dm =
      Eigen::Matrix<double, kBodyRows, kFrameMotionVars>::Zero();
};

/// The element's terms at DOFs q, rates qd and accelerations qdd, for the FFR's motion m.
ElementTerms CalcElementTerms(const BeamElement& el, const Vector16d& q, const Vector16d& qd,
                              const Vector16d& qdd, const FrameMotion& m, ShapeFunctions sf,
                              ElementDerivatives derivatives);

}  // namespace rotorbeam
