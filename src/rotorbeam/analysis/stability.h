#pragma once
// Stability of the whole rotor over rotor speed (`rotorbeam stability`; docs/equations.md,
// "Rotor stability"): at each speed, the rotor (every blade on its root chain, the hub on its
// support) linearized about its steady state, each blade reduced to its lowest modes, and the
// eigenvalues in the non-rotating frame, by multiblade coordinates (identical blades, N >= 3:
// the transformed system has constant coefficients) or by Floquet theory (any rotor).
//
// Reduction: blade b's coordinates z_b = Phi_b eta_b, Phi_b the m lowest undamped modes of its
// own rows and columns (the blade on a held hub: the support's motion is the interface, kept
// whole), so X = (eta_1, ..., eta_N, s) and the rotor's matrices become P^T A P,
// P = diag(Phi_1, ..., Phi_N, I). Identical blades share one basis.

#include <Eigen/Core>
#include <array>
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/math/enum_names.h"
#include "rotorbeam/mbs/case.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {

/// `stability --method`: multiblade coordinates, Floquet, or the first that applies.
enum class StabilityMethod { automatic, mbc, floquet };
template <>
struct NameTable<StabilityMethod> {
  static constexpr std::array<EnumName<StabilityMethod>, 3> names = {
      {{StabilityMethod::automatic, "auto"},
       {StabilityMethod::mbc, "mbc"},
       {StabilityMethod::floquet, "floquet"}}};
};

struct StabilityOptions {
  StabilityMethod method = StabilityMethod::automatic;
  int modes = 10;  ///< m per blade
  /// Floquet's Magnus steps per revolution, at least (more where the support's modes need
  /// them: SolveStabilityAt)
  int floquet_steps = 64;
  /// Floquet: the speeds whose roots are found at once, on as many threads (0: one per
  /// available core, AvailableCores). The results do not depend on it.
  int threads = 0;
  EquilibriumOptions equilibrium;
};

/// Why multiblade coordinates do not apply to the rotor (fewer than three blades, dissimilar
/// blades), in a sentence; empty where they do.
std::string MultibladeInapplicable(const Model& model);

/// The method `automatic` stands for: mbc where it applies, else floquet.
StabilityMethod ResolveMethod(const Model& model, StabilityMethod requested);

/// The requests that cannot be served, as input errors naming the option: `--method mbc`
/// where multiblade coordinates do not apply, `--modes` outside 1 ... a blade's coordinates,
/// and (naming the case's key) gravity in the rotor plane (the rotor has no steady state).
void CheckStabilityRequest(const Case& c, const Model& model, const StabilityOptions& options);

/// One eigenvalue of the rotor in the non-rotating frame.
struct RotorMode {
  std::complex<double> lambda;  ///< [1/s], Im >= 0
  std::string label;            ///< e.g. "L1 regressing", "support x"
  double frequency_hz() const;  ///< Im lambda / (2 pi)
  double damping_ratio() const; ///< -Re lambda / |lambda| (1 for a decaying real root)
  /// Re lambda above round-off: kUnstableRatio |lambda| + kUnstableFloor max |lambda|.
  bool unstable = false;
};

/// Growth counted as unstable: Re lambda > kUnstableRatio |lambda| (a damping ratio below
/// -1e-6) plus kUnstableFloor times the largest |lambda| of the speed (the eigen-solution's
/// round-off is 1e-16 of it, and a free hinge's double root at rest splits by its square root).
constexpr double kUnstableRatio = 1e-6;
constexpr double kUnstableFloor = 1e-9;

struct StabilityAtSpeed {
  std::string failure;  ///< why the speed has no result; empty where it has
  double omega = 0;
  std::vector<RotorMode> modes;  ///< by frequency, then decay rate
  Eigen::VectorXd Z;             ///< the steady state (rotor_system.h)
  /// Floquet: roots left out, decaying too fast to resolve (FloquetResult::unresolved).
  int unresolved = 0;
};

/// The rotor's modes at one speed by `method` (not automatic), about its steady state: from
/// `start` (a neighbouring speed's Z) where given and it converges there, else from scratch
/// (SolveRotorSteadyState). The steady state must be one (the same at every hub angle: no
/// gravity in the rotor plane, no out-of-balance), and with mbc the transformed system must be
/// time invariant (checked where `check_invariance`: the theory says it is for identical
/// blades, N >= 3, at a steady state; the check is against a model that is not); else the
/// speed fails, saying why.
StabilityAtSpeed SolveStabilityAt(const Model& model, double omega, StabilityMethod method,
                                  const StabilityOptions& options,
                                  const Eigen::VectorXd* start = nullptr,
                                  bool check_invariance = true);

/// A mode's values over the speeds, NaN where it has no value (a failed speed, or a label
/// that speed does not have).
struct StabilityBranch {
  std::string label;
  std::vector<double> frequency_hz, damping_ratio, real_part;
};

/// A range of speeds with a growing mode: its ends where the largest real part crosses zero
/// (interpolated linearly between the speeds; a swept range's end where it is unstable
/// there) [rad/s], and the largest real part in it [1/s].
struct UnstableRange {
  double from = 0, to = 0, max_real_part = 0;
};

struct StabilityResult {
  StabilityMethod method = StabilityMethod::mbc;  ///< the one used
  int modes = 0;                                  ///< per blade
  bool interrupted = false;  ///< stopped by the caller; `omega` the speeds completed
  std::vector<double> omega;
  std::vector<std::string> failure;  ///< per speed: why it failed, empty where solved
  std::vector<bool> unstable_at;     ///< per speed: a mode grows (RotorMode::unstable)
  std::vector<int> unresolved;       ///< per speed: StabilityAtSpeed::unresolved
  std::vector<StabilityBranch> branches;  ///< by frequency at their first speed
  std::vector<UnstableRange> unstable;
  bool any_failed() const;
};

/// The modes over the speeds `omega` (ascending), each speed's steady state started from an
/// extrapolation of the last ones solved; multiblade coordinates checked time invariant at the
/// first speed solved above rest. Progress and interruption as campbell's (campbell.h).
StabilityResult SolveStability(const Model& model, const std::vector<double>& omega,
                               const StabilityOptions& options,
                               const std::function<void(int, int)>& progress = nullptr,
                               const std::function<bool()>& keep_going = nullptr);

}  // namespace rotorbeam
