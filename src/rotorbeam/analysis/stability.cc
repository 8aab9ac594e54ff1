#include "rotorbeam/analysis/stability.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <optional>
#include <limits>
#include <map>
#include <numbers>

#include "rotorbeam/analysis/available_cores.h"
#include "rotorbeam/analysis/floquet.h"
#include "rotorbeam/analysis/lowest_modes.h"
#include "rotorbeam/analysis/mode_labels.h"
#include "rotorbeam/analysis/mode_tracking.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/analysis/multiblade.h"
#include "rotorbeam/analysis/rotor_system.h"
#include "rotorbeam/analysis/worker_pool.h"
#include "rotorbeam/mbs/input_error.h"

namespace rotorbeam {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// A hub angle unrelated to the blades' spacing, where the steady state and the multiblade
// system are checked to be those of hub angle 0 [rad].
constexpr double kCheckAzimuth = 1.0;
// The steady state at kCheckAzimuth equals that at 0 to this fraction of its size (Newton's
// own settling is 1e-11).
constexpr double kSteadyTolerance = 1e-8;
// The multiblade matrices at kCheckAzimuth equal those at 0 to this fraction of their norm
// (round-off is 1e-14; a periodic term left shows at its own size).
constexpr double kTimeInvariance = 1e-8;
// Floquet: the periodic matrices sampled at kSamples hub angles or more (a multiple of the
// blades), their series to kHarmonics
// (the blades turn the support's coupling at 1/rev and its own terms at 2/rev, eq. in
// docs/equations.md, "Rotor stability"); content beyond kBeyond relative fails the speed.
constexpr int kSamples = 8, kHarmonics = 3;
constexpr double kBeyond = 1e-9;
constexpr double kStepAngle = 0.12;
// Two blades of one model whose extended coordinates agree to this fraction have the same
// equations at the same azimuth (identical blades at a steady state agree to Newton's
// settling, 1e-11; the matrices then differ by as much, far below the roots' accuracy).
constexpr double kSameState = 1e-9;
// A blade's lowest eigenvalue of (K_s, M) below -kStaticInstability max(Omega^2, 1 s^-2): a
// statically unstable state (round-off of a free hinge's zero is far below).
constexpr double kStaticInstability = 1e-3;

const std::complex<double> kI(0, 1);

// The rotor's equations at rest in the hub frame (Z' = Z'' = 0) at speed omega, hub angle psi.
RotorEvaluation EvaluateAtRest(const Model& model, const Eigen::VectorXd& Z, double omega,
                               double psi, Jacobians jacobians) {
  BladeDrive hub;
  hub.omega = omega;
  hub.azimuth = psi;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(Z.size());
  return EvaluateRotor(model, Z, zero, zero, hub, jacobians);
}

// The reduction X -> Z, Z = P X, P = diag(Phi_1, ..., Phi_N, I), and the labels of blade 1's
// modes.
struct Reduction {
  std::vector<Eigen::MatrixXd> Phi;  // per blade
  std::vector<int> offset;           // of each blade in Z, then the support's
  std::vector<std::string> blade_labels;  // F1, L1, ... of the basis, by frequency
  double lowest = 0;  // the bases' lowest eigenvalue of (K_s, M) [1/s^2]: < 0 a static instability
  std::string message;
};

// P^T A P by P's blocks (A P: each blade's columns times its basis; then P^T of that by rows).
Eigen::MatrixXd ReduceMatrix(const SparseMatrix& A, const Reduction& r) {
  const int N = static_cast<int>(r.Phi.size()), m = static_cast<int>(r.Phi[0].cols());
  const int os = r.offset[N], ns = static_cast<int>(A.cols()) - os;
  Eigen::MatrixXd AP(A.rows(), N * m + ns);
  for (int b = 0; b < N; ++b) {
    const int n = static_cast<int>(r.Phi[b].rows());
    AP.middleCols(b * m, m) = A.middleCols(r.offset[b], n) * r.Phi[b];
  }
  AP.rightCols(ns) = A.rightCols(ns);
  Eigen::MatrixXd out(N * m + ns, N * m + ns);
  for (int b = 0; b < N; ++b) {
    const int n = static_cast<int>(r.Phi[b].rows());
    out.middleRows(b * m, m) = r.Phi[b].transpose() * AP.middleRows(r.offset[b], n);
  }
  out.bottomRows(ns) = AP.bottomRows(ns);
  return out;
}

Reduction Reduce(const Model& model, const Eigen::VectorXd& Z, const RotorEvaluation& e, int m) {
  const int N = model.blade_count();
  Reduction r;
  std::vector<std::pair<const Model*, Eigen::MatrixXd>> bases;  // one per distinct blade
  for (int b = 0; b < N; ++b) {
    const Model& blade = model.BladeModel(b);
    const int o = BladeOffset(model, b), nb = blade.free_dofs();
    auto it = std::find_if(bases.begin(), bases.end(), [&](const auto& x) { return x.first == &blade; });
    if (it == bases.end()) {
      const SparseMatrix K = e.K.block(o, o, nb, nb), M = e.M.block(o, o, nb, nb);
      const ModalBasis basis = LowestModes(K, M, m);
      if (!basis.message.empty()) {
        r.message = fmt::format("blade {}'s modes: {}", b + 1, basis.message);
        return r;
      }
      r.lowest = bases.empty() ? basis.lambda(0) : std::min(r.lowest, basis.lambda(0));
      bases.emplace_back(&blade, basis.Phi);
      it = std::prev(bases.end());
    }
    r.Phi.push_back(it->second);
    r.offset.push_back(o);
  }
  r.offset.push_back(SupportOffset(model));
  const Model& first = model.BladeModel(0);
  const std::vector<EnergyFractions> fractions = CalcEnergyFractions(
      first, Z.segment(BladeOffset(model, 0), first.free_dofs()),
      bases.front().second.cast<std::complex<double>>());
  r.blade_labels = LabelModesByType(fractions);
  return r;
}

// The reduced rotor's matrices at hub angle psi.
struct Reduced {
  Eigen::MatrixXd M, D, K;
};
Reduced EvaluateReduced(const Model& model, const Eigen::VectorXd& Z, double omega, double psi,
                        const Reduction& P) {
  const RotorEvaluation e = EvaluateAtRest(model, Z, omega, psi, Jacobians::all);
  return {ReduceMatrix(e.M, P), ReduceMatrix(e.D, P), ReduceMatrix(e.K, P)};
}

// Candidate labels of the rotor's modes and each one's share of a mode's content c (in the
// multiblade coordinates Q of the reduced rotor, MultibladeCoordinateOf's blocks of m) at the
// frequency omega_f [rad/s]: collective and differential coordinates weigh N, cyclic ones N / 2
// (the sum over the blades of cos^2), the support's its mass. A cyclic pair of order o (q_oc,
// q_os) is split into its whirl forward in the non-rotating frame, |a_c + i a_s|^2, and
// backward: forward at omega_f > o Omega is the progressing mode (omega_R + o Omega), forward
// below it and backward the regressing one (|omega_R - o Omega|). Per blade mode the
// candidates follow the blocks: collective, then progressing and regressing of each order,
// then differential.
class Labeller {
 public:
  Labeller(const Model& model, int m, const std::vector<std::string>& blade_labels,
           const Eigen::VectorXd& support_mass, double omega)
      : N_(model.blade_count()), m_(m), omega_(omega), support_mass_(support_mass) {
    for (int j = 0; j < m; ++j) {
      for (int beta = 0; beta < N_; ++beta) {
        const MultibladeCoordinate c = MultibladeCoordinateOf(N_, beta);
        if (c.order == 0) {
          labels_.push_back(blade_labels[j] + " collective");
        } else if (Differential(c)) {
          labels_.push_back(blade_labels[j] + " differential");
        } else if (!c.sine) {
          const std::string order = c.order > 1 ? fmt::format(" {}", c.order) : "";
          labels_.push_back(blade_labels[j] + " progressing" + order);
          labels_.push_back(blade_labels[j] + " regressing" + order);
        }
      }
    }
    for (const SupportAxisSpec& s : model.support)
      labels_.push_back(fmt::format("support {}", NameOf(s.direction)));
  }

  int count() const { return static_cast<int>(labels_.size()); }
  const std::string& label(int k) const { return labels_[k]; }

  // The weights of Q's coordinates for the content w_i |c_i|^2 (Floquet's resolution).
  Eigen::VectorXd Weights() const {
    Eigen::VectorXd w(N_ * m_ + support_mass_.size());
    for (int beta = 0; beta < N_; ++beta)
      w.segment(beta * m_, m_).setConstant(Weight(MultibladeCoordinateOf(N_, beta)));
    w.tail(support_mass_.size()) = support_mass_;
    return w;
  }

  Eigen::VectorXd Shares(const Eigen::VectorXcd& c, double omega_f) const {
    Eigen::VectorXd s = Eigen::VectorXd::Zero(count());
    int k = 0;
    for (int j = 0; j < m_; ++j) {
      for (int beta = 0; beta < N_; ++beta) {
        const MultibladeCoordinate q = MultibladeCoordinateOf(N_, beta);
        if (q.order == 0 || Differential(q)) {
          s(k++) = Weight(q) * std::norm(c(beta * m_ + j));
        } else if (!q.sine) {  // the pair (cos, sin) of blocks beta, beta + 1
          const std::complex<double> a_c = c(beta * m_ + j), a_s = c((beta + 1) * m_ + j);
          const double forward = 0.5 * Weight(q) * std::norm(a_c + kI * a_s);
          const double backward = 0.5 * Weight(q) * std::norm(a_c - kI * a_s);
          const bool progressing = omega_f > q.order * omega_;
          s(k++) = progressing ? forward : 0.0;
          s(k++) = progressing ? backward : forward + backward;
        }
      }
    }
    for (Eigen::Index d = 0; d < support_mass_.size(); ++d)
      s(k++) = support_mass_(d) * std::norm(c(N_ * m_ + d));
    const double sum = s.sum();
    return sum > 0 ? Eigen::VectorXd(s / sum) : s;
  }

 private:
  bool Differential(const MultibladeCoordinate& c) const { return c.order > 0 && 2 * c.order == N_; }
  // sum over the blades of the coordinate's function squared
  double Weight(const MultibladeCoordinate& c) const {
    return c.order == 0 || Differential(c) ? N_ : 0.5 * N_;
  }

  int N_, m_;
  double omega_;
  Eigen::VectorXd support_mass_;
  std::vector<std::string> labels_;
};

// One eigenvalue in the non-rotating frame with its content in Q.
struct Root {
  std::complex<double> lambda;
  Eigen::VectorXcd content;
};

// The modes from the roots with Im >= 0, labelled by the assignment that maximizes the
// summed shares, each label once: the oscillating roots among the candidates, the real roots
// (an overdamped coordinate has two) among the candidates marked "real" and "real 2".
std::vector<RotorMode> LabelRoots(const std::vector<Root>& roots, const Labeller& labeller) {
  std::vector<int> oscillating, real;
  for (size_t k = 0; k < roots.size(); ++k) {
    if (roots[k].lambda.imag() > 0) oscillating.push_back(static_cast<int>(k));
    if (roots[k].lambda.imag() == 0) real.push_back(static_cast<int>(k));
  }
  std::vector<RotorMode> modes;
  const int c = labeller.count();
  if (!oscillating.empty()) {
    Eigen::MatrixXd score(oscillating.size(), c);
    for (size_t r = 0; r < oscillating.size(); ++r) {
      const Root& x = roots[oscillating[r]];
      score.row(r) = labeller.Shares(x.content, x.lambda.imag()).transpose();
    }
    const std::vector<int> assigned = MaximizeAssignment(score);
    for (size_t r = 0; r < oscillating.size(); ++r)
      modes.push_back({roots[oscillating[r]].lambda, labeller.label(assigned[r])});
  }
  if (!real.empty()) {
    // the second copy of a label scores a little less: it is taken after the first
    Eigen::MatrixXd score(real.size(), 2 * c);
    for (size_t r = 0; r < real.size(); ++r) {
      const Eigen::VectorXd share = labeller.Shares(roots[real[r]].content, 0.0);
      score.row(r) << share.transpose(), (share * (1 - 1e-9)).transpose();
    }
    const std::vector<int> assigned = MaximizeAssignment(score);
    // of a label's two roots, the one that decays slower is "real"
    for (size_t r = 0; r < real.size(); ++r) {
      int second = 0;
      for (size_t q = 0; q < real.size(); ++q) {
        second += q != r && assigned[q] % c == assigned[r] % c &&
                  std::abs(roots[real[q]].lambda.real()) < std::abs(roots[real[r]].lambda.real());
      }
      modes.push_back({roots[real[r]].lambda,
                       labeller.label(assigned[r] % c) + (second ? " real 2" : " real")});
    }
  }
  double largest = 0;
  for (const RotorMode& x : modes) largest = std::max(largest, std::abs(x.lambda));
  for (RotorMode& x : modes)
    x.unstable = x.lambda.real() > kUnstableRatio * std::abs(x.lambda) + kUnstableFloor * largest;
  std::sort(modes.begin(), modes.end(), [](const RotorMode& a, const RotorMode& b) {
    return std::pair{a.lambda.imag(), -a.lambda.real()} < std::pair{b.lambda.imag(), -b.lambda.real()};
  });
  return modes;
}

// The steady state at omega: from `start` where it converges (*continued), else from scratch.
std::string SolveSteadyState(const Model& model, double omega, const StabilityOptions& options,
                             const Eigen::VectorXd* start, Eigen::VectorXd* Z, bool* continued) {
  BladeDrive hub;
  hub.omega = omega;
  RotorStatic st;
  if (start) st = SolveRotorStatic(model, *start, hub);
  if (st.converged) {
    for (int b = 0; b < model.blade_count(); ++b) {
      const Model& blade = model.BladeModel(b);
      if (!CheckBeamValidity(blade, st.Z.segment(BladeOffset(model, b), blade.free_dofs())).empty())
        st.converged = false;
    }
  }
  *continued = st.converged;
  if (!st.converged) {
    st = SolveRotorSteadyState(model, hub, options.equilibrium).rotor;
    if (!st.converged) return "no steady state: " + st.message;
  }
  *Z = st.Z;
  return {};
}

}  // namespace

double RotorMode::frequency_hz() const { return lambda.imag() / (2 * std::numbers::pi); }

double RotorMode::damping_ratio() const {
  const double a = std::abs(lambda);
  return a > 0 ? -lambda.real() / a : 0.0;
}

bool StabilityResult::any_failed() const {
  return std::any_of(failure.begin(), failure.end(), [](const std::string& f) { return !f.empty(); });
}

std::string MultibladeInapplicable(const Model& model) {
  if (model.blade_count() < 3) {
    return fmt::format("multiblade coordinates need three blades or more; the rotor has {} "
                       "(--method floquet applies)",
                       model.blade_count());
  }
  if (!model.identical_blades()) {
    return "multiblade coordinates need identical blades; rotor.blade_changes makes them "
           "dissimilar (--method floquet applies)";
  }
  return {};
}

StabilityMethod ResolveMethod(const Model& model, StabilityMethod requested) {
  if (requested != StabilityMethod::automatic) return requested;
  return MultibladeInapplicable(model).empty() ? StabilityMethod::mbc : StabilityMethod::floquet;
}

void CheckStabilityRequest(const Case& c, const Model& model, const StabilityOptions& options) {
  if (options.method == StabilityMethod::mbc) {
    const std::string why = MultibladeInapplicable(model);
    if (!why.empty()) throw InputError("command line", "--method", why);
  }
  int fewest = model.free_dofs();
  for (int b = 0; b < model.blade_count(); ++b)
    fewest = std::min(fewest, model.BladeModel(b).free_dofs());
  if (options.modes < 1 || options.modes > fewest) {
    throw InputError("command line", "--modes",
                     fmt::format("modes per blade from 1 to {} (a blade's generalized "
                                 "coordinates), got {}",
                                 fewest, options.modes));
  }
  if (c.rotor.gravity.head<2>().norm() > 0) {
    throw InputError(c.source, "rotor.gravity",
                     "stability linearizes about a steady state; gravity with a component in "
                     "the rotor plane turns with the blades and leaves the rotor none (gravity "
                     "along the shaft, [0, 0, -9.81], or none)");
  }
}

namespace {

// The state at another hub angle: the residual there, each row over its stiffness, is the
// Jacobi estimate of how far that angle's static state is (an out-of-balance force over the
// support's spring, a blade's weight turned over its hinge's stiffness; on a row without
// stiffness, a free support direction, over m Omega^2: a free mass's response to a force
// turning at 1/rev). A failure, or empty.
std::string CheckSteadyState(const Model& model, const Eigen::VectorXd& Z, double omega,
                             const RotorEvaluation& e0) {
  const RotorEvaluation e = EvaluateAtRest(model, Z, omega, kCheckAzimuth, Jacobians::none);
  const double size = std::max(Z.lpNorm<Eigen::Infinity>(), model.axis_length);
  const Eigen::VectorXd k = e0.K.diagonal().cwiseAbs(), mass = e0.M.diagonal().cwiseAbs();
  double away = 0;
  for (Eigen::Index i = 0; i < e.residual.size(); ++i) {
    const double scale = k(i) > 0 ? k(i) : mass(i) * omega * omega;
    if (scale > 0) away = std::max(away, std::abs(e.residual(i)) / scale);
  }
  if (away <= kSteadyTolerance * size) return {};
  return "the rotor's static state turns with the hub (gravity in the rotor plane, or "
         "dissimilar blades that load the hub unevenly): there is no steady state to "
         "linearize about";
}

// The roots in multiblade coordinates (at rest nothing turns, and the system is time
// invariant as it is), checked time invariant at kCheckAzimuth where `check`. A failure, or
// empty.
std::string MultibladeRoots(const Model& model, const Eigen::VectorXd& Z, double omega,
                            const Reduction& red, const Reduced& r0, bool check,
                            std::vector<Root>* roots) {
  const int N = model.blade_count(), m = static_cast<int>(red.Phi[0].cols()),
            ns = model.support_count();
  const MultibladeSystem q = ToMultiblade(r0.M, r0.D, r0.K, N, m, ns, 0.0, omega);
  if (check && omega != 0) {
    const Reduced r1 = EvaluateReduced(model, Z, omega, kCheckAzimuth, red);
    const MultibladeSystem q1 = ToMultiblade(r1.M, r1.D, r1.K, N, m, ns, kCheckAzimuth, omega);
    const double change = std::max({(q1.M - q.M).norm() / q.M.norm(),
                                    (q1.D - q.D).norm() / std::max(q.D.norm(), 1e-300),
                                    (q1.K - q.K).norm() / q.K.norm()});
    if (change > kTimeInvariance) {
      return fmt::format(
          "the rotor in multiblade coordinates is not time invariant (its matrices change by "
          "{:.1e} of their size over the hub angle); --method floquet applies",
          change);
    }
  }
  const SecondOrderModes s = SolveSecondOrderModes(q.M, q.D, q.K);
  for (Eigen::Index k = 0; k < s.lambda.size(); ++k) roots->push_back({s.lambda(k), s.shapes.col(k)});
  return {};
}

// A blade's share of the reduced rotor's matrices, Pb^T A_b Pb (Pb = diag(Phi_b, I)) of its
// equations in its extended coordinates (z_b, s): ReduceMatrix of a rotor of that one blade.
Reduced ReduceBlade(const Linearization& lin, const Eigen::MatrixXd& Phi) {
  Reduction one;
  one.Phi = {Phi};
  one.offset = {0, static_cast<int>(Phi.rows())};
  return {ReduceMatrix(lin.M, one), ReduceMatrix(lin.D, one), ReduceMatrix(lin.K, one)};
}

// The reduced rotor's matrices at the hub angles 2 pi k / samples, k = 0 ... samples - 1 (r0
// at 0), samples a multiple of N. Each differs from r0 by its blades' shares: blade b at hub
// angle psi_k is at the azimuth index (k + b samples / N) mod samples, so that the blades of
// one model whose states agree (identical blades at a steady state, to Newton's settling)
// pass the same azimuths, and each (model, azimuth) is evaluated once.
std::vector<Reduced> ReducedOverRevolution(const Model& model, const Eigen::VectorXd& Z,
                                           double omega, const Reduction& red, const Reduced& r0,
                                           int samples) {
  const int N = model.blade_count(), m = static_cast<int>(red.Phi[0].cols()),
            ns = model.support_count(), step = samples / N;
  struct Evaluated {
    const Model* blade;
    Eigen::VectorXd z;  // its extended coordinates
    std::vector<Reduced> share;  // by azimuth index, evaluated where asked
  };
  std::vector<Evaluated> evaluated;
  std::vector<int> of_blade(N);  // blade -> its entry in evaluated
  for (int b = 0; b < N; ++b) {
    const Model& blade = model.BladeModel(b);
    const Eigen::VectorXd z = BladeCoordinates(model, Z, b);
    const auto same = [&](const Evaluated& e) {
      return e.blade == &blade && (e.z - z).lpNorm<Eigen::Infinity>() <=
                                      kSameState * (1 + z.lpNorm<Eigen::Infinity>());
    };
    auto it = std::find_if(evaluated.begin(), evaluated.end(), same);
    if (it == evaluated.end()) {
      evaluated.push_back({&blade, z, std::vector<Reduced>(samples)});
      it = std::prev(evaluated.end());
    }
    of_blade[b] = static_cast<int>(it - evaluated.begin());
  }
  const auto share = [&](int b, int a) -> const Reduced& {
    Evaluated& e = evaluated[of_blade[b]];
    if (e.share[a].M.size() == 0) {
      BladeDrive drive;
      drive.omega = omega;
      drive.azimuth = 2 * std::numbers::pi * a / samples;
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(e.z.size());
      e.share[a] =
          ReduceBlade(EvaluateBlade(*e.blade, e.z, zero, zero, drive, Jacobians::all), red.Phi[b]);
    }
    return e.share[a];
  };
  // blade b's share scattered into the rotor's reduced matrices, with the sign `sign`
  const auto add = [&](int b, const Reduced& r, double sign, Reduced* out) {
    const int o = b * m, os = N * m;
    for (auto [A, a] : {std::pair{&out->M, &r.M}, {&out->D, &r.D}, {&out->K, &r.K}}) {
      A->block(o, o, m, m) += sign * a->topLeftCorner(m, m);
      A->block(o, os, m, ns) += sign * a->topRightCorner(m, ns);
      A->block(os, o, ns, m) += sign * a->bottomLeftCorner(ns, m);
      A->block(os, os, ns, ns) += sign * a->bottomRightCorner(ns, ns);
    }
  };
  Reduced own = r0;  // the support's own terms: r0 less the blades' shares at hub angle 0
  for (int b = 0; b < N; ++b) add(b, share(b, (b * step) % samples), -1.0, &own);
  std::vector<Reduced> out(samples, own);
  out[0] = r0;
  for (int k = 1; k < samples; ++k)
    for (int b = 0; b < N; ++b) add(b, share(b, (k + b * step) % samples), 1.0, &out[k]);
  return out;
}

// The Floquet exponents of the reduced rotor (its periodic matrices from kSamples hub
// angles or more). A failure, or empty.
std::string FloquetRoots(const Model& model, const Eigen::VectorXd& Z, double omega,
                         const Reduction& red, const Reduced& r0, const Labeller& labeller,
                         int min_steps, std::vector<Root>* roots, int* unresolved) {
  const int N = model.blade_count(), m = static_cast<int>(red.Phi[0].cols()),
            ns = model.support_count();
  const int samples = N * ((kSamples + N - 1) / N);  // a multiple of N
  const std::vector<Reduced> at = ReducedOverRevolution(model, Z, omega, red, r0, samples);
  std::vector<Eigen::MatrixXd> Ms, Ds, Ks;
  for (const Reduced& rk : at) {
    Ms.push_back(rk.M);
    Ds.push_back(rk.D);
    Ks.push_back(rk.K);
  }
  PeriodicSystem sys;
  sys.omega = omega;
  double beyond_m = 0, beyond_d = 0, beyond_k = 0;
  sys.M = FourierSeries(Ms, kHarmonics, &beyond_m);
  sys.D = FourierSeries(Ds, kHarmonics, &beyond_d);
  sys.K = FourierSeries(Ks, kHarmonics, &beyond_k);
  const double beyond = std::max({beyond_m, beyond_d, beyond_k});
  if (beyond > kBeyond) {
    return fmt::format("the rotor's periodic coefficients have harmonics above {}/rev ({:.1e} "
                       "of their size), which the Floquet analysis does not represent",
                       kHarmonics, beyond);
  }
  // Steps: the periodic coefficients couple the blades through the support, and Magnus'
  // error is that of the coupled motion: h w_s <= kStepAngle for the support's fastest
  // direction w_s (on the whole rotor's mass): 3e-8 of the roots measured on the example
  // case, 3e-6 at twice the step.
  double w_s = omega;
  for (int d = 0; d < ns; ++d) {
    const int i = N * m + d;
    if (r0.K(i, i) > 0) w_s = std::max(w_s, std::sqrt(r0.K(i, i) / r0.M(i, i)));
  }
  const double revolution = 2 * std::numbers::pi / omega;
  const int steps =
      std::max(min_steps, 8 * static_cast<int>(std::ceil(revolution * w_s / (8 * kStepAngle))));
  const FloquetResult f = SolveFloquet(
      sys, steps,
      [&](double psi) -> Eigen::MatrixXd { return MakeMultibladeTransform(N, m, ns, psi).T.inverse(); },
      labeller.Weights());
  if (!f.ok) return "Floquet analysis: " + f.message;
  for (const FloquetExponent& x : f.exponents) roots->push_back({x.lambda, x.content});
  *unresolved = f.unresolved;
  return {};
}

// A speed's steady state and its reduction (the sequential part of a sweep: each speed starts
// from the last ones' states), then its roots (independent of the other speeds).
struct SpeedWork {
  StabilityAtSpeed out;
  Reduction red;
  Reduced r0;
};

// The steady state is checked at another hub angle (CheckSteadyState) where `check_steady`, and
// always for dissimilar blades (identical blades with gravity along the shaft are steady by
// symmetry: the check is against a model that is not, and is made at a sweep's first speed).
SpeedWork PrepareSpeed(const Model& model, double omega, const StabilityOptions& options,
                       const Eigen::VectorXd* start, bool check_steady) {
  SpeedWork w;
  StabilityAtSpeed& out = w.out;
  out.omega = omega;
  bool continued = false;
  out.failure = SolveSteadyState(model, omega, options, start, &out.Z, &continued);
  if (!out.failure.empty()) return w;
  RotorEvaluation e0 = EvaluateAtRest(model, out.Z, omega, 0.0, Jacobians::all);
  w.red = Reduce(model, out.Z, e0, options.modes);
  // A blade statically unstable at the state continued from the last speeds is most often
  // another branch that Newton fell onto (an articulated blade hanging at rest: the
  // extrapolation lands on the inverted one); the state from scratch, which starts from the
  // rigid blade's stable hinge angles, is what `equilibrium` finds, and is taken where it is
  // statically stable.
  if (continued && w.red.message.empty() &&
      w.red.lowest < -kStaticInstability * std::max(omega * omega, 1.0)) {
    BladeDrive hub;
    hub.omega = omega;
    const RotorStatic again = SolveRotorSteadyState(model, hub, options.equilibrium).rotor;
    if (again.converged) {
      RotorEvaluation e = EvaluateAtRest(model, again.Z, omega, 0.0, Jacobians::all);
      Reduction r = Reduce(model, again.Z, e, options.modes);
      if (r.message.empty() && r.lowest > w.red.lowest) {
        out.Z = again.Z;
        e0 = std::move(e);
        w.red = std::move(r);
      }
    }
  }
  out.failure = w.red.message;
  if (out.failure.empty() && (check_steady || !model.identical_blades()))
    out.failure = CheckSteadyState(model, out.Z, omega, e0);
  if (!out.failure.empty()) return w;
  w.r0 = {ReduceMatrix(e0.M, w.red), ReduceMatrix(e0.D, w.red), ReduceMatrix(e0.K, w.red)};
  return w;
}

void SolveRoots(const Model& model, StabilityMethod method, const StabilityOptions& options,
                bool check_invariance, SpeedWork* w) {
  StabilityAtSpeed& out = w->out;
  if (!out.failure.empty()) return;
  const Labeller labeller(model, options.modes, w->red.blade_labels,
                          w->r0.M.diagonal().tail(model.support_count()), out.omega);
  std::vector<Root> roots;
  out.failure = method == StabilityMethod::mbc || out.omega == 0
                    ? MultibladeRoots(model, out.Z, out.omega, w->red, w->r0,
                                      check_invariance && method == StabilityMethod::mbc, &roots)
                    : FloquetRoots(model, out.Z, out.omega, w->red, w->r0, labeller,
                                   options.floquet_steps, &roots, &out.unresolved);
  if (out.failure.empty()) out.modes = LabelRoots(roots, labeller);
}

}  // namespace

StabilityAtSpeed SolveStabilityAt(const Model& model, double omega, StabilityMethod method,
                                  const StabilityOptions& options, const Eigen::VectorXd* start,
                                  bool check_invariance) {
  SpeedWork w = PrepareSpeed(model, omega, options, start, true);
  SolveRoots(model, method, options, check_invariance, &w);
  return std::move(w.out);
}

StabilityResult SolveStability(const Model& model, const std::vector<double>& omega,
                               const StabilityOptions& options,
                               const std::function<void(int, int)>& progress,
                               const std::function<bool()>& keep_going) {
  StabilityResult res;
  res.method = ResolveMethod(model, options.method);
  res.modes = options.modes;
  std::vector<std::pair<double, Eigen::VectorXd>> solved;  // the last three (omega, Z)
  // identical blades' steady state and the multiblade system's time invariance, at the first
  // speed solved above rest
  bool checked = false;
  // Floquet's roots, most of a speed's cost, are found for several speeds at once by a pool of
  // threads while this one solves the next steady states (those follow each other);
  // multiblade's are found in turn.
  const int threads = options.threads > 0 ? options.threads : AvailableCores();
  const bool parallel = res.method == StabilityMethod::floquet && threads > 1;
  std::vector<SpeedWork> work;
  work.reserve(omega.size());  // the workers hold pointers into it
  std::optional<WorkerPool> pool;
  if (parallel) pool.emplace(threads);
  int reported = 0;
  const auto report = [&](int done) {
    for (; reported < done; ++reported)
      if (progress) progress(reported + 1, static_cast<int>(omega.size()));
  };
  for (size_t k = 0; k < omega.size(); ++k) {
    const Eigen::VectorXd start = ExtrapolateInOmegaSquared(solved, omega[k]);
    work.push_back(
        PrepareSpeed(model, omega[k], options, start.size() ? &start : nullptr, !checked));
    SpeedWork* w = &work.back();
    if (w->out.failure.empty()) {
      solved.emplace_back(omega[k], w->out.Z);
      if (solved.size() > 3) solved.erase(solved.begin());
    }
    if (pool) {
      checked = checked || (w->out.failure.empty() && omega[k] > 0);  // before a worker writes it
      pool->Submit([&model, &res, &options, w] { SolveRoots(model, res.method, options, false, w); });
      report(pool->Completed());
    } else {
      SolveRoots(model, res.method, options, !checked, w);
      checked = checked || (w->out.failure.empty() && omega[k] > 0);
      report(static_cast<int>(k + 1));
    }
    if (k + 1 < omega.size() && keep_going && !keep_going()) {
      res.interrupted = true;
      break;
    }
  }
  if (pool) {
    for (int done = reported; done < static_cast<int>(work.size());) report(done = pool->WaitForMore(done));
    pool->Finish();
  }
  std::vector<StabilityAtSpeed> speeds;
  for (SpeedWork& w : work) speeds.push_back(std::move(w.out));
  const size_t n = speeds.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::map<std::string, size_t> index;
  std::vector<double> growth(n, nan);  // the largest real part per speed
  for (size_t k = 0; k < n; ++k) {
    res.omega.push_back(speeds[k].omega);
    res.failure.push_back(speeds[k].failure);
    res.unresolved.push_back(speeds[k].unresolved);
    for (const RotorMode& x : speeds[k].modes) {
      auto [it, added] = index.try_emplace(x.label, res.branches.size());
      if (added) {
        StabilityBranch b;
        b.label = x.label;
        b.frequency_hz.assign(n, nan);
        b.damping_ratio.assign(n, nan);
        b.real_part.assign(n, nan);
        res.branches.push_back(std::move(b));
      }
      StabilityBranch& b = res.branches[it->second];
      b.frequency_hz[k] = x.frequency_hz();
      b.damping_ratio[k] = x.damping_ratio();
      b.real_part[k] = x.lambda.real();
      growth[k] = std::isnan(growth[k]) ? x.lambda.real() : std::max(growth[k], x.lambda.real());
    }
  }
  // branches by frequency at their first speed
  auto first = [&](const StabilityBranch& b) {
    for (double f : b.frequency_hz)
      if (!std::isnan(f)) return f;
    return nan;
  };
  std::stable_sort(res.branches.begin(), res.branches.end(),
                   [&](const StabilityBranch& a, const StabilityBranch& b) { return first(a) < first(b); });
  // unstable ranges: runs of speeds with an unstable mode
  std::vector<bool>& unstable = res.unstable_at;
  unstable.assign(n, false);
  for (size_t k = 0; k < n; ++k)
    for (const RotorMode& x : speeds[k].modes) unstable[k] = unstable[k] || x.unstable;
  for (size_t k = 0; k < n;) {
    if (!unstable[k]) {
      ++k;
      continue;
    }
    size_t e = k;
    while (e + 1 < n && unstable[e + 1]) ++e;
    UnstableRange u;
    u.max_real_part = -std::numeric_limits<double>::infinity();
    for (size_t j = k; j <= e; ++j) u.max_real_part = std::max(u.max_real_part, growth[j]);
    // the crossing of zero between a solved stable neighbour and the range's end, of the
    // branch with the largest real part at the range's end
    auto crossing = [&](size_t inside, size_t outside) {
      const StabilityBranch* top = nullptr;
      for (const StabilityBranch& br : res.branches)
        if (!std::isnan(br.real_part[inside]) && (!top || br.real_part[inside] > top->real_part[inside]))
          top = &br;
      const double a = top->real_part[outside], b = top->real_part[inside];
      if (std::isnan(a) || a >= 0 || !(b > 0)) return res.omega[inside];
      return res.omega[outside] + (res.omega[inside] - res.omega[outside]) * (-a) / (b - a);
    };
    u.from = k > 0 ? crossing(k, k - 1) : res.omega[k];
    u.to = e + 1 < n ? crossing(e, e + 1) : res.omega[e];
    res.unstable.push_back(u);
    k = e + 1;
  }
  return res;
}

}  // namespace rotorbeam
