#pragma once
// Campbell (fan) diagram: equilibrium and modes over rotor speed, each equilibrium started
// from the previous one, the modes tracked from speed to speed by MAC and labelled.

#include <functional>
#include <string>
#include <vector>

#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {

struct CampbellBranch {
  std::string label;  ///< F1, L1, T1, A1, R1; coupled: e.g. T1/F3
  std::string type;   ///< dominant type at the labelling speed
  std::vector<double> frequency_hz;
  std::vector<double> damping_ratio;
  std::vector<EnergyFractions> energy;
};

struct CampbellResult {
  bool ok = false;
  bool interrupted = false;  ///< stopped by the caller: ok, with the speeds completed till then
  std::string message;
  std::vector<double> omega;  ///< [rad/s]
  /// Per speed: why its equilibrium is unstable (ModesResult::instability), empty where it
  /// is stable.
  std::vector<std::string> instability;
  std::vector<CampbellBranch> branches;
};

/// Progress: (speeds done, speeds in all).
using ProgressFn = std::function<void(int, int)>;
/// Asked after each speed but the last: false stops the sweep there (Ctrl-C).
using ContinueFn = std::function<bool()>;

/// `count` branches, tracked over the speeds `omega` [rad/s]. Branch labels come from the
/// energy fractions at the last speed: the dominant type and its order among the branches
/// with that type's content; a second type with more than 25% of the energy is appended
/// with its own order (T1/F3). The counts make every label unique. When `keep_going` returns
/// false the sweep ends after that speed: `interrupted`, `omega` the speeds completed, the
/// branches labelled at the last of them. `equilibrium` sets each speed's Newton iteration
/// (its `tangent` is the sweep's own: the last speed's).
CampbellResult SolveCampbell(const Model& model, const std::vector<double>& omega, int count,
                             const ProgressFn& progress = nullptr,
                             const ContinueFn& keep_going = nullptr,
                             const EquilibriumOptions& equilibrium = {});

}  // namespace rotorbeam
