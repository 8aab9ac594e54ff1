#include "rotorbeam/analysis/simulation.h"

#include <Eigen/SparseLU>
#include <cmath>
#include <fmt/format.h>

#include "rotorbeam/mbs/time_functions.h"

namespace rotorbeam {
namespace {

// Generalized-alpha parameters from the spectral radius rho_inf (Chung and Hulbert 1993):
// second-order accurate, unconditionally stable, dissipation of high frequencies set by rho.
struct AlphaParameters {
  double alpha_m, alpha_f, gamma, beta;
  explicit AlphaParameters(double rho)
      : alpha_m((2 * rho - 1) / (rho + 1)),
        alpha_f(rho / (rho + 1)),
        gamma(0.5 + alpha_f - alpha_m),
        beta(0.25 * (gamma + 0.5) * (gamma + 0.5)) {}
};

// The hub's drive at time t (azimuth: the hub angle).
BladeDrive HubDriveAt(const Model& model, double t) {
  const HubRotation h = HubRotationAt(model.rotor, t);
  BladeDrive d;
  d.omega = h.omega;
  d.omega_dot = h.omega_dot;
  d.azimuth = h.psi;
  d.time = t;
  return d;
}

BladeDrive BladeDriveAt(const Model& model, int blade, double t) {
  BladeDrive d = HubDriveAt(model, t);
  d.azimuth += BladeAzimuth(model, blade);
  return d;
}

// What one integrator advances: one blade on a fixed hub (x = z) or the rotor on its
// support (x = Z). Its equations at (x, x', x'', t), with the iteration matrix's parts when
// asked, and the coordinate a message names.
class System {
 public:
  System(const Model& model, int blade) : model_(model), blade_(blade) {}
  int size() const { return blade_ < 0 ? RotorDofs(model_) : model_.free_dofs(); }
  int blades() const { return blade_ < 0 ? model_.blade_count() : 1; }
  RotorEvaluation Evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                           const Eigen::VectorXd& xdd, double t, Jacobians j) const {
    if (blade_ < 0) return EvaluateRotor(model_, x, xd, xdd, HubDriveAt(model_, t), j);
    Linearization lin = EvaluateBlade(model_, x, xd, xdd, BladeDriveAt(model_, blade_, t), j);
    RotorEvaluation e;
    e.K = std::move(lin.K);
    e.D = std::move(lin.D);
    e.M = std::move(lin.M);
    e.residual = std::move(lin.residual);
    e.root_loads = {lin.root_loads};
    e.drive_torque = {lin.drive_torque};
    return e;
  }
  std::string Describe(const Eigen::VectorXd& v) const {
    if (blade_ >= 0) return FirstNonFinite(model_, v);
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (!std::isfinite(v(i))) return DescribeRotorDof(model_, static_cast<int>(i));
    return {};
  }

 private:
  const Model& model_;
  int blade_;  // -1: the coupled rotor
};

// A system's state: x, x', x'' and the algorithmic acceleration a; per blade its root loads,
// drive torque and the drive's work so far.
struct State {
  Eigen::VectorXd x, xd, xdd, a;
  std::vector<RootLoads> root_loads;
  std::vector<double> drive_torque, drive_work;
};

// The iteration matrix of one system, factorized, and the step size it was made for.
struct Iteration {
  Eigen::SparseLU<SparseMatrix> lu;
  double h = 0;
  bool valid = false;
};

class Integrator {
 public:
  Integrator(const Model& model, const SimulationOptions& opt)
      : model_(model), opt_(opt), p_(opt.rho_inf) {
    // Round-off floor of the correction of z: 1e-14 of the blade's size (m, rad).
    floor_ = 1e-14 * std::max(model.axis_length, 1.0);
  }

  // Advances one system from t to t + h; false when Newton fails.
  bool Step(const System& sys, double t, double h, State* s, Iteration* it,
            SimulationResult* res) {
    const double c = (1 - p_.alpha_f) / (1 - p_.alpha_m);
    const double beta_p = h * h * p_.beta * c, gamma_p = h * p_.gamma * c;
    // x and x' as functions of the unknown y = x''_{n+1}.
    const Eigen::VectorXd a_base = (p_.alpha_f * s->xdd - p_.alpha_m * s->a) / (1 - p_.alpha_m);
    const Eigen::VectorXd x_base = s->x + h * s->xd + h * h * (0.5 - p_.beta) * s->a +
                                   h * h * p_.beta * a_base;
    const Eigen::VectorXd xd_base = s->xd + h * (1 - p_.gamma) * s->a + h * p_.gamma * a_base;
    Eigen::VectorXd y = s->xdd;
    bool fresh = false;
    double previous = 0;
    for (int k = 0; k < opt_.max_iterations; ++k) {
      const Eigen::VectorXd x = x_base + beta_p * y, xd = xd_base + gamma_p * y;
      const bool refresh = !it->valid || it->h != h || (k >= 6 && !fresh);
      const RotorEvaluation e =
          sys.Evaluate(x, xd, y, t + h, refresh ? Jacobians::all : Jacobians::none);
      ++res->iterations;
      if (!e.residual.allFinite()) {
        nonfinite_ = fmt::format("a non-finite value (NaN or inf) in the equations at {}",
                                 sys.Describe(e.residual));
        return false;
      }
      if (refresh) {
        const SparseMatrix S = e.M + gamma_p * e.D + beta_p * e.K;
        it->lu.compute(S);
        if (it->lu.info() != Eigen::Success) return false;
        it->h = h;
        it->valid = fresh = true;
        ++res->factorizations;
      }
      const Eigen::VectorXd dy = it->lu.solve(-e.residual);
      if (!dy.allFinite()) {
        nonfinite_ = fmt::format("a non-finite Newton correction at {} (singular iteration matrix?)",
                                 sys.Describe(dy));
        return false;
      }
      y += dy;
      const double dx = beta_p * dy.lpNorm<Eigen::Infinity>();
      // Converged when the error left is below 1e-8 of the step's change of x: a relative
      // test, since the simplified Newton's error has one sign from step to step and would
      // otherwise accumulate (in the energy, for instance) over long runs.
      const double tol =
          std::max(1e-8 * (x_base + beta_p * y - s->x).lpNorm<Eigen::Infinity>(), floor_);
      // Linear convergence at the rate rho leaves an error of about dx rho / (1 - rho).
      const double rho = k > 0 && previous > 0 ? dx / previous : 1.0;
      if (dx <= tol || (rho < 0.5 && dx * rho / (1 - rho) <= tol)) {
        s->x = x_base + beta_p * y;
        s->xd = xd_base + gamma_p * y;
        s->a = a_base + c * y;
        s->xdd = y;
        // The drive's work by the trapezoidal rule over the step.
        const double w0 = HubRotationAt(model_.rotor, t).omega,
                     w1 = HubRotationAt(model_.rotor, t + h).omega;
        for (int b = 0; b < sys.blades(); ++b) {
          s->drive_work[b] += 0.5 * h * (w0 * s->drive_torque[b] + w1 * e.drive_torque[b]);
        }
        s->root_loads = e.root_loads;
        s->drive_torque = e.drive_torque;
        return true;
      }
      // Slow contraction: an old matrix is refreshed; with a fresh one, divergence fails.
      if (k > 0 && rho > 0.5) {
        if (fresh && rho > 1) return false;
        if (!fresh) it->valid = false;
      }
      previous = dx;
    }
    return false;
  }

  /// Where the last failed step met NaN or inf (empty if it did not).
  const std::string& nonfinite() const { return nonfinite_; }

  // Advances by h, halving where Newton fails.
  bool Advance(const System& sys, double t, double h, int depth, State* s, Iteration* it,
               SimulationResult* res) {
    const State saved = *s;
    ++res->steps;
    if (Step(sys, t, h, s, it, res)) return true;
    *s = saved;
    it->valid = false;
    if (depth >= opt_.max_halvings) return false;
    return Advance(sys, t, 0.5 * h, depth + 1, s, it, res) &&
           Advance(sys, t + 0.5 * h, 0.5 * h, depth + 1, s, it, res);
  }

 private:
  const Model& model_;
  const SimulationOptions& opt_;
  AlphaParameters p_;
  double floor_;
  std::string nonfinite_;  // set when a step met NaN or inf, and where
};

// Blade b's sample from its (extended) coordinates; k indexes the state's per-blade entries.
BladeSample Sample(const Model& model, int blade, double t, const Eigen::VectorXd& z,
                   const Eigen::VectorXd& zd, const State& s, int k) {
  BladeSample b;
  b.hinges = z.segment(model.flexible_dofs(), model.hinge_count());
  b.tip_displacement = TipDisplacement(model, z);
  b.tip_elastic_twist = TipElasticTwist(model, z);
  b.energy = CalcBladeEnergy(model, z, zd, BladeDriveAt(model, blade, t));
  b.root_loads = s.root_loads[k];
  b.drive_torque = s.drive_torque[k];
  b.drive_work = s.drive_work[k];
  return b;
}

// The system's initial state: at rest in the hub frame, at the equilibrium (the blades' and,
// on a support, the rotor's static state) or undeformed, with the accelerations that the
// equations give there. False (and the message) when there is none.
bool Start(const Model& model, const System& sys, int blade, const SimulationOptions& opt,
           State* s, std::string* message) {
  const int n = sys.size();
  s->x = Eigen::VectorXd::Zero(n);
  s->xd = Eigen::VectorXd::Zero(n);
  if (opt.from_equilibrium && blade >= 0) {  // one blade on a fixed hub
    EquilibriumOptions eo = opt.equilibrium;
    eo.blade = blade;
    const EquilibriumResult eq = SolveEquilibrium(model, HubRotationAt(model.rotor, 0.0).omega, eo);
    if (!eq.converged) {
      *message = "simulate: no equilibrium to start from: " + eq.message;
      return false;
    }
    s->x = eq.q;
  } else if (opt.from_equilibrium) {  // the rotor on its support
    const RotorSteadyState steady = SolveRotorSteadyState(model, HubDriveAt(model, 0.0), opt.equilibrium);
    if (!steady.blades.back().converged) {
      *message = "simulate: no equilibrium to start from: " + steady.blades.back().message;
      return false;
    }
    if (!steady.rotor.converged) {
      *message = "simulate: no static state of the rotor on its support to start from: " +
                 steady.rotor.message;
      return false;
    }
    s->x = steady.rotor.Z;
  }
  // The initial accelerations: R is linear in x'', M x''_0 = -R(x_0, x'_0, 0).
  const RotorEvaluation e =
      sys.Evaluate(s->x, s->xd, Eigen::VectorXd::Zero(n), 0.0, Jacobians::all);
  Eigen::SparseLU<SparseMatrix> lu(e.M);
  if (lu.info() != Eigen::Success) {
    *message = "simulate: the mass matrix is singular";
    return false;
  }
  s->xdd = lu.solve(-e.residual);
  s->a = s->xdd;
  s->root_loads = e.root_loads;
  s->drive_torque = e.drive_torque;
  s->drive_work.assign(sys.blades(), 0.0);
  return true;
}

}  // namespace

SimulationResult Simulate(const Model& model, const SimulationOptions& opt,
                          const std::function<void(const SimulationSample&)>& sink,
                          const std::function<bool()>& keep_going) {
  SimulationResult res;
  const int nb = model.blade_count(), ns = model.support_count();
  const bool coupled = ns > 0;
  // On a fixed hub one system per blade; on a support one for the rotor.
  std::vector<System> systems;
  for (int b = 0; b < (coupled ? 1 : nb); ++b) {
    systems.emplace_back(coupled ? model : model.BladeModel(b), coupled ? -1 : b);
  }
  std::vector<State> states(systems.size());
  std::vector<Iteration> iterations(systems.size());
  for (size_t k = 0; k < systems.size(); ++k) {
    if (!Start(coupled ? model : model.BladeModel(static_cast<int>(k)), systems[k],
               coupled ? -1 : static_cast<int>(k), opt, &states[k], &res.message)) {
      return res;
    }
  }
  const auto emit = [&](double t) {
    SimulationSample out;
    out.t = t;
    const HubRotation hub = HubRotationAt(model.rotor, t);
    out.psi = hub.psi;
    out.omega = hub.omega;
    if (coupled) {
      const State& s = states[0];
      for (int b = 0; b < nb; ++b) {
        out.blades.push_back(Sample(model.BladeModel(b), b, t, BladeCoordinates(model, s.x, b),
                                    BladeCoordinates(model, s.xd, b), s, b));
      }
      out.support = s.x.tail(ns);
      out.support_rate = s.xd.tail(ns);
      out.support_energy = CalcSupportEnergy(model, out.support, out.support_rate);
    } else {
      for (int b = 0; b < nb; ++b)
        out.blades.push_back(
            Sample(model.BladeModel(b), b, t, states[b].x, states[b].xd, states[b], 0));
    }
    sink(out);
  };
  emit(0.0);
  Integrator integrator(model, opt);
  const long outputs = std::max(1L, std::lround(opt.t_end / opt.dt));
  const double h = opt.dt / opt.substeps;
  for (long i = 0; i < outputs; ++i) {
    for (int k = 0; k < opt.substeps; ++k) {
      const double t = i * opt.dt + k * h;
      for (size_t b = 0; b < systems.size(); ++b) {
        if (!integrator.Advance(systems[b], t, h, 0, &states[b], &iterations[b], &res)) {
          res.t_reached = t;
          res.message = fmt::format(
              "simulate: Newton's method did not converge at t = {:.6g} s{} even with the step "
              "halved {} times{}",
              t, !coupled && nb > 1 ? fmt::format(" (blade {})", b + 1) : "", opt.max_halvings,
              integrator.nonfinite().empty() ? "" : "; last: " + integrator.nonfinite());
          return res;
        }
      }
    }
    res.t_reached = (i + 1) * opt.dt;
    emit(res.t_reached);
    if (keep_going && !keep_going()) {
      res.interrupted = true;
      res.message = fmt::format("simulate: interrupted at t = {:.6g} s", res.t_reached);
      return res;
    }
  }
  res.ok = true;
  return res;
}

}  // namespace rotorbeam
