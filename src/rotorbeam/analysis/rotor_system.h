#pragma once
// The coupled rotor: every blade on its root chain and the hub on its support (`hub.support`),
// one system in the rotor's coordinates
//
//   Z = (z_1, ..., z_N, s),
//
// each blade's generalized coordinates (blade_system.h) in turn, then the support's
// coordinates s, one per direction. The blades load each other through the support: blade b's
// equations are those of its extended coordinates (z_b, s) (EvaluateBlade), and the support's
// rows add every blade's loads on s to the support's own mass, damper and spring,
//
//   M_s s'' + D_s s' + K_s s - m_s g . e = - sum_b h_s,b,
//
// with gravity on the support's masses along the translations (docs/equations.md, "Hub
// support"). The matrices are the blades' banded blocks, bordered by their hinge rows and by
// the support's rows and columns that every blade shares.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/equilibrium.h"

namespace rotorbeam {

/// Size of Z.
int RotorDofs(const Model& model);
/// Index of blade b's first coordinate in Z, and of the support's first.
int BladeOffset(const Model& model, int blade);
int SupportOffset(const Model& model);

/// Blade b's extended coordinates (z_b, s) out of Z.
Eigen::VectorXd BladeCoordinates(const Model& model, const Eigen::VectorXd& Z, int blade);

/// The rotor's equations at one instant; `hub` is the drive of the hub (azimuth: the hub
/// angle), each blade's azimuth follows from it.
struct RotorEvaluation {
  SparseMatrix K, D, M;  ///< K unless Jacobians::none, D and M with Jacobians::all
  Eigen::VectorXd residual;
  std::vector<RootLoads> root_loads;  ///< per blade
  std::vector<double> drive_torque;   ///< per blade [N m]
};
RotorEvaluation EvaluateRotor(const Model& model, const Eigen::VectorXd& Z,
                              const Eigen::VectorXd& Zd, const Eigen::VectorXd& Zdd,
                              const BladeDrive& hub, Jacobians jacobians);

/// The support's energies: kinetic and potential (springs, gravity on its masses) [J].
struct SupportEnergy {
  double kinetic = 0, potential = 0;
};
SupportEnergy CalcSupportEnergy(const Model& model, const Eigen::VectorXd& s,
                                const Eigen::VectorXd& s_d, double load_factor = 1.0);

/// The rotor at rest in the hub frame at one instant (Z' = Z'' = 0): from `start` (the blades'
/// equilibria with the support at zero), Newton's method on the whole rotor's residual gives
/// the support's static deflection under the blades' loads and its weight, and the blades'
/// change by it (a tilt turns gravity). Directions without a spring stay at zero (nothing
/// holds them: the support starts at rest there). Where the blades' loads on the hub turn with
/// the rotor (gravity in its plane, dissimilar blades, a single blade) this is the state of
/// that instant only.
struct RotorStatic {
  bool converged = false;
  Eigen::VectorXd Z;
  int iterations = 0;
  std::string message;  ///< why it failed
};
RotorStatic SolveRotorStatic(const Model& model, const Eigen::VectorXd& start, const BladeDrive& hub);

/// The rotor's static state from scratch at the hub's drive `hub` (speed, hub angle): every
/// blade's equilibrium on a fixed hub (SolveRotorEquilibrium, stopping at a blade that fails),
/// then SolveRotorStatic from them; `rotor` is not converged if a blade's equilibrium failed.
struct RotorSteadyState {
  std::vector<EquilibriumResult> blades;
  RotorStatic rotor;
};
RotorSteadyState SolveRotorSteadyState(const Model& model, const BladeDrive& hub,
                                       const EquilibriumOptions& options);

/// The equilibrium that `equilibrium` reports: blade 1's (SolveEquilibrium) on a fixed hub;
/// on a support, blade 1's in the rotor's static state at hub angle 0 (SolveRotorStatic after
/// every blade's equilibrium), its q then blade 1's extended coordinates (z, s).
EquilibriumResult SolveReportedEquilibrium(const Model& model, double omega,
                                           const EquilibriumOptions& options);

/// The analyses of blades on a fixed hub (modes, campbell, sweep): on a hub support the
/// rotor's equations have periodic coefficients (the support does not turn, the blades do), and
/// their modes are not those. Throws InputError at `hub.support` naming `analysis`.
void RequireFixedHub(const Case& c, std::string_view analysis);

/// Where coordinate i of Z is, for messages: "blade 2, hinge lag", "support x".
std::string DescribeRotorDof(const Model& model, int i);

}  // namespace rotorbeam
