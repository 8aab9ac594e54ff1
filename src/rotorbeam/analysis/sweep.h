#pragma once
// The equilibrium (and optionally the lowest modes) over collective pitch or rotor speed,
// each point started from the previous converged one: what `rotorbeam sweep` and Python's
// sweep() run.
//
// Collective pitch is the root chain's control input: the neutral angle of the first pitch
// hinge's spring (the pitch link; the spring is its flexibility), else the angle of the first
// `rotate: pitch`. The swept value replaces the case's value.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/equilibrium_summary.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/mbs/case.h"

namespace rotorbeam {

enum class SweepParameter { pitch, omega };

/// The parameter's name in results: "pitch_deg", "omega_rad_s".
const char* ToString(SweepParameter p);

/// Where a pitch sweep puts the pitch: root[step] is a pitch hinge (its neutral_deg) or a
/// `rotate: pitch` (its angle_deg).
struct PitchInput {
  size_t step = 0;
  bool hinge = false;
  int hinge_index = -1;  ///< the model's hinge j of that step
  std::string Describe() const;
};

/// The case's pitch input; InputError where it has none (or a pitch hinge without spring).
PitchInput FindPitchInput(const Case& c);

struct SweepRequest {
  SweepParameter parameter = SweepParameter::omega;
  std::vector<double> values;  ///< pitch [deg] or rotor speed [rad/s], in sweep order
  int mode_count = 0;          ///< the lowest modes at each converged point; 0: none
  EquilibriumOptions equilibrium;
};

struct SweepPoint {
  double value = 0;  ///< the swept parameter
  EquilibriumResult eq;
  std::optional<EquilibriumSummary> summary;  ///< converged points only
  std::optional<ModesResult> modes;           ///< with mode_count > 0, converged points only
  std::string failure;                        ///< why the point failed ("" = it did not)
};

struct SweepResult {
  SweepParameter parameter = SweepParameter::omega;
  std::optional<PitchInput> pitch_input;  ///< a pitch sweep's
  ShapeFunctions shape_functions = ShapeFunctions::complemented;
  std::vector<SweepPoint> points;         ///< as many as were computed (all, unless stopped)
  size_t requested = 0;                   ///< the points asked for
  std::vector<std::string> hinge_names;   ///< "<name>_deg", the model's order
  int failed = 0;
};

/// Called after each point; false stops the sweep there (Ctrl-C).
using SweepPointFn = std::function<bool(const SweepPoint&)>;

/// The sweep of `c` (its shape functions and, for a speed sweep, everything but rotor.omega
/// as given). Throws InputError for a pitch sweep of a case without a pitch input.
SweepResult SolveSweep(Case c, const SweepRequest& request, const SweepPointFn& after_point = {});

}  // namespace rotorbeam
