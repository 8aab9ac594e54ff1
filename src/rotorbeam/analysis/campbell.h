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
  std::string label;  ///< F1, L1, T1, A1; coupled: e.g. T1/F3
  ModeType type = ModeType::flap;  ///< dominant type at the labelling speed
  bool rigid = false;              ///< rigid at the labelling speed (Mode::rigid)
  std::vector<double> frequency_hz;
  std::vector<double> frequency_per_rev;  ///< frequency over the speed in rev/s; NaN at rest
  std::vector<double> damping_ratio;
  std::vector<double> real_part;  ///< Re lambda [1/s]
  /// Whether the branch is an overdamped (real) root at that speed: no frequency there, a
  /// decay rate (real_part) instead.
  std::vector<bool> overdamped;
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

/// `count` branches, tracked over the speeds `omega` [rad/s]: the `count` lowest modes at
/// the first speed that oscillate or are free motions (overdamped roots are not branches,
/// but a branch may pass through an overdamped stretch, as a damped lag hinge's mode does at
/// low speed). Branch labels come from the energy fractions at the last speed: the dominant
/// type and its order among the branches with that type's content, rigid or elastic as fan
/// plots count them (the flap hinge mode F1, the first elastic flap mode F2); a second type
/// with more than 25% of the energy is appended with its own order (T1/F3). The counts make
/// every label unique. When `keep_going` returns
/// false the sweep ends after that speed: `interrupted`, `omega` the speeds completed, the
/// branches labelled at the last of them. `equilibrium` sets each speed's Newton iteration
/// (its `tangent` is the sweep's own: the last speed's). The diagram is blade 1's
/// (`rotor.BladeModel(0)`).
CampbellResult SolveCampbell(const Model& rotor, const std::vector<double>& omega, int count,
                             const ProgressFn& progress = nullptr,
                             const ContinueFn& keep_going = nullptr,
                             const EquilibriumOptions& equilibrium = {});

}  // namespace rotorbeam
