#pragma once
// Time integration of the rotor (docs/equations.md, "Time integration"): the generalized-alpha method of
// Chung and Hulbert (1993) in the form of Arnold and Bruls (2007) for the nonlinear
// equations R(z, z', z'', t) = 0 of each blade (blade_system.h), or, on a hub support, of the
// coupled rotor (rotor_system.h), the hub's rotation prescribed (`rotor.omega_profile`). Each step solves for z''_{n+1} by Newton's method with
// the iteration matrix M + gamma' D + beta' K, which is kept (and its sparse LU factorization)
// over steps while Newton converges fast, and refreshed when it does not.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "rotorbeam/analysis/blade_energy.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/rotor_system.h"

namespace rotorbeam {

struct SimulationOptions {
  double t_end = 1.0;     ///< [s]
  double dt = 1e-3;       ///< output interval [s]
  int substeps = 1;       ///< integration steps per output interval
  double rho_inf = 0.9;   ///< spectral radius at infinite frequency: 1 no numerical damping
  bool from_equilibrium = true;  ///< else from the undeformed state at rest in the hub frame
  int max_iterations = 25;       ///< Newton iterations per step
  int max_halvings = 10;         ///< a step whose Newton fails is retried halved, this often
  EquilibriumOptions equilibrium;
};

struct BladeSample {
  Eigen::VectorXd hinges;  ///< hinge angles [rad]
  Eigen::Vector3d tip_displacement = Eigen::Vector3d::Zero();  ///< [m], FFR
  double tip_elastic_twist = 0;                                ///< [rad]
  BladeEnergy energy;
  RootLoads root_loads;
  double drive_torque = 0;  ///< [N m] the blade's share of the shaft torque (blade_system.h)
  double drive_work = 0;    ///< [J] its integral of omega * drive_torque since t = 0
};

struct SimulationSample {
  double t = 0;      ///< [s]
  double psi = 0;    ///< hub angle [rad]
  double omega = 0;  ///< hub speed [rad/s]
  std::vector<BladeSample> blades;
  /// On a hub support: its coordinates s and rates [m, rad; m/s, rad/s] (Model::support's
  /// order) and energies; empty without one.
  Eigen::VectorXd support, support_rate;
  SupportEnergy support_energy;

  /// The rotor's energy less the drive's work: every blade's T + V - W and the support's
  /// energies [J]; constant without damping and external loads.
  double EnergyLessDriveWork() const {
    double e = support_energy.kinetic + support_energy.potential;
    for (const BladeSample& b : blades) e += b.energy.kinetic + b.energy.potential() - b.drive_work;
    return e;
  }
};

struct SimulationResult {
  bool ok = false;
  bool interrupted = false;  ///< stopped by the caller before t_end
  std::string message;
  double t_reached = 0;  ///< [s]
  long steps = 0;        ///< integration steps (halved ones counted)
  long iterations = 0;   ///< Newton iterations
  long factorizations = 0;
  std::string model = "full";  ///< which model produced it: full | modal (modal_model.h)
};

/// Integrates from t = 0 to t_end; `sink` receives the state at t = 0 and every dt.
/// `keep_going` (optional) is asked after each output; false stops the run (interrupted).
SimulationResult Simulate(const Model& model, const SimulationOptions& options,
                          const std::function<void(const SimulationSample&)>& sink,
                          const std::function<bool()>& keep_going = {});

}  // namespace rotorbeam
