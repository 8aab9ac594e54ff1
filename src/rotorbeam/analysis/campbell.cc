#include "rotorbeam/analysis/campbell.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <fmt/format.h>
#include <map>

#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/mode_labels.h"
#include "rotorbeam/analysis/mode_tracking.h"

namespace rotorbeam {
namespace {

// Labels by order of frequency at the last speed (an overdamped root there, at 0 Hz, by its
// decay rate): a branch counts in the order of every type with more than 25% of its energy
// (so a torsion-flap mode is T1/F3), rigid or elastic.
void LabelBranches(std::vector<CampbellBranch>* branches) {
  std::vector<int> order(branches->size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  const auto key = [&](int i) {
    const CampbellBranch& b = (*branches)[i];
    return std::pair{b.frequency_hz.back(), std::abs(b.real_part.back())};
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  std::vector<EnergyFractions> in_order;
  for (int i : order) in_order.push_back((*branches)[i].energy.back());
  const std::vector<std::string> labels = LabelModesByType(in_order);
  for (size_t k = 0; k < order.size(); ++k) (*branches)[order[k]].label = labels[k];
}

}  // namespace

CampbellResult SolveCampbell(const Model& rotor, const std::vector<double>& omega, int count,
                             const ProgressFn& progress, const ContinueFn& keep_going,
                             const EquilibriumOptions& equilibrium) {
  const Model& model = rotor.BladeModel(0);  // the diagram is blade 1's
  CampbellResult res;
  res.omega = omega;
  // Branches may leave the lowest `count` as the speed changes: two modes more are solved
  // for (four cost 13% more per speed over the tests' and the benchmark's sweeps, with the
  // same branches). Overdamped roots come besides them (SolveModes).
  const int window = count + 2;
  // the equilibria at the last three speeds (speed, q), newest last
  std::vector<std::pair<double, Eigen::VectorXd>> q_past;
  SparseMatrix K_last;                   // the last speed's tangent stiffness
  std::vector<int> last_pick;  // the mode each branch follows at the last speed
  std::vector<Eigen::VectorXcd> shapes;  // current shape of each branch
  for (size_t k = 0; k < omega.size(); ++k) {
    const Eigen::VectorXd start = ExtrapolateInOmegaSquared(q_past, omega[k]);
    EquilibriumOptions eo = equilibrium;
    eo.tangent = k ? &K_last : nullptr;
    EquilibriumResult eq = SolveEquilibrium(model, omega[k], eo, k ? &start : nullptr);
    // The extrapolation is a guess, good where the branch is smooth in omega^2; where it is
    // not (an articulated blade under gravity at low speed: the flap angle goes as
    // 1 / omega^2, and the parabola overshoots by 90 degrees), Newton from it may converge to
    // another branch. A correction of more than half the predicted change says so: then the
    // speed is solved from the last equilibrium, whose first Newton step is the tangent
    // predictor of the branch.
    if (k && eq.converged && q_past.size() > 1) {
      const double predicted = (start - q_past.back().second).lpNorm<Eigen::Infinity>();
      if ((eq.q - start).lpNorm<Eigen::Infinity>() > 0.5 * predicted) {
        const EquilibriumResult again = SolveEquilibrium(model, omega[k], eo, &q_past.back().second);
        if (again.converged) eq = again;
      }
    }
    if (!eq.converged) {
      res.message = fmt::format("at omega = {:g} rad/s: {}", omega[k], eq.message);
      return res;
    }
    if (q_past.size() == 3) q_past.erase(q_past.begin());
    q_past.emplace_back(omega[k], eq.q);
    ModesResult modes = SolveModes(model, eq.q, omega[k], window);
    // An unstable equilibrium after a stable one is most often another branch that Newton
    // fell onto (the stable branch is what a single speed's solve finds, from the rigid
    // blade's stable hinge angles): the speed is solved again from the last equilibrium,
    // then from the rigid blade, and the first stable one is taken. Where none is, the
    // branch itself has lost its stability, which the sweep reports.
    if (k && modes.ok && !modes.stable && res.instability.back().empty()) {
      const Eigen::VectorXd* last = &q_past[q_past.size() - 2].second;
      for (const Eigen::VectorXd* from : {last, static_cast<const Eigen::VectorXd*>(nullptr)}) {
        const EquilibriumResult other = SolveEquilibrium(model, omega[k], eo, from);
        if (!other.converged) continue;
        ModesResult other_modes = SolveModes(model, other.q, omega[k], window);
        if (other_modes.ok && other_modes.stable) {
          q_past.back().second = other.q;
          modes = std::move(other_modes);
          break;
        }
      }
    }
    const auto oscillating = std::count_if(modes.modes.begin(), modes.modes.end(),
                                           [](const Mode& m) { return !m.overdamped(); });
    if (!modes.ok || oscillating < count) {
      res.message = fmt::format("at omega = {:g} rad/s: {}", omega[k],
                                modes.ok ? "too few modes" : modes.message);
      return res;
    }
    std::vector<int> pick(count);
    if (k == 0) {
      res.branches.resize(count);
      for (int b = 0, j = 0; b < count; ++j)
        if (!modes.modes[j].overdamped()) pick[b++] = j;
    } else {
      std::vector<Eigen::VectorXcd> now;
      for (const Mode& m : modes.modes) now.push_back(m.shape);
      const Eigen::MatrixXd mac = ModalAssurance(shapes, now, modes.M);
      pick = MaximizeAssignment(mac);
      // Two real (overdamped) modes that merge into an oscillation, as a damped lag hinge's
      // do when the rotor starts turning, are then one pair of eigenvalues, lambda and its
      // conjugate, of which `modes` lists one. A branch left without a match (MAC < 0.5)
      // whose best match (MAC > 0.9) is such a pair follows the conjugate: the same
      // frequency and damping.
      for (int b = 0; b < count; ++b) {
        Eigen::Index j;
        const double best = mac.row(b).maxCoeff(&j);
        if (mac(b, pick[b]) < 0.5 && best > 0.9 && modes.modes[j].frequency_hz > 0)
          pick[b] = static_cast<int>(j);
      }
    }
    res.instability.push_back(modes.instability);
    K_last = modes.K;
    last_pick = pick;
    shapes.resize(count);
    for (int b = 0; b < count; ++b) {
      const Mode& m = modes.modes[pick[b]];
      CampbellBranch& br = res.branches[b];
      br.frequency_hz.push_back(m.frequency_hz);
      br.frequency_per_rev.push_back(omega[k] > 0 ? m.frequency_hz * 2 * std::numbers::pi / omega[k]
                                                  : std::numeric_limits<double>::quiet_NaN());
      br.damping_ratio.push_back(m.damping_ratio);
      br.real_part.push_back(m.real_part());
      br.overdamped.push_back(m.overdamped());
      br.energy.push_back(m.energy);
      br.type = m.type;
      br.rigid = m.rigid;
      shapes[b] = m.shape;
    }
    if (progress) progress(static_cast<int>(k + 1), static_cast<int>(omega.size()));
    if (keep_going && k + 1 < omega.size() && !keep_going()) {  // keep the completed speeds
      res.interrupted = true;
      res.omega.resize(k + 1);
      break;
    }
  }
  // Branches that end on one mode (a real pair that merged, one following the conjugate)
  // are one mode from there on: the first of them is kept.
  for (int b = count - 1; b > 0; --b)
    if (std::find(last_pick.begin(), last_pick.begin() + b, last_pick[b]) != last_pick.begin() + b)
      res.branches.erase(res.branches.begin() + b);
  LabelBranches(&res.branches);
  std::sort(res.branches.begin(), res.branches.end(), [](const auto& a, const auto& b) {
    return std::pair{a.frequency_hz.back(), std::abs(a.real_part.back())} <
           std::pair{b.frequency_hz.back(), std::abs(b.real_part.back())};
  });
  res.ok = true;
  return res;
}

}  // namespace rotorbeam
