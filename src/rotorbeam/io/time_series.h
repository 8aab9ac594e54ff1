#pragma once
// `simulate` results: the CSV time series (one row per output time, a header naming each
// column with its unit) and the JSON of SPEC.md ("simulate"), built sample by sample so that
// a long run can stream its rows.

#include <nlohmann/json.hpp>
#include <string>

#include "rotorbeam/analysis/simulation.h"

namespace rotorbeam {

/// The CSV header: t, hub angle and speed, then per blade (columns of blade k > 1 prefixed
/// `b<k>_`) its hinge angles, tip displacement and elastic twist, energies and root loads.
std::string TimeSeriesHeader(const Model& model);
std::string TimeSeriesRow(const SimulationSample& s);

/// Collects the samples into the `simulate` JSON: {"t", "psi_deg", "omega", "tip_displacement",
/// "tip_elastic_twist_deg", "hinges_deg", "energy", "root_loads"} of blade 1, the same for
/// every blade in "blades", and the run's outcome.
class SimulationJson {
 public:
  explicit SimulationJson(const Model& model);
  void Add(const SimulationSample& s);
  nlohmann::json Finish(const SimulationResult& r) const;

 private:
  std::vector<std::string> hinge_names_;
  nlohmann::json t_, psi_, omega_, blades_;
};

}  // namespace rotorbeam
