#pragma once
// Energy bookkeeping of one blade on its root chain (for `simulate`): the kinetic energy of
// the blade's particles and the chain's rigid bodies, split into the motion relative to the
// rotating hub frame (T2) and the hub frame's rotation alone (T0), and the potentials.
//
// With the hub at constant speed and gravity along the shaft (or none), the Jacobi integral
// T2 + V - T0 is the conserved energy of the motion in the rotating frame; -T0 is the
// centrifugal potential.

#include <Eigen/Core>

#include "rotorbeam/analysis/blade_system.h"

namespace rotorbeam {

struct BladeEnergy {
  double kinetic = 0;           ///< absolute kinetic energy T [J]
  double kinetic_relative = 0;  ///< T2, of the motion relative to the hub frame [J]
  double transport = 0;         ///< T0, of the hub frame's rotation with the blade frozen [J]
  double strain = 0;            ///< elastic strain energy [J]
  double springs = 0;           ///< hinge springs and force elements' springs [J]
  double gravity = 0;           ///< -int rho g . r dV (from the hub centre) [J]

  double potential() const { return strain + springs + gravity; }
  double jacobi() const { return kinetic_relative + potential() - transport; }
};

/// The energies at generalized coordinates z and rates zd.
BladeEnergy CalcBladeEnergy(const Model& model, const Eigen::VectorXd& z, const Eigen::VectorXd& zd,
                            const BladeDrive& drive);

}  // namespace rotorbeam
