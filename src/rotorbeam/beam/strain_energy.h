#pragma once
// Strain energy of the beam element, its gradient (internal force) and Hessian (tangent
// stiffness), exact.
//
// Bending and torsion are corotational: the element's rigid motion is removed exactly (exact
// nodal rotations, a frame along the mean nodal axis), so curvature and twist see finite
// rotations and the bending moments give their geometric stiffness. The axial strain is the
// Green strain of the interpolated displacement field (the S_tra of the inertia terms), which
// makes the axial force's geometric stiffness consistent with the centrifugal loads; with it
// the tension-torsion term EA_polar eps phi'^2 / 2. With geometric = false the energy is the
// quadratic one of the small-displacement kinematics.
//
// Structure used for speed: the section strains at each quadrature point are linear in
// s = [local deformation d (13), axial strain at the 4 points], d depends nonlinearly on only
// nine DOF combinations z = [t_B - t_A, theta_A, theta_B], and the axial strains are quadratic
// in q. So the Hessian is J_s^T F_ss J_s + sum_k F_s,k d^2 s_k/dq^2 with the second
// derivatives of d from those of the corotated frame and the relative rotations, by
// second-order automatic differentiation (math/jet2.h) in the six nodal rotation components.

#include "rotorbeam/beam/beam_element.h"

namespace rotorbeam {

/// Computes the element's strain maps (J0, slope rows, strain map, K_linear); called by
/// FinalizeElement.
void PrecomputeStrainMaps(BeamElement* el);

/// Strain energy [J] for DOFs q.
double StrainEnergy(const BeamElement& el, const Vector16d& q, bool geometric);

/// Internal force f = dV/dq.
Vector16d ElasticForce(const BeamElement& el, const Vector16d& q, bool geometric);

/// Internal force f = dV/dq and tangent K = d^2V/dq^2.
void ElasticForceAndTangent(const BeamElement& el, const Vector16d& q, bool geometric,
                            Vector16d* f, Matrix16d* K);

/// The measures of the element's validity at DOFs q: the axial strain eps_t of the energy
/// above that is largest in magnitude over the quadrature points, and the deformed chord
/// X_B - X_A + t_B - t_A along the undeformed axis over the length L (1 undeformed, <= 0 an
/// element turned over: a rigid half turn has no corotational strain, but the inertia terms'
/// shape functions, eq. (2), take the nodal rotations as small in the floating frame).
struct ElementStrainState {
  double axial_strain = 0;  ///< the largest |eps_t| [-], signed
  double chord_along_axis = 1;
};
ElementStrainState StrainState(const BeamElement& el, const Vector16d& q);

}  // namespace rotorbeam
