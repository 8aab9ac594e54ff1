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

// One blade's state: z, z', z'' and the algorithmic acceleration a.
struct BladeState {
  Eigen::VectorXd z, zd, zdd, a;
  RootLoads root_loads;
};

BladeDrive DriveAt(const Model& model, int blade, double t) {
  const HubRotation h = HubRotationAt(model.rotor, t);
  BladeDrive d;
  d.omega = h.omega;
  d.omega_dot = h.omega_dot;
  d.azimuth = h.psi + BladeAzimuth(model, blade);
  d.time = t;
  return d;
}

// The iteration matrix of one blade, factorized, and the step size it was made for.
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

  // Advances one blade from t to t + h; false when Newton fails.
  bool Step(int blade, double t, double h, BladeState* s, Iteration* it, SimulationResult* res) {
    const double c = (1 - p_.alpha_f) / (1 - p_.alpha_m);
    const double beta_p = h * h * p_.beta * c, gamma_p = h * p_.gamma * c;
    const BladeDrive drive = DriveAt(model_, blade, t + h);
    // z and z' as functions of the unknown x = z''_{n+1}.
    const Eigen::VectorXd a_base = (p_.alpha_f * s->zdd - p_.alpha_m * s->a) / (1 - p_.alpha_m);
    const Eigen::VectorXd z_base = s->z + h * s->zd + h * h * (0.5 - p_.beta) * s->a +
                                   h * h * p_.beta * a_base;
    const Eigen::VectorXd zd_base = s->zd + h * (1 - p_.gamma) * s->a + h * p_.gamma * a_base;
    Eigen::VectorXd x = s->zdd;
    bool fresh = false;
    double previous = 0;
    for (int k = 0; k < opt_.max_iterations; ++k) {
      const Eigen::VectorXd z = z_base + beta_p * x, zd = zd_base + gamma_p * x;
      const bool refresh = !it->valid || it->h != h || (k >= 6 && !fresh);
      const Linearization lin =
          EvaluateBlade(model_, z, zd, x, drive, refresh ? Jacobians::all : Jacobians::none);
      ++res->iterations;
      if (!lin.residual.allFinite()) {
        nonfinite_ = fmt::format("a non-finite value (NaN or inf) in the equations at {}",
                                 FirstNonFinite(model_, lin.residual));
        return false;
      }
      if (refresh) {
        const SparseMatrix S = lin.M + gamma_p * lin.D + beta_p * lin.K;
        it->lu.compute(S);
        if (it->lu.info() != Eigen::Success) return false;
        it->h = h;
        it->valid = fresh = true;
        ++res->factorizations;
      }
      const Eigen::VectorXd dx = it->lu.solve(-lin.residual);
      if (!dx.allFinite()) {
        nonfinite_ = fmt::format("a non-finite Newton correction at {} (singular iteration matrix?)",
                                 FirstNonFinite(model_, dx));
        return false;
      }
      x += dx;
      const double dz = beta_p * dx.lpNorm<Eigen::Infinity>();
      // Converged when the error left is below 1e-8 of the step's change of z: a relative
      // test, since the simplified Newton's error has one sign from step to step and would
      // otherwise accumulate (in the energy, for instance) over long runs.
      const double tol =
          std::max(1e-8 * (z_base + beta_p * x - s->z).lpNorm<Eigen::Infinity>(), floor_);
      s->root_loads = lin.root_loads;
      // Linear convergence at the rate rho leaves an error of about dz rho / (1 - rho).
      const double rho = k > 0 && previous > 0 ? dz / previous : 1.0;
      if (dz <= tol || (rho < 0.5 && dz * rho / (1 - rho) <= tol)) {
        s->z = z_base + beta_p * x;
        s->zd = zd_base + gamma_p * x;
        s->a = a_base + c * x;
        s->zdd = x;
        return true;
      }
      // Slow contraction: an old matrix is refreshed; with a fresh one, divergence fails.
      if (k > 0 && rho > 0.5) {
        if (fresh && rho > 1) return false;
        if (!fresh) it->valid = false;
      }
      previous = dz;
    }
    return false;
  }

  /// Where the last failed step met NaN or inf (empty if it did not).
  const std::string& nonfinite() const { return nonfinite_; }

  // Advances by h, halving where Newton fails.
  bool Advance(int blade, double t, double h, int depth, BladeState* s, Iteration* it,
               SimulationResult* res) {
    const BladeState saved = *s;
    ++res->steps;
    if (Step(blade, t, h, s, it, res)) return true;
    *s = saved;
    it->valid = false;
    if (depth >= opt_.max_halvings) return false;
    return Advance(blade, t, 0.5 * h, depth + 1, s, it, res) &&
           Advance(blade, t + 0.5 * h, 0.5 * h, depth + 1, s, it, res);
  }

 private:
  const Model& model_;
  const SimulationOptions& opt_;
  AlphaParameters p_;
  double floor_;
  std::string nonfinite_;  // set when a step met NaN or inf, and where
};

BladeSample Sample(const Model& model, int blade, double t, const BladeState& s) {
  BladeSample b;
  b.hinges = s.z.tail(model.hinge_count());
  b.tip_displacement = TipDisplacement(model, s.z);
  b.tip_elastic_twist = TipElasticTwist(model, s.z);
  b.energy = CalcBladeEnergy(model, s.z, s.zd, DriveAt(model, blade, t));
  b.root_loads = s.root_loads;
  return b;
}

}  // namespace

SimulationResult Simulate(const Model& model, const SimulationOptions& opt,
                          const std::function<void(const SimulationSample&)>& sink,
                          const std::function<bool()>& keep_going) {
  SimulationResult res;
  const int nb = model.blade_count(), n = model.free_dofs();
  std::vector<BladeState> states(nb);
  std::vector<Iteration> iterations(nb);
  const double omega0 = HubRotationAt(model.rotor, 0.0).omega;
  for (int b = 0; b < nb; ++b) {
    BladeState& s = states[b];
    s.z = Eigen::VectorXd::Zero(n);
    s.zd = Eigen::VectorXd::Zero(n);
    if (opt.from_equilibrium) {
      EquilibriumOptions eo = opt.equilibrium;
      eo.blade = b;
      const EquilibriumResult eq = SolveEquilibrium(model, omega0, eo);
      if (!eq.converged) {
        res.message = "simulate: no equilibrium to start from: " + eq.message;
        return res;
      }
      s.z = eq.q;
    }
    // The initial accelerations: R is linear in z'', M z''_0 = -R(z_0, z'_0, 0).
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const Linearization lin =
        EvaluateBlade(model, s.z, s.zd, zero, DriveAt(model, b, 0.0), Jacobians::all);
    Eigen::SparseLU<SparseMatrix> lu(lin.M);
    if (lu.info() != Eigen::Success) {
      res.message = "simulate: the mass matrix is singular";
      return res;
    }
    s.zdd = lu.solve(-lin.residual);
    s.a = s.zdd;
    s.root_loads = lin.root_loads;
  }
  const auto emit = [&](double t) {
    SimulationSample out;
    out.t = t;
    const HubRotation hub = HubRotationAt(model.rotor, t);
    out.psi = hub.psi;
    out.omega = hub.omega;
    for (int b = 0; b < nb; ++b) out.blades.push_back(Sample(model, b, t, states[b]));
    sink(out);
  };
  emit(0.0);
  Integrator integrator(model, opt);
  const long outputs = std::max(1L, std::lround(opt.t_end / opt.dt));
  const double h = opt.dt / opt.substeps;
  for (long i = 0; i < outputs; ++i) {
    for (int k = 0; k < opt.substeps; ++k) {
      const double t = i * opt.dt + k * h;
      for (int b = 0; b < nb; ++b) {
        if (!integrator.Advance(b, t, h, 0, &states[b], &iterations[b], &res)) {
          res.t_reached = t;
          res.message = fmt::format(
              "simulate: Newton's method did not converge at t = {:.6g} s{} even with the step "
              "halved {} times{}",
              t, nb > 1 ? fmt::format(" (blade {})", b + 1) : "", opt.max_halvings,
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
