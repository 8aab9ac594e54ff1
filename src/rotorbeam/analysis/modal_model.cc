#include "rotorbeam/analysis/modal_model.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "rotorbeam/analysis/blade_energy.h"
#include "rotorbeam/analysis/lowest_modes.h"
#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/mbs/time_functions.h"

namespace rotorbeam {
namespace {

// The generalized-alpha parameters of Simulate (simulation.cc; Chung and Hulbert 1993).
struct AlphaParameters {
  double alpha_m, alpha_f, gamma, beta;
  explicit AlphaParameters(double rho)
      : alpha_m((2 * rho - 1) / (rho + 1)),
        alpha_f(rho / (rho + 1)),
        gamma(0.5 + alpha_f - alpha_m),
        beta(0.25 * (gamma + 0.5) * (gamma + 0.5)) {}
};

Eigen::MatrixXd Symmetric(const Eigen::MatrixXd& A) { return 0.5 * (A + A.transpose()); }

// Phi^T A Phi.
Eigen::MatrixXd Project(const SparseMatrix& A, const Eigen::MatrixXd& Phi) {
  return Phi.transpose() * (A * Phi);
}

// The root force and moment and the drive torque of an evaluation.
constexpr int kRootRows = 7;
Eigen::VectorXd RootVector(const Linearization& l) {
  Eigen::VectorXd y(kRootRows);
  y << l.root_loads.force, l.root_loads.moment, l.drive_torque;
  return y;
}

// The blade's reduced model about its equilibrium z_eq at omega (modal_model.h, eq. 2).
ModalBlade BuildBlade(const Model& model, int blade, const Eigen::VectorXd& z_eq, double omega,
                      int N, std::string* message) {
  const int n = model.free_dofs(), nf = model.flexible_dofs(), nh = model.hinge_count();
  const int nl = static_cast<int>(model.loads.size());
  const BladeDrive drive = SteadyDrive(model, omega, 1.0, blade);
  const Linearization full = Linearize(model, z_eq, drive);
  const ModalBasis basis = LowestModes(full.K, full.M, N);
  if (!basis.message.empty()) {
    *message = "modal model: " + basis.message;
    return {};
  }
  ModalBlade mb;
  mb.z_eq = z_eq;
  mb.Phi = basis.Phi;
  const Eigen::MatrixXd& Phi = mb.Phi;
  mb.frequency_hz = basis.lambda.cwiseMax(0.0).cwiseSqrt() / (2 * std::numbers::pi);
  mb.M = Project(full.M, Phi);
  mb.D = Project(full.D, Phi);
  mb.K = Project(full.K, Phi);

  // R at z_eq split into its parts (eq. 2): without gravity and loads; per unit hub component
  // of gravity (at azimuth 0, where g_H = g_inertial); per load at time factor 1.
  Model base = model;
  base.rotor.gravity.setZero();
  base.loads.clear();
  const Linearization lb = Linearize(base, z_eq, drive, true);
  mb.f0 = -Phi.transpose() * lb.residual;
  mb.root_0 = RootVector(lb);
  mb.G = Eigen::MatrixXd::Zero(N, 3);
  mb.Root_g = Eigen::MatrixXd::Zero(kRootRows, 3);
  const Eigen::Vector3d& g = model.rotor.gravity;
  const bool in_plane = g.head<2>().squaredNorm() > 0;  // g_H,x and g_H,y turn with psi
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < 3; ++k) {
    mb.gravity[k] = {0.0, Eigen::VectorXd::Zero(N), Eigen::MatrixXd::Zero(N, N)};
    if (k < 2 ? !in_plane : g(2) == 0.0) continue;
    Model mk = base;
    mk.rotor.gravity = Eigen::Vector3d::Unit(k);
    BladeDrive dk = drive;
    dk.azimuth = 0;
    const Linearization lk = Linearize(mk, z_eq, dk, true);
    const Eigen::VectorXd dV = Phi.transpose() * (lk.residual - lb.residual);
    mb.G.col(k) = -dV;
    mb.Root_g.col(k) = RootVector(lk) - mb.root_0;
    mb.gravity[k] = {CalcBladeEnergy(mk, z_eq, zero, dk).gravity, dV,
                     Symmetric(Project(lk.K - lb.K, Phi))};
  }
  mb.L.resize(N, nl);
  mb.Root_c.resize(kRootRows, nl);
  for (int i = 0; i < nl; ++i) {
    Model mi = base;
    mi.loads = {model.loads[i]};
    mi.loads.front().time = TimeFunction{};  // factor 1
    const Linearization li = EvaluateBlade(mi, z_eq, zero, zero, drive, Jacobians::none);
    mb.L.col(i) = -Phi.transpose() * (li.residual - lb.residual);
    mb.Root_c.col(i) = RootVector(li) - mb.root_0;
  }

  // Root loads of the full model: central differences in z, z' and z'' along each mode, the
  // step making the mode's largest DOF 1e-5 of the blade length (truncation O(1e-10)
  // relative; exact in z', where the loads are quadratic, and in z'', where they are linear).
  mb.Root_z.resize(kRootRows, N);
  mb.Root_v.resize(kRootRows, N);
  mb.Root_a.resize(kRootRows, N);
  const auto root = [&](const Eigen::VectorXd& z, const Eigen::VectorXd& zd,
                        const Eigen::VectorXd& zdd) {
    return RootVector(EvaluateBlade(model, z, zd, zdd, drive, Jacobians::none));
  };
  std::vector<double> step(N);
  for (int j = 0; j < N; ++j) {
    step[j] = 1e-5 * std::max(model.axis_length, 1.0) / Phi.col(j).lpNorm<Eigen::Infinity>();
    const Eigen::VectorXd d = step[j] * Phi.col(j);
    mb.Root_z.col(j) = (root(z_eq + d, zero, zero) - root(z_eq - d, zero, zero)) / (2 * step[j]);
    mb.Root_v.col(j) = (root(z_eq, d, zero) - root(z_eq, -d, zero)) / (2 * step[j]);
    mb.Root_a.col(j) = (root(z_eq, zero, d) - root(z_eq, zero, -d)) / (2 * step[j]);
  }

  // Energies (modal_model.h): the springs' force s and stiffness on the hinge rows.
  Eigen::VectorXd s = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Triplet<double>> tk;
  for (int j = 0; j < nh; ++j) {
    const ChainHinge& h = model.chain.hinges[j];
    s(nf + j) = h.stiffness * (z_eq(nf + j) - h.neutral);
    tk.emplace_back(nf + j, nf + j, h.stiffness);
  }
  SparseMatrix K_springs(n, n);
  K_springs.setFromTriplets(tk.begin(), tk.end());
  const BladeEnergy e0 = CalcBladeEnergy(base, z_eq, zero, drive);
  mb.strain = {e0.strain, Phi.transpose() * full.f_internal,
               Symmetric(Project(full.K_elastic, Phi))};
  // Q_c = dT0/dz: R = f_int + s - Q_c without gravity and loads (z' = z'' = 0).
  mb.transport = {e0.transport, Phi.transpose() * (full.f_internal + s - lb.residual),
                  Symmetric(Project(full.K_elastic + K_springs - lb.K, Phi))};
  // T1(z, z') = T - T2 - T0, linear in z': p_j = T1(z_eq, phi_j), P_jk = dp_j/dq_k.
  const auto cross = [&](const Eigen::VectorXd& z, const Eigen::VectorXd& zd) {
    const BladeEnergy e = CalcBladeEnergy(base, z, zd, drive);
    return e.kinetic - e.kinetic_relative - e.transport;
  };
  mb.cross_p.resize(N);
  mb.cross_P.resize(N, N);
  for (int j = 0; j < N; ++j) mb.cross_p(j) = cross(z_eq, Phi.col(j));
  for (int k = 0; k < N; ++k) {
    const Eigen::VectorXd plus = z_eq + step[k] * Phi.col(k), minus = z_eq - step[k] * Phi.col(k);
    for (int j = 0; j < N; ++j)
      mb.cross_P(j, k) = (cross(plus, Phi.col(j)) - cross(minus, Phi.col(j))) / (2 * step[k]);
  }

  // Tip and hinges: linear in z.
  // (fixed-size blocks: comma initializers draw a false -Warray-bounds from GCC 12 with AVX)
  mb.tip_0.resize(4);
  mb.tip_0.head<3>() = TipDisplacement(model, z_eq);
  mb.tip_0(3) = TipElasticTwist(model, z_eq);
  mb.Tip.resize(4, N);
  for (int j = 0; j < N; ++j) {
    mb.Tip.col(j).head<3>() = TipDisplacement(model, Phi.col(j));
    mb.Tip(3, j) = TipElasticTwist(model, Phi.col(j));
  }
  mb.hinges_0 = z_eq.tail(nh);
  mb.Hinges = Phi.bottomRows(nh);
  return mb;
}

// One blade's state: q, q', q'' and the algorithmic acceleration a, with buffers.
struct ModalState {
  Eigen::VectorXd q, v, acc, a;
  Eigen::VectorXd factors;  // the blade's load factors at the step's time
  double drive_torque = 0, drive_work = 0;  // [N m, J]
  Eigen::MatrixXd S_inv;  // (M_q + gamma' D_q + beta' K_q)^-1
  Eigen::VectorXd a_base, q_base, v_base, rhs;
};

Eigen::Vector3d GravityHub(const Model& model, int blade, double t) {
  const double psi = HubRotationAt(model.rotor, t).psi + BladeAzimuth(model, blade);
  const Eigen::Vector3d& g = model.rotor.gravity;
  const double c = std::cos(psi), s = std::sin(psi);
  return {c * g(0) + s * g(1), -s * g(0) + c * g(1), g(2)};  // R_z(psi)^T g_inertial
}

// The root force, moment and drive torque (RootVector's rows) of the state (q, q', q''),
// hub gravity g and load factors c, from their expansion about the equilibrium.
Eigen::Matrix<double, kRootRows, 1> RootExpansion(const ModalBlade& mb, const Eigen::VectorXd& q,
                                                  const Eigen::VectorXd& v,
                                                  const Eigen::VectorXd& a,
                                                  const Eigen::Vector3d& g,
                                                  const Eigen::VectorXd& c) {
  return mb.root_0 + mb.Root_z * q + mb.Root_v * v + mb.Root_a * a + mb.Root_g * g +
         mb.Root_c * c;
}

double DriveTorque(const ModalBlade& mb, const ModalState& s, const Eigen::Vector3d& g) {
  return RootExpansion(mb, s.q, s.v, s.acc, g, s.factors)(kRootRows - 1);
}

void LoadFactors(const Model& model, double t, Eigen::VectorXd* c) {
  for (Eigen::Index i = 0; i < c->size(); ++i) (*c)(i) = TimeFactor(model.loads[i].time, t);
}

}  // namespace

void CheckModalRequest(const Case& c, const Model& model, bool from_equilibrium, int modes) {
  if (!c.support.empty()) {
    throw InputError(c.source, "hub.support",
                     "--model modal reduces each blade on a fixed hub; a rotor on a hub "
                     "support needs --model full");
  }
  if (c.rotor.omega_profile.type != OmegaProfile::Type::constant) {
    throw InputError(c.source, "rotor.omega_profile",
                     "--model modal is linear about the equilibrium at one constant speed; "
                     "a varying speed (spin-up) needs --model full");
  }
  if (!from_equilibrium) {
    throw InputError("command line", "--from",
                     "--model modal starts from the equilibrium it is linearized about; "
                     "--from undeformed needs --model full");
  }
  if (modes > model.free_dofs()) {
    throw InputError("command line", "--modal-modes",
                     fmt::format("at most {} (the generalized coordinates of a blade), got {}",
                                 model.free_dofs(), modes));
  }
}

ModalModel BuildModalModel(const Model& model, const ModalOptions& options) {
  if (model.rotor.omega_profile.type != OmegaProfile::Type::constant) {
    throw std::invalid_argument(
        "modal model: linearized at a constant speed; rotor.omega_profile varies it");
  }
  if (model.support_count() > 0) {
    throw std::invalid_argument("modal model: of blades on a fixed hub; the case has a support");
  }
  if (options.modes < 1 || options.modes > model.free_dofs()) {
    throw std::invalid_argument(fmt::format(
        "modal model: {} modes; a blade has 1 ... {}", options.modes, model.free_dofs()));
  }
  ModalModel out;
  out.omega = HubRotationAt(model.rotor, 0.0).omega;
  out.modes = options.modes;
  // Where gravity has no component in the rotor plane, blades of one model are identical.
  const bool in_plane = model.rotor.gravity.head<2>().squaredNorm() > 0;
  for (int b = 0; b < model.blade_count(); ++b) {
    const Model& blade = model.BladeModel(b);
    if (!in_plane && b > 0 && &blade == &model.BladeModel(0)) {
      out.blades.push_back(out.blades.front());
      continue;
    }
    EquilibriumOptions eo = options.equilibrium;
    eo.blade = b;
    const EquilibriumResult eq = SolveEquilibrium(blade, out.omega, eo);
    out.equilibrium_iterations += eq.iterations;
    if (!eq.converged) {
      out.message = "modal model: no equilibrium to linearize about: " + eq.message;
      return out;
    }
    std::string message;
    out.blades.push_back(BuildBlade(blade, b, eq.q, out.omega, options.modes, &message));
    if (!message.empty()) {
      out.message = message;
      return out;
    }
  }
  out.ok = true;
  return out;
}

BladeSample CalcModalSample(const Model& model, const ModalBlade& mb, int blade, double t,
                            const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                            const Eigen::VectorXd& a) {
  const Eigen::Vector3d g = GravityHub(model, blade, t);
  Eigen::VectorXd c(model.loads.size());
  LoadFactors(model, t, &c);
  BladeSample out;
  const Eigen::Vector4d tip = mb.tip_0 + mb.Tip * q;
  out.tip_displacement = tip.head<3>();
  out.tip_elastic_twist = tip(3);
  out.hinges = mb.hinges_0 + mb.Hinges * q;
  const Eigen::Matrix<double, kRootRows, 1> y = RootExpansion(mb, q, v, a, g, c);
  out.root_loads.force = y.head<3>();
  out.root_loads.moment = y.segment<3>(3);
  out.drive_torque = y(6);
  BladeEnergy& e = out.energy;
  e.strain = mb.strain(q);
  for (int j = 0; j < model.hinge_count(); ++j) {
    const ChainHinge& h = model.chain.hinges[j];
    e.springs += 0.5 * h.stiffness * (out.hinges(j) - h.neutral) * (out.hinges(j) - h.neutral);
  }
  for (int k = 0; k < 3; ++k) e.gravity += g(k) * mb.gravity[k](q);
  e.transport = mb.transport(q);
  e.kinetic_relative = 0.5 * v.dot(mb.M * v);
  e.kinetic = e.kinetic_relative + e.transport + v.dot(mb.cross_p + mb.cross_P * q);
  return out;
}

SimulationResult SimulateModal(const Model& model, const ModalModel& modal,
                               const SimulationOptions& opt,
                               const std::function<void(const SimulationSample&)>& sink,
                               const std::function<bool()>& keep_going) {
  if (!opt.from_equilibrium) {
    throw std::invalid_argument("modal model: starts from the equilibrium it is linearized about");
  }
  SimulationResult res;
  res.model = "modal";
  const int nb = model.blade_count(), N = modal.modes;
  const AlphaParameters p(opt.rho_inf);
  const double h = opt.dt / opt.substeps;
  const double c = (1 - p.alpha_f) / (1 - p.alpha_m);
  const double beta_p = h * h * p.beta * c, gamma_p = h * p.gamma * c;
  std::vector<ModalState> states(nb);
  for (int b = 0; b < nb; ++b) {
    const ModalBlade& mb = modal.blades[b];
    ModalState& s = states[b];
    s.factors.resize(model.BladeModel(b).loads.size());
    LoadFactors(model.BladeModel(b), 0.0, &s.factors);
    s.q = s.v = Eigen::VectorXd::Zero(N);
    // M_q q''_0 = f(0): zero at the equilibrium but for its residual.
    s.acc = mb.M.ldlt().solve(mb.f0 + mb.G * GravityHub(model, b, 0.0) + mb.L * s.factors);
    s.a = s.acc;
    s.S_inv = (mb.M + gamma_p * mb.D + beta_p * mb.K).partialPivLu().inverse();
    s.a_base = s.q_base = s.v_base = s.rhs = Eigen::VectorXd::Zero(N);
    s.drive_torque = DriveTorque(mb, s, GravityHub(model, b, 0.0));
    ++res.factorizations;
  }
  const auto emit = [&](double t) {
    SimulationSample out;
    out.t = t;
    const HubRotation hub = HubRotationAt(model.rotor, t);
    out.psi = hub.psi;
    out.omega = hub.omega;
    for (int b = 0; b < nb; ++b) {
      const ModalState& s = states[b];
      out.blades.push_back(
          CalcModalSample(model.BladeModel(b), modal.blades[b], b, t, s.q, s.v, s.acc));
      out.blades.back().drive_work = s.drive_work;
    }
    sink(out);
  };
  emit(0.0);
  const long outputs = std::max(1L, std::lround(opt.t_end / opt.dt));
  for (long i = 0; i < outputs; ++i) {
    for (int k = 0; k < opt.substeps; ++k) {
      const double t1 = i * opt.dt + (k + 1) * h;
      for (int b = 0; b < nb; ++b) {
        const ModalBlade& mb = modal.blades[b];
        ModalState& s = states[b];
        LoadFactors(model.BladeModel(b), t1, &s.factors);
        // The step of Simulate on the linear eq. (2): one solve for x = q''_{n+1}.
        s.a_base = (p.alpha_f * s.acc - p.alpha_m * s.a) / (1 - p.alpha_m);
        s.q_base = s.q + h * s.v + (h * h * (0.5 - p.beta)) * s.a + (h * h * p.beta) * s.a_base;
        s.v_base = s.v + (h * (1 - p.gamma)) * s.a + (h * p.gamma) * s.a_base;
        s.rhs = mb.f0;
        const Eigen::Vector3d g = GravityHub(model, b, t1);
        s.rhs.noalias() += mb.G * g;
        s.rhs.noalias() += mb.L * s.factors;
        s.rhs.noalias() -= mb.D * s.v_base;
        s.rhs.noalias() -= mb.K * s.q_base;
        s.acc.noalias() = s.S_inv * s.rhs;
        s.q = s.q_base + beta_p * s.acc;
        s.v = s.v_base + gamma_p * s.acc;
        s.a = s.a_base + c * s.acc;
        // The drive's work by the trapezoidal rule, at the constant speed omega.
        const double torque = DriveTorque(mb, s, g);
        s.drive_work += 0.5 * h * modal.omega * (s.drive_torque + torque);
        s.drive_torque = torque;
      }
      res.steps += nb;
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
