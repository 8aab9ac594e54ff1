#include "rotorbeam/analysis/equilibrium.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <fmt/format.h>

#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/bordered_band_lu.h"
#include "rotorbeam/beam/strain_energy.h"

namespace rotorbeam {
namespace {

// Round-off floors: the internal force of an undeformed element off the x axis is not exactly
// zero but ~eps EA, and displacements are resolved to ~eps times the blade's size.
struct RoundOff {
  double force;   // [N]
  double length;  // [m]
};

RoundOff RoundOffFloors(const Model& model) {
  double EA = 0;
  for (const BeamElement& el : model.elements)
    for (const SectionPoint& p : el.points) EA = std::max(EA, p.EA);
  const double eps = std::numeric_limits<double>::epsilon();
  return {10 * eps * EA * std::sqrt(static_cast<double>(model.free_dofs())),
          1e3 * eps * std::max(model.axis_length, 1.0)};
}

// The round-off of the residual's elastic part at a state with the tangent K: row i's terms
// are of the size K_ii x_i, where x_i is what DOF i's kinematics resolve to eps: a nodal
// translation the length of its elements (the corotated element's relative position,
// eq. (2)'s S_tra over one element), a rotation or a differential DOF 1. Summed in squares,
// as independent errors.
double TangentRoundOff(const Model& model, const SparseMatrix& K) {
  const double eps = std::numeric_limits<double>::epsilon();
  double sum = 0;
  for (int i = 0; i < model.flexible_dofs(); ++i) {
    const int full = i + kNodeDofs, k = full % kDofStride;
    double x = 1.0;
    if (k < 3) {
      const int node = full / kDofStride;
      double h = 0;
      if (node > 0) h = std::max(h, model.elements[node - 1].L);
      if (node < model.element_count()) h = std::max(h, model.elements[node].L);
      x = h;
    }
    const double t = K.coeff(i, i) * x;
    sum += t * t;
  }
  return eps * std::sqrt(sum);
}

struct NewtonOutcome {
  bool converged = false;
  int iterations = 0;
  double residual = 0;
  std::string nonfinite;  // where NaN or inf appeared, if they did
};

// Newton at load factor lambda from q (updated in place).
NewtonOutcome Newton(const Model& model, double omega, double lambda,
                     const EquilibriumOptions& opt, Eigen::VectorXd* q) {
  const BladeDrive drive = SteadyDrive(model, omega * std::sqrt(lambda), lambda, opt.blade);
  NewtonOutcome out;
  const RoundOff floor = RoundOffFloors(model);
  BorderedBandLU lu;
  // The residual at *q where the line search has it already, and the load scale of the last
  // tangent: a converged state needs no tangent of its own.
  Eigen::VectorXd r_known;
  double scale_known = -1;
  for (int it = 0; it <= opt.max_iterations; ++it) {
    if (r_known.size() && scale_known >= 0 &&
        r_known.norm() <= std::max(opt.tolerance * scale_known, floor.force)) {
      out.residual = r_known.norm();
      out.converged = true;
      return out;
    }
    const Linearization lin = Linearize(model, *q, drive, true);
    const double r = lin.residual.norm();
    out.residual = r;
    // Load scale: the residual's own parts, so that the test is unit-consistent.
    const double scale = lin.f_internal.norm() + (lin.residual - lin.f_internal).norm();
    scale_known = scale;
    if (!std::isfinite(r)) {
      out.nonfinite = FirstNonFinite(model, lin.residual);
      return out;
    }
    if (r <= std::max(opt.tolerance * scale, floor.force)) {
      out.converged = true;
      return out;
    }
    if (it == opt.max_iterations) return out;
    if (!lu.Factorize(lin.K, model.hinge_count())) {
      // A singular tangent: a hinge without spring where nothing holds it yet (an articulated
      // blade at rest). Its residual row is zero there, so a tiny stiffness on the diagonal
      // (1e-10 of the largest) leaves it where it is and the rest is solved as before.
      SparseMatrix K = lin.K;
      const double d = 1e-10 * K.diagonal().cwiseAbs().maxCoeff();
      for (int i = 0; i < K.rows(); ++i) K.coeffRef(i, i) += d;
      if (!lu.Factorize(K, model.hinge_count())) return out;
    }
    const Eigen::VectorXd dq = lu.Solve(-lin.residual);
    if (!dq.allFinite()) return out;
    // A Newton correction below 1e-10 of q: with quadratic convergence the error is far
    // below that, and the residual is at the floor that round-off in f_int - Q allows (it
    // grows with the stiffness and the number of elements).
    const double q_max = q->lpNorm<Eigen::Infinity>();
    if (dq.lpNorm<Eigen::Infinity>() <= 1e-10 * q_max + floor.length &&
        r <= std::max(1e-6 * scale, floor.force)) {
      out.converged = true;
      return out;
    }
    // A residual at the round-off of the tangent's own terms, eps |K_ii| x_i with x_i the
    // length that DOF i's terms are computed from (see TangentRoundOff): it grows with the
    // stiffness and as the elements shorten, 12 EI / L^2 per bending row, so that a fine mesh
    // stalls there, above any fixed floor. With the correction below 1e-6 of the state,
    // quadratic convergence leaves an error of ~1e-12 of it after it: taken, and done.
    if (r <= TangentRoundOff(model, lin.K) &&
        dq.lpNorm<Eigen::Infinity>() <= 1e-6 * std::max(q_max, floor.length)) {
      *q += dq;
      out.residual = CalcResidual(model, *q, drive).norm();
      out.iterations = it + 1;
      out.converged = true;
      return out;
    }
    // Backtracking on the natural monotonicity test (affine invariant, so that forces and
    // moments need no common scale): accept the first step length alpha whose simplified
    // Newton correction K^{-1} R(q + alpha dq), with the same factorization, shrinks to
    // below (1 - alpha/4) |dq|. No acceptable step: this load level fails.
    // A correction already near round-off (|dq| < 1e-8 |q|) is taken whole: the test would
    // only compare noise.
    const double dq_norm = dq.norm();
    double alpha = 1.0;
    bool accepted = dq_norm <= 1e-8 * q->norm();
    Eigen::VectorXd trial = *q + dq;
    r_known.resize(0);
    for (int k = 0; k < 12 && !accepted; ++k, alpha *= 0.5) {
      trial = *q + alpha * dq;
      r_known = CalcResidual(model, trial, drive);
      if (!r_known.allFinite()) continue;
      accepted = lu.Solve(r_known).norm() < dq_norm;
    }
    if (!accepted) return out;
    *q = trial;
    out.iterations = it + 1;
  }
  return out;
}

// Simplified Newton with the given tangent K0 (one factorization): q <- q - K0^{-1} R(q)
// while each correction is at most half the last (a tangent far from the solution's, or a
// start too far from it, fails that at once); the same convergence tests as Newton's.
// Returns whether it converged; q is changed only then.
NewtonOutcome SimplifiedNewton(const Model& model, double omega, const EquilibriumOptions& opt,
                               Eigen::VectorXd* q) {
  NewtonOutcome out;
  BorderedBandLU lu;
  if (!lu.Factorize(*opt.tangent, model.hinge_count())) return out;
  const BladeDrive drive = SteadyDrive(model, omega, 1.0, opt.blade);
  const RoundOff floor = RoundOffFloors(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q->size());
  Eigen::VectorXd trial = *q;
  double last = std::numeric_limits<double>::infinity();
  for (int it = 0; it < std::min(opt.max_iterations, 12); ++it) {
    const Linearization ev = EvaluateBlade(model, trial, zero, zero, drive, Jacobians::none);
    const double r = ev.residual.norm();
    const double scale = ev.f_internal.norm() + (ev.residual - ev.f_internal).norm();
    if (!std::isfinite(r)) return out;
    out.residual = r;
    out.iterations = it;
    const bool small = r <= std::max(opt.tolerance * scale, floor.force);
    const Eigen::VectorXd dq = small ? zero : lu.Solve(-ev.residual);
    const bool still = dq.lpNorm<Eigen::Infinity>() <= 1e-10 * trial.lpNorm<Eigen::Infinity>() +
                                                          floor.length &&
                       r <= std::max(1e-6 * scale, floor.force);
    if (small || still) {
      *q = trial;
      out.converged = true;
      return out;
    }
    const double d = dq.norm();
    if (!dq.allFinite() || d > 0.5 * last) return out;
    last = d;
    trial += dq;
  }
  return out;
}

// Where Newton starts without a given state: the blade undeformed, each hinge at the angle
// that the load gives the rigid blade. A hinge without spring whose load moment is
// stationary at beta = 0 has a singular tangent there: a free flap hinge at rest under
// gravity, whose horizontal blade has the moment M_g cos(beta), dM/dbeta = 0. Newton's first
// step (regularized, see Newton) is then unbounded and lands anywhere, e.g. on a blade folded
// onto itself. So, hinge by hinge in chain order (the others held), the hinge row R_j of the
// residual, the derivative dV/dbeta of the potential energy (strain, springs, gravity,
// centrifugal: eq. (1) at rest in the rotating frame), is sampled at 5 degree steps over
// (-180, 180]; the angle is set to the zero where R_j rises through zero (a minimum of V)
// with the least V (trapezoidal rule; of tied minima, the one nearest zero), interpolated
// between the samples. A hinge whose row stays at round-off over the turn (a lag hinge at
// rest under gravity along the shaft) is neutral and keeps its angle. Under the
// continuation's load factor gravity and omega^2 scale together, so the rigid blade's angles
// are those of every load level.
Eigen::VectorXd RigidBladeStart(const Model& model, double omega, int blade) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.free_dofs());
  const BladeDrive drive = SteadyDrive(model, omega, 1.0, blade);
  constexpr int kSamples = 72;
  const double step = 2 * std::numbers::pi / kSamples;
  for (int j = 0; j < model.hinge_count(); ++j) {
    const int i = model.HingeIndex(j);
    std::vector<double> beta(kSamples + 1), moment(kSamples + 1);
    double moment_max = 0, scale = 0;
    for (int k = 0; k <= kSamples; ++k) {
      beta[k] = -std::numbers::pi + k * step;
      q(i) = beta[k];
      const Eigen::VectorXd r = CalcResidual(model, q, drive);
      moment[k] = r(i);
      moment_max = std::max(moment_max, std::abs(r(i)));
      scale = std::max(scale, r.norm());
    }
    // A neutral hinge, or one whose moment never rises through zero, stays at 0.
    struct Minimum {
      double beta, V;
    };
    std::vector<Minimum> minima;
    double V = 0, V_low = 0, V_high = 0;
    for (int k = 0; k < kSamples && moment_max > 1e-9 * scale; ++k) {
      if (moment[k] < 0 && moment[k + 1] >= 0) {
        const double t = moment[k] / (moment[k] - moment[k + 1]);  // R linear in between
        minima.push_back({beta[k] + t * step, V + 0.5 * moment[k] * t * step});
      }
      V += 0.5 * step * (moment[k] + moment[k + 1]);
      V_low = std::min(V_low, V);
      V_high = std::max(V_high, V);
    }
    // Minima whose energies agree to 1% of V's range over the turn (more than the rule's
    // error; two minima of a pitch link's spring both have V = 0) are ties, and a tie goes
    // to the angle nearest zero, where the case's geometry was drawn.
    double V_best = std::numeric_limits<double>::infinity(), best = 0;
    for (const Minimum& m : minima) V_best = std::min(V_best, m.V);
    double nearest = std::numeric_limits<double>::infinity();
    for (const Minimum& m : minima) {
      if (m.V <= V_best + 0.01 * (V_high - V_low) && std::abs(m.beta) < nearest) {
        nearest = std::abs(m.beta);
        best = m.beta;
      }
    }
    q(i) = best;
  }
  return q;
}

// Newton from the start (else the rigid blade's), continuation from the rigid blade where
// that fails.
EquilibriumResult Solve(const Model& model, double omega, const EquilibriumOptions& options,
                        const Eigen::VectorXd* start) {
  EquilibriumResult res;
  res.omega = omega;
  const int n = model.free_dofs();
  const bool started = start && start->size() == n;
  Eigen::VectorXd q = started ? *start : RigidBladeStart(model, omega, options.blade);
  if (options.tangent && options.tangent->rows() == n) {
    const NewtonOutcome s = SimplifiedNewton(model, omega, options, &q);
    if (s.converged) {
      res.q = q;
      res.residual = s.residual;
      res.iterations = s.iterations;
      res.converged = true;
      return res;
    }
  }
  NewtonOutcome o = Newton(model, omega, 1.0, options, &q);
  res.iterations = o.iterations;
  if (!o.converged) {
    // Continuation in the load factor lambda from the unloaded blade, its hinges where the
    // rigid blade's are under the load (a sweep's failed start gets what a cold start would).
    q = RigidBladeStart(model, omega, options.blade);
    double lambda = 0.0, step = 0.25;
    int steps = 0;
    Eigen::VectorXd q_ok = q;
    while (lambda < 1.0 && steps < options.max_steps) {
      const double next = std::min(1.0, lambda + step);
      Eigen::VectorXd trial = q_ok;
      o = Newton(model, omega, next, options, &trial);
      res.iterations += o.iterations;
      ++steps;
      if (o.converged) {
        lambda = next;
        q_ok = trial;
        step *= 1.5;
      } else {
        step *= 0.5;
        if (step < 1e-4) break;
      }
    }
    q = q_ok;
    if (lambda < 1.0) {
      res.q = q;
      res.residual = o.residual;
      res.message = fmt::format(
          "equilibrium did not converge: continuation stopped at {:.4g} of the load "
          "(omega^2, gravity, external loads), residual {:.3e} after {} Newton iterations{}",
          lambda, o.residual, res.iterations,
          o.nonfinite.empty() ? "" : "; a non-finite value (NaN or inf) appeared at " + o.nonfinite);
      return res;
    }
  }
  res.q = q;
  res.residual = o.residual;
  res.converged = true;
  return res;
}

}  // namespace

std::string CheckBeamValidity(const Model& model, const Eigen::VectorXd& q) {
  const Eigen::VectorXd full = ExpandToFull(model, q);
  for (int e = 0; e < model.element_count(); ++e) {
    const BeamElement& el = model.elements[e];
    const ElementStrainState st =
        StrainState(el, full.segment<kElementDofs>(Model::ElementOffset(e)));
    const std::string where =
        fmt::format("element {} (s = {:.4g} to {:.4g} m)", e + 1, el.s0, el.s1);
    if (!(st.chord_along_axis > 0)) {
      return fmt::format(
          "{} has turned over: its deformed chord along the undeformed axis is {:.3g} of its "
          "length (the floating frame takes the elastic rotations as small)",
          where, st.chord_along_axis);
    }
    if (!(std::abs(st.axial_strain) <= kAxialStrainLimit)) {
      return fmt::format("{} has the axial strain {:.3e}, beyond the {:g} of the beam model's "
                         "small strains",
                         where, st.axial_strain, kAxialStrainLimit);
    }
  }
  return {};
}

EquilibriumResult SolveEquilibrium(const Model& model, double omega,
                                   const EquilibriumOptions& options,
                                   const Eigen::VectorXd* start) {
  EquilibriumResult res = Solve(model, omega, options, start);
  if (res.converged) {
    const std::string invalid = CheckBeamValidity(model, res.q);
    if (!invalid.empty()) {
      res.converged = false;
      res.message = fmt::format(
          "equilibrium rejected: Newton converged (residual {:.3e}) to a state outside the "
          "model's validity: {}",
          res.residual, invalid);
    }
  }
  return res;
}

Eigen::VectorXd ExtrapolateInOmegaSquared(
    const std::vector<std::pair<double, Eigen::VectorXd>>& past, double omega) {
  if (past.empty()) return {};
  const size_t m = past.size();
  std::vector<double> w(m);
  for (size_t i = 0; i < m; ++i) w[i] = past[i].first * past[i].first;
  for (size_t i = 0; i < m; ++i)
    for (size_t j = i + 1; j < m; ++j)
      if (w[i] == w[j]) return past.back().second;
  Eigen::VectorXd start = Eigen::VectorXd::Zero(past.back().second.size());
  for (size_t i = 0; i < m; ++i) {
    double c = 1;
    for (size_t j = 0; j < m; ++j)
      if (j != i) c *= (omega * omega - w[j]) / (w[i] - w[j]);
    start += c * past[i].second;
  }
  return start;
}

std::vector<EquilibriumResult> SolveRotorEquilibrium(const Model& model, double omega,
                                                     const EquilibriumOptions& options) {
  std::vector<EquilibriumResult> out;
  for (int b = 0; b < model.blade_count(); ++b) {
    EquilibriumOptions o = options;
    o.blade = b;
    // each blade from the previous one's equilibrium, if it has the same model
    const bool same = b > 0 && &model.BladeModel(b) == &model.BladeModel(b - 1);
    out.push_back(SolveEquilibrium(model.BladeModel(b), omega, o, same ? &out.back().q : nullptr));
    if (!out.back().converged) {
      if (model.blade_count() > 1) out.back().message += " (blade " + std::to_string(b + 1) + ")";
      break;
    }
  }
  return out;
}

}  // namespace rotorbeam
