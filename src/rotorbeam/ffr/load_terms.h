#pragma once
// Load terms of the FFR beam body on the flexible DOFs (paper eqs. 14-16).

#include <Eigen/Core>

#include "rotorbeam/beam/beam_element.h"
#include "rotorbeam/ffr/frame_motion.h"
#include "rotorbeam/ffr/shape_function_choice.h"

namespace rotorbeam {

/// Q_v^f + Q_g^f of one element (eqs. 14, 15) at deformation q and rate qd, for the frame
/// motion m. Q_v^f is projected with S = S_tra - u_A~ S_rot (complemented) or with S_tra
/// alone (translational, the original formulation); Q_g^f always with the complemented S.
/// The angular acceleration term alpha~ u of the particle acceleration is included (the
/// paper's eq. 15 is written for constant omega).
Vector16d CalcBodyLoads(const BeamElement& el, const Vector16d& q, const Vector16d& qd,
                        const FrameMotion& m, ShapeFunctions sf);

/// The same with its exact Jacobians d/dq and d/dqd (analytic, CalcSectionLoadsAndJacobians).
void CalcBodyLoadsAndJacobians(const BeamElement& el, const Vector16d& q, const Vector16d& qd,
                               const FrameMotion& m, ShapeFunctions sf, Vector16d* Q,
                               Matrix16d* dQ_dq, Matrix16d* dQ_dqd);

/// Q_e^f of a force F [N] and moment M [N m] (FFR) at x = zeta/L of the element, eq. (16).
Vector16d CalcPointLoad(const BeamElement& el, double x, const Eigen::Vector3d& F,
                        const Eigen::Vector3d& M);

}  // namespace rotorbeam
