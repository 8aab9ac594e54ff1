#pragma once
// What users read off an equilibrium (docs/results.md, "equilibrium").

#include <Eigen/Core>
#include <map>
#include <string>

#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/equilibrium.h"

namespace rotorbeam {

struct EquilibriumSummary {
  double omega = 0;  ///< [rad/s]
  bool converged = false;
  int iterations = 0;
  double residual = 0;
  Eigen::Vector3d tip_displacement = Eigen::Vector3d::Zero();  ///< [m], FFR
  double tip_elastic_twist_deg = 0;                            ///< theta_flex [deg]
  RootLoads root_loads;
  std::map<std::string, double> hinges_deg;  ///< e.g. "flap_deg"
};

EquilibriumSummary Summarize(const Model& model, const EquilibriumResult& eq);

}  // namespace rotorbeam
