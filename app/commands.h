#pragma once
// The CLI's commands (docs/cli.md). Each returns the process exit status;
// bad input throws InputError (exit 2), a failed computation returns 1.

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/stability.h"
#include "rotorbeam/math/enum_names.h"
#include "rotorbeam/mbs/case.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {

/// Options shared by the analysis commands.
struct AnalysisOptions {
  std::optional<double> omega;                   ///< --omega [rad/s]
  std::optional<ShapeFunctions> shape_functions;  ///< --shape-functions
  std::string json;                              ///< --json FILE ("-" = stdout)
  std::string out;                               ///< --out DIR
  bool quiet = false;                            ///< --quiet
  int mode_count = 10;                           ///< --modes N
  int max_iterations = 40;                       ///< --max-iterations (Newton, per step)
};

/// `campbell` options.
struct CampbellOptions {
  std::string omega_range;        ///< START:STOP:COUNT [rad/s]
  bool per_rev = false;           ///< picture normalized per rev
  bool overlay_shape_functions = false;  ///< also sweep with the other S, overlaid
  std::string reference;          ///< --reference FILE: points drawn on the picture
};

/// `sweep` options (docs/cli.md, "sweep"): exactly one of pitch and omega_range.
struct SweepOptions {
  std::string pitch;              ///< --pitch START:STOP:COUNT, collective pitch [deg]
  std::string omega_range;        ///< --omega-range START:STOP:COUNT [rad/s]
  int mode_count = 0;             ///< --modes N: each point's N lowest modes (0: none)
  bool overlay_shape_functions = false;  ///< also sweep with the other S, overlaid
};

/// `stability` options (docs/cli.md, "stability").
struct StabilityCommandOptions {
  std::string omega_range;  ///< --omega-range START:STOP:COUNT [rad/s]
  StabilityMethod method = StabilityMethod::automatic;  ///< --method
  int threads = 0;  ///< --threads (0: every available core)
};

/// `simulate --from`: where the time integration starts.
enum class InitialState { equilibrium, undeformed };
template <>
struct NameTable<InitialState> {
  static constexpr std::array<EnumName<InitialState>, 2> names = {
      {{InitialState::equilibrium, "equilibrium"}, {InitialState::undeformed, "undeformed"}}};
};
/// `simulate --model`: full (nonlinear) or modal (linear, reduced: modal_model.h).
enum class SimulationModel { full, modal };
template <>
struct NameTable<SimulationModel> {
  static constexpr std::array<EnumName<SimulationModel>, 2> names = {
      {{SimulationModel::full, "full"}, {SimulationModel::modal, "modal"}}};
};

/// `simulate` options (docs/cli.md, "simulate").
struct SimulateOptions {
  double t_end = 1.0;          ///< [s]
  double dt = 1e-3;            ///< output interval [s]
  InitialState from = InitialState::equilibrium;  ///< at the initial speed
  double rho_inf = 0.9;        ///< generalized-alpha spectral radius
  int substeps = 1;            ///< integration steps per output interval
  SimulationModel model = SimulationModel::full;
  int modal_modes = 10;        ///< modes per blade of the modal model
};

/// Reads a case and applies the command-line overrides.
Case LoadCase(const std::string& path, const AnalysisOptions& opt);

/// The equilibrium's Newton options of the command line (--max-iterations).
EquilibriumOptions NewtonOptions(const AnalysisOptions& opt);

/// A sweep's progress line on stderr, "what: done/all speeds", where stderr is a terminal and
/// not --quiet.
void ReportSpeeds(const AnalysisOptions& opt, const char* what, int done, int all);

/// Console text: to stdout unless the JSON goes there, nothing with --quiet.
void Say(const AnalysisOptions& opt, const std::string& text);

/// Prints `rotorbeam: warning: ...` on stderr where the equilibrium at omega is unstable
/// (`instability` from ModesResult; empty: nothing).
void WarnIfUnstable(double omega, const std::string& instability);

/// Prints the warnings of the model (analysis/numerical_health.h) on stderr and returns them,
/// for the JSON result's `warnings`.
std::vector<std::string> WarnIfUnhealthy(const Case& c, const Model& m);

/// `result` as a --json file holds it: with "warnings" (every command's, [] when there are
/// none) and "provenance".
nlohmann::json JsonResult(nlohmann::json result, const Case& c,
                          const std::vector<std::string>& warnings);

int RunCheck(const std::string& path);
int RunEquilibrium(const std::string& path, const AnalysisOptions& opt);
int RunModes(const std::string& path, const AnalysisOptions& opt);
int RunCampbell(const std::string& path, const AnalysisOptions& opt,
                const CampbellOptions& copt);
/// The same for a case in memory (the command-line overrides already applied).
int RunCampbell(Case c, const AnalysisOptions& opt, const CampbellOptions& copt);
int RunDemo(const AnalysisOptions& opt);
int RunSimulate(const std::string& path, const AnalysisOptions& opt, const SimulateOptions& sopt);

/// `stability`: the rotor's modes in the non-rotating frame over rotor speed (app/stability.cc).
int RunStability(const std::string& path, const AnalysisOptions& opt,
                 const StabilityCommandOptions& so);

/// `sweep`: equilibrium (and --modes) over collective pitch or rotor speed (app/sweep.cc).
int RunSweep(const std::string& path, const AnalysisOptions& opt, const SweepOptions& sopt);

/// The reference points of `campbell --reference FILE` (app/reference_points.cc), read and
/// validated, as the CSV `omega_rad_s,frequency_hz,label` that the plotting module draws;
/// `omega` [rad/s] scales an `omega_fraction` column. Throws InputError naming the file, its
/// line and the column.
std::string ReferencePointsCsv(const std::string& path, double omega);

}  // namespace rotorbeam
