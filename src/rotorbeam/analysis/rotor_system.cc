#include "rotorbeam/analysis/rotor_system.h"

#include <Eigen/SparseLU>
#include <fmt/format.h>

#include "rotorbeam/mbs/input_error.h"

namespace rotorbeam {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// The weight of a support direction's mass along it (none on a rotation's inertia) [N].
double SupportWeight(const Model& model, const SupportAxisSpec& a, double load_factor) {
  if (IsRotation(a.direction)) return 0.0;
  return a.inertia * load_factor * model.rotor.gravity.dot(SupportAxis(a.direction));
}

// Blade b's extended matrix into the rotor's: its own rows and columns at its offset, the
// support's at the support's.
void ScatterBlade(const Model& model, int blade, const SparseMatrix& A, Triplets* t) {
  const int nz = model.BladeModel(blade).free_dofs(), o = BladeOffset(model, blade),
            os = SupportOffset(model);
  const auto index = [&](int i) { return i < nz ? o + i : os + i - nz; };
  for (int col = 0; col < A.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(A, col); it; ++it)
      t->emplace_back(index(static_cast<int>(it.row())), index(static_cast<int>(it.col())),
                      it.value());
}

}  // namespace

int RotorDofs(const Model& model) { return SupportOffset(model) + model.support_count(); }

int BladeOffset(const Model& model, int blade) {
  int o = 0;
  for (int b = 0; b < blade; ++b) o += model.BladeModel(b).free_dofs();
  return o;
}

int SupportOffset(const Model& model) { return BladeOffset(model, model.blade_count()); }

Eigen::VectorXd BladeCoordinates(const Model& model, const Eigen::VectorXd& Z, int blade) {
  const int nz = model.BladeModel(blade).free_dofs(), ns = model.support_count();
  Eigen::VectorXd x(nz + ns);
  x.head(nz) = Z.segment(BladeOffset(model, blade), nz);
  x.tail(ns) = Z.tail(ns);
  return x;
}

RotorEvaluation EvaluateRotor(const Model& model, const Eigen::VectorXd& Z,
                              const Eigen::VectorXd& Zd, const Eigen::VectorXd& Zdd,
                              const BladeDrive& hub, Jacobians jacobians) {
  const int n = RotorDofs(model), ns = model.support_count();
  const int os = SupportOffset(model);
  const bool stiffness = jacobians != Jacobians::none, matrices = jacobians == Jacobians::all;
  RotorEvaluation out;
  out.residual = Eigen::VectorXd::Zero(n);
  Triplets tk, td, tm;
  for (int b = 0; b < model.blade_count(); ++b) {
    BladeDrive drive = hub;
    drive.azimuth = hub.azimuth + BladeAzimuth(model, b);
    const int nz = model.BladeModel(b).free_dofs();
    const Linearization lin = EvaluateBlade(
        model.BladeModel(b), BladeCoordinates(model, Z, b), BladeCoordinates(model, Zd, b),
        BladeCoordinates(model, Zdd, b), drive, jacobians);
    out.residual.segment(BladeOffset(model, b), nz) = lin.residual.head(nz);
    out.residual.tail(ns) += lin.residual.tail(ns);
    out.root_loads.push_back(lin.root_loads);
    out.drive_torque.push_back(lin.drive_torque);
    if (!stiffness) continue;
    ScatterBlade(model, b, lin.K, &tk);
    if (!matrices) continue;
    ScatterBlade(model, b, lin.D, &td);
    ScatterBlade(model, b, lin.M, &tm);
  }
  // The support's own mass, damper, spring and weight.
  for (int k = 0; k < ns; ++k) {
    const SupportAxisSpec& a = model.support[k];
    const int i = os + k;
    out.residual(i) += a.inertia * Zdd(i) + a.damping * Zd(i) + a.stiffness * Z(i) -
                       SupportWeight(model, a, hub.load_factor);
    if (!stiffness) continue;
    tk.emplace_back(i, i, a.stiffness);
    if (!matrices) continue;
    td.emplace_back(i, i, a.damping);
    tm.emplace_back(i, i, a.inertia);
  }
  if (!stiffness) return out;
  const auto build = [n](const Triplets& t) {
    SparseMatrix m(n, n);
    m.setFromTriplets(t.begin(), t.end());
    return m;
  };
  out.K = build(tk);
  if (!matrices) return out;
  out.D = build(td);
  out.M = build(tm);
  return out;
}

SupportEnergy CalcSupportEnergy(const Model& model, const Eigen::VectorXd& s,
                                const Eigen::VectorXd& s_d, double load_factor) {
  SupportEnergy e;
  for (int k = 0; k < model.support_count(); ++k) {
    const SupportAxisSpec& a = model.support[k];
    e.kinetic += 0.5 * a.inertia * s_d(k) * s_d(k);
    e.potential += 0.5 * a.stiffness * s(k) * s(k) - SupportWeight(model, a, load_factor) * s(k);
  }
  return e;
}

RotorStatic SolveRotorStatic(const Model& model, const Eigen::VectorXd& start,
                             const BladeDrive& hub) {
  constexpr int kMaxIterations = 30;
  const int n = RotorDofs(model), os = SupportOffset(model);
  // The unknowns: every blade coordinate and the support directions held by a spring.
  std::vector<int> unknown;
  for (int i = 0; i < n; ++i)
    if (i < os || model.support[i - os].stiffness > 0) unknown.push_back(i);
  const int nu = static_cast<int>(unknown.size());
  Eigen::SparseMatrix<double> P(n, nu);  // unknowns -> Z
  for (int k = 0; k < nu; ++k) P.insert(unknown[k], k) = 1.0;
  // Round-off floor of the correction: 1e-13 of the blade's size (m, rad).
  const double floor = 1e-13 * std::max(model.axis_length, 1.0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  RotorStatic out;
  out.Z = start;
  for (out.iterations = 1; out.iterations <= kMaxIterations; ++out.iterations) {
    const RotorEvaluation e = EvaluateRotor(model, out.Z, zero, zero, hub, Jacobians::stiffness);
    const SparseMatrix K = P.transpose() * e.K * P;
    Eigen::SparseLU<SparseMatrix> lu(K);
    if (lu.info() != Eigen::Success) {
      out.message = "the rotor's stiffness matrix on its support is singular";
      return out;
    }
    const Eigen::VectorXd dx = lu.solve(-(P.transpose() * e.residual));
    if (!dx.allFinite()) {
      out.message = "a non-finite correction of the rotor's static state";
      return out;
    }
    out.Z += P * dx;
    if (dx.lpNorm<Eigen::Infinity>() <= std::max(floor, 1e-11 * out.Z.lpNorm<Eigen::Infinity>())) {
      out.converged = true;
      return out;
    }
  }
  out.message = fmt::format("Newton's method did not settle the rotor on its support in {} "
                            "iterations",
                            kMaxIterations);
  return out;
}

RotorSteadyState SolveRotorSteadyState(const Model& model, const BladeDrive& hub,
                                       const EquilibriumOptions& options) {
  RotorSteadyState out;
  out.blades = SolveRotorEquilibrium(model, hub.omega, options);
  if (!out.blades.back().converged) {
    out.rotor.message = out.blades.back().message;
    return out;
  }
  Eigen::VectorXd Z = Eigen::VectorXd::Zero(RotorDofs(model));
  for (int b = 0; b < model.blade_count(); ++b) {
    Z.segment(BladeOffset(model, b), model.BladeModel(b).free_dofs()) = out.blades[b].q;
  }
  out.rotor = SolveRotorStatic(model, Z, hub);
  return out;
}

EquilibriumResult SolveReportedEquilibrium(const Model& model, double omega,
                                           const EquilibriumOptions& options) {
  const Model& first = model.BladeModel(0);
  if (model.support_count() == 0) return SolveEquilibrium(first, omega, options);
  BladeDrive hub;
  hub.omega = omega;
  const RotorSteadyState steady = SolveRotorSteadyState(model, hub, options);
  if (!steady.blades.back().converged) return steady.blades.back();
  const RotorStatic& st = steady.rotor;
  EquilibriumResult out = steady.blades.front();
  out.iterations += st.iterations;
  if (!st.converged) {
    out.converged = false;
    out.message = "the rotor's static state on its support: " + st.message;
    return out;
  }
  out.q = BladeCoordinates(model, st.Z, 0);
  // the residual of blade 1's rows in the rotor's state
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(out.q.size());
  out.residual = EvaluateBlade(first, out.q, zero, zero, SteadyDrive(first, omega), Jacobians::none)
                     .residual.head(first.free_dofs())
                     .norm();
  return out;
}

void RequireFixedHub(const Case& c, std::string_view analysis) {
  if (c.support.empty()) return;
  throw InputError(
      c.source, "hub.support",
      fmt::format("{} computes the modes of blades on a fixed hub; on a hub support the blades "
                  "and the support are one system with periodic coefficients, whose modes these "
                  "are not (simulate integrates it; without hub.support, {} runs)",
                  analysis, analysis));
}

std::string DescribeRotorDof(const Model& model, int i) {
  const int os = SupportOffset(model);
  if (i >= os) return fmt::format("support {}", NameOf(model.support[i - os].direction));
  int b = 0;
  while (BladeOffset(model, b + 1) <= i) ++b;
  const std::string where = DescribeDof(model.BladeModel(b), i - BladeOffset(model, b));
  return model.blade_count() > 1 ? fmt::format("blade {}, {}", b + 1, where) : where;
}

}  // namespace rotorbeam
