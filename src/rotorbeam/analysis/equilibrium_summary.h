#pragma once
// What users read off an equilibrium (docs/results.md, "equilibrium").

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/equilibrium.h"

namespace rotorbeam {

/// A force element's state: a spring_damper's elongation [m] and tension [N], or a bushing's
/// deflection (translation [m], rotation vector [rad]) and load (force [N], moment [N m]) of
/// `to` relative to `from`, in the frame of `from`.
struct ForceElementReport {
  std::string name;
  ForceElementSpec::Type type = ForceElementSpec::Type::spring_damper;
  Eigen::VectorXd deflection;
  Eigen::VectorXd load;
};

struct EquilibriumSummary {
  double omega = 0;  ///< [rad/s]
  bool converged = false;
  int iterations = 0;
  double residual = 0;
  Eigen::Vector3d tip_displacement = Eigen::Vector3d::Zero();  ///< [m], FFR
  double tip_elastic_twist_deg = 0;                            ///< theta_flex [deg]
  RootLoads root_loads;
  std::map<std::string, double> hinges_deg;  ///< e.g. "flap_deg", in (-180, 180]
  std::vector<ForceElementReport> force_elements;  ///< in the case's order
  /// On a hub support: its static deflection, by output name ("x_m", "roll_deg").
  std::vector<std::pair<std::string, double>> support;
};

/// A hinge angle [rad] as reported [deg]: in (-180, 180]. The state keeps its own value (a
/// hinge may turn through a full turn in a simulation); the same angle is reported once.
double WrapAngleDeg(double angle_rad);

EquilibriumSummary Summarize(const Model& model, const EquilibriumResult& eq);

}  // namespace rotorbeam
