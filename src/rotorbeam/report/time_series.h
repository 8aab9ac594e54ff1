#pragma once
// `simulate` results: the CSV time series (one row per output time, a header naming each
// column with its unit) and the JSON of docs/results.md ("simulate"), both streamed sample by sample
// so that a long run's memory stays flat.

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "rotorbeam/analysis/simulation.h"
#include "rotorbeam/mbs/case.h"

namespace rotorbeam {

/// The CSV header: t, hub angle and speed, then per blade (columns of blade k > 1 prefixed
/// `b<k>_`) its hinge angles, tip displacement and elastic twist, energies, root loads, drive
/// torque and work; on a hub support its coordinates and energies; the rotor's energy less the
/// drive's work.
std::string TimeSeriesHeader(const Model& model);
std::string TimeSeriesRow(const Model& model, const SimulationSample& s);

/// The `simulate` JSON: {"t", "psi_deg", "omega", "energy_less_drive_work", "support" (on a
/// hub support), "tip_displacement", "tip_elastic_twist_deg", "hinges_deg", "energy",
/// "root_loads", "drive_torque_Nm"} of blade 1, the same for every blade in "blades", the run's outcome and "provenance" (provenance.h). Streamed: Add()
/// appends each sample's numbers to anonymous temporary files (std::tmpfile, one per blade and
/// one for t, psi, omega; removed when closed, also on a crash), and Write() copies them series
/// by series into the document, so that memory stays flat however long the run.
class SimulationJson {
 public:
  /// Throws std::runtime_error when no temporary file can be made.
  explicit SimulationJson(const Model& model);
  ~SimulationJson();
  SimulationJson(const SimulationJson&) = delete;
  SimulationJson& operator=(const SimulationJson&) = delete;

  /// Throws std::runtime_error when a temporary file cannot be written (disk full).
  void Add(const SimulationSample& s);
  /// Writes the document to `out`; `inputs` are the case's files (Case::inputs), `warnings`
  /// the model's (analysis/numerical_health.h).
  void Write(const SimulationResult& r, const std::vector<CaseInput>& inputs,
             const std::vector<std::string>& warnings, std::ostream& out) const;
  /// The same document in memory, without "warnings" (the Python package's to_dict()).
  nlohmann::json Finish(const SimulationResult& r, const std::vector<CaseInput>& inputs) const;

 private:
  /// Rows of `width` doubles in a temporary file.
  class Spill {
   public:
    explicit Spill(std::size_t width);
    ~Spill();
    Spill(const Spill&) = delete;
    Spill& operator=(const Spill&) = delete;
    void Append(const std::vector<double>& row);
    /// Writes `[x, ...]` of column `offset` of every row (`[[x, y, z], ...]` for width 3).
    void WriteColumn(std::size_t offset, std::size_t width, std::ostream& out) const;

   private:
    std::FILE* file_;
    std::size_t width_;
    std::size_t rows_ = 0;
  };

  std::vector<std::string> hinge_names_;
  std::vector<std::string> support_names_;      // "x_m", "roll_deg"...
  std::vector<double> support_factors_;          // to those units
  std::unique_ptr<Spill> hub_;                   // t, psi [deg], omega, ..., the support
  std::vector<std::unique_ptr<Spill>> blades_;   // per blade: kBladeColumns + hinges
  std::vector<double> row_;                      // scratch
};
}  // namespace rotorbeam
