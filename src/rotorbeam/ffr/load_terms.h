#pragma once
// The external load term of the FFR beam body on the flexible DOFs (paper eq. 16); the
// inertial and gravitational ones (eqs. 14, 15) are in element_terms.h.

#include <Eigen/Core>

#include "rotorbeam/beam/beam_element.h"

namespace rotorbeam {

/// Q_e^f of a force F [N] and moment M [N m] (FFR) at x = zeta/L of the element, eq. (16).
Vector16d CalcPointLoad(const BeamElement& el, double x, const Eigen::Vector3d& F,
                        const Eigen::Vector3d& M);

}  // namespace rotorbeam
