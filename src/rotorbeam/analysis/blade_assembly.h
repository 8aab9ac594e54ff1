#pragma once
// The assembly of one blade's equations (blade_system.h's EvaluateBlade): eq. (1)'s element
// terms (ffr/element_terms.h) on the flexible rows and, through the FFR's motion and the
// hinges' partial velocities, on the hinge rows; the chain's rigid bodies, the external
// loads, the hinge springs and dampers, the force elements and the structural damping.

#include <Eigen/Core>

#include "rotorbeam/analysis/blade_system.h"

namespace rotorbeam {

Linearization AssembleBlade(const Model& model, const Eigen::VectorXd& z,
                            const Eigen::VectorXd& zd, const Eigen::VectorXd& zdd,
                            const BladeDrive& drive, Jacobians jac);

}  // namespace rotorbeam
