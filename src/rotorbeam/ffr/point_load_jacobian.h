#pragma once
// The section loads of point_loads.h (paper eqs. 14, 15 before the projection with S) with
// their analytic Jacobians by the point's state and by the frame motion: the linearization's
// derivatives without automatic differentiation.

#include <Eigen/Core>

#include "rotorbeam/ffr/frame_motion.h"
#include "rotorbeam/ffr/point_loads.h"

namespace rotorbeam {

/// Rows of the Jacobians: force (0-2), moment_gravity (3-5), moment_inertial (6-8) of
/// SectionLoads.
using SectionLoadDerivatives = Eigen::Matrix<double, 9, 12>;

struct SectionLoadsAndJacobians {
  SectionLoads<double> loads;         ///< the values, as CalcSectionLoads<double>
  SectionMomentsFFR<double> moments;  ///< eqs. (5)-(7) at theta, which the loads used
  /// By the point's state: columns u_m [m], theta [rad], du_m [m/s], omega_flex [rad/s].
  SectionLoadDerivatives d_state;
  /// By the frame motion: columns a [m/s^2], omega [rad/s], alpha [rad/s^2], g [m/s^2].
  SectionLoadDerivatives d_frame;
};

/// The loads of CalcSectionLoads (eqs. 14, 15 with the alpha term; eqs. 5-7 with T(r_I)
/// exact) at a section point and their exact first derivatives by (u_m, theta, du_m,
/// omega_flex) and by the frame motion (a, omega, alpha, g). The loads are linear in u_m,
/// du_m, omega_flex, a, alpha, g and quadratic in omega; theta enters through the rotated
/// moments s1, U2, by the left Jacobian of the rotation (SO3LeftJacobian, math/rotation.h).
SectionLoadsAndJacobians CalcSectionLoadsAndJacobians(const SectionPoint& p,
                                                      const Eigen::Vector3d& u_m,
                                                      const Eigen::Vector3d& theta,
                                                      const Eigen::Vector3d& du_m,
                                                      const Eigen::Vector3d& omega_flex,
                                                      const FrameMotion& m);

}  // namespace rotorbeam
