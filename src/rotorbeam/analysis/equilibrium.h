#pragma once
// Static equilibrium of the blade in the rotating frame (docs/equations.md, "Analyses").

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <utility>
#include <vector>

#include "rotorbeam/mbs/model.h"

namespace rotorbeam {

struct EquilibriumOptions {
  double tolerance = 1e-10;  ///< on |R| relative to the load scale |f_int| + |Q|
  int max_iterations = 40;   ///< Newton iterations per continuation step
  int max_steps = 60;        ///< continuation steps in (omega^2, loads) at most
  int blade = 0;             ///< which blade of the rotor: its azimuth orients gravity
  /// A tangent stiffness of a nearby state (e.g. the last speed's of a sweep), optional:
  /// simplified Newton iterations with it are tried first, the exact Newton after them.
  const Eigen::SparseMatrix<double>* tangent = nullptr;
};

struct EquilibriumResult {
  bool converged = false;
  int iterations = 0;    ///< Newton iterations in all
  double residual = 0;   ///< |R| at the end [N, N m mixed]
  double omega = 0;      ///< [rad/s]
  Eigen::VectorXd q;     ///< free DOFs
  std::string message;   ///< why it did not converge
};

/// The largest magnitude of the axial strain eps_t that an equilibrium may have: the beam
/// element's energy is that of small strains (linear elastic sections).
constexpr double kAxialStrainLimit = 0.01;

/// Where the state q leaves the beam model's validity, in a sentence that names the element,
/// its span and the measure: an axial strain beyond kAxialStrainLimit, or an element turned
/// over (its deformed chord against its undeformed axis); empty where it does not.
std::string CheckBeamValidity(const Model& model, const Eigen::VectorXd& q);

/// Newton's method on R(q) = 0 with the exact tangent and a backtracking line search; where
/// the full load does not converge, continuation in the load factor lambda (omega^2, gravity
/// and external loads scaled by lambda) from the unloaded blade. `start` (optional) is the
/// initial guess (e.g. the equilibrium at a neighbouring speed); without it, the undeformed
/// blade with each hinge at the rigid blade's stable angle under the load. A converged state
/// that CheckBeamValidity rejects is not converged (`message` says why).
EquilibriumResult SolveEquilibrium(const Model& model, double omega,
                                   const EquilibriumOptions& options = {},
                                   const Eigen::VectorXd* start = nullptr);

/// The state at speed omega extrapolated in omega^2 (the centrifugal load's parameter) by the
/// Lagrange polynomial through the states solved at the speeds before it, `past` (speed, state),
/// newest last; the newest alone where two of them share one omega^2; empty without any. A
/// sweep's start of each speed (campbell, stability).
Eigen::VectorXd ExtrapolateInOmegaSquared(
    const std::vector<std::pair<double, Eigen::VectorXd>>& past, double omega);

/// Every blade's equilibrium (each at its azimuth; they differ where gravity has a component
/// in the rotor plane). Stops at the first blade that does not converge (the last entry).
std::vector<EquilibriumResult> SolveRotorEquilibrium(const Model& model, double omega,
                                                     const EquilibriumOptions& options = {});

}  // namespace rotorbeam
