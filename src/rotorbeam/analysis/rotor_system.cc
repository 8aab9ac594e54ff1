#include "rotorbeam/analysis/rotor_system.h"

#include <fmt/format.h>

namespace rotorbeam {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// Unit vector of a support translation in the airframe; zero for the rotations.
Eigen::Vector3d TranslationAxis(SupportDirection d) {
  switch (d) {
    case SupportDirection::x:
      return Eigen::Vector3d::UnitX();
    case SupportDirection::y:
      return Eigen::Vector3d::UnitY();
    case SupportDirection::z:
      return Eigen::Vector3d::UnitZ();
    case SupportDirection::roll:
    case SupportDirection::pitch:
      break;
  }
  return Eigen::Vector3d::Zero();
}

// Blade b's extended matrix into the rotor's: its own rows and columns at its offset, the
// support's at the support's.
void ScatterBlade(const Model& model, int blade, const SparseMatrix& A, Triplets* t) {
  const int nz = model.free_dofs(), o = BladeOffset(model, blade), os = SupportOffset(model);
  const auto index = [&](int i) { return i < nz ? o + i : os + i - nz; };
  for (int col = 0; col < A.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(A, col); it; ++it)
      t->emplace_back(index(static_cast<int>(it.row())), index(static_cast<int>(it.col())),
                      it.value());
}

}  // namespace

int RotorDofs(const Model& model) {
  return model.blade_count() * model.free_dofs() + model.support_count();
}

int BladeOffset(const Model& model, int blade) { return blade * model.free_dofs(); }

int SupportOffset(const Model& model) { return model.blade_count() * model.free_dofs(); }

Eigen::VectorXd BladeCoordinates(const Model& model, const Eigen::VectorXd& Z, int blade) {
  const int nz = model.free_dofs(), ns = model.support_count();
  Eigen::VectorXd x(nz + ns);
  x.head(nz) = Z.segment(BladeOffset(model, blade), nz);
  x.tail(ns) = Z.tail(ns);
  return x;
}

RotorEvaluation EvaluateRotor(const Model& model, const Eigen::VectorXd& Z,
                              const Eigen::VectorXd& Zd, const Eigen::VectorXd& Zdd,
                              const BladeDrive& hub, Jacobians jacobians) {
  const int n = RotorDofs(model), nz = model.free_dofs(), ns = model.support_count();
  const int os = SupportOffset(model);
  const bool matrices = jacobians == Jacobians::all;
  RotorEvaluation out;
  out.residual = Eigen::VectorXd::Zero(n);
  Triplets tk, td, tm;
  for (int b = 0; b < model.blade_count(); ++b) {
    BladeDrive drive = hub;
    drive.azimuth = hub.azimuth + BladeAzimuth(model, b);
    const Linearization lin =
        EvaluateBlade(model, BladeCoordinates(model, Z, b), BladeCoordinates(model, Zd, b),
                      BladeCoordinates(model, Zdd, b), drive, jacobians);
    out.residual.segment(BladeOffset(model, b), nz) = lin.residual.head(nz);
    out.residual.tail(ns) += lin.residual.tail(ns);
    out.root_loads.push_back(lin.root_loads);
    out.drive_torque.push_back(lin.drive_torque);
    if (!matrices) continue;
    ScatterBlade(model, b, lin.K, &tk);
    ScatterBlade(model, b, lin.D, &td);
    ScatterBlade(model, b, lin.M, &tm);
  }
  // The support's own mass, damper, spring and weight.
  for (int k = 0; k < ns; ++k) {
    const SupportAxisSpec& a = model.support[k];
    const int i = os + k;
    const double weight =
        a.inertia * hub.load_factor * model.rotor.gravity.dot(TranslationAxis(a.direction));
    out.residual(i) += a.inertia * Zdd(i) + a.damping * Zd(i) + a.stiffness * Z(i) - weight;
    if (!matrices) continue;
    tk.emplace_back(i, i, a.stiffness);
    td.emplace_back(i, i, a.damping);
    tm.emplace_back(i, i, a.inertia);
  }
  if (!matrices) return out;
  const auto build = [n](const Triplets& t) {
    SparseMatrix m(n, n);
    m.setFromTriplets(t.begin(), t.end());
    return m;
  };
  out.K = build(tk);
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
    e.potential += 0.5 * a.stiffness * s(k) * s(k) -
                   a.inertia * load_factor * model.rotor.gravity.dot(TranslationAxis(a.direction)) *
                       s(k);
  }
  return e;
}

std::string DescribeRotorDof(const Model& model, int i) {
  const int os = SupportOffset(model);
  if (i >= os) return fmt::format("support {}", NameOf(model.support[i - os].direction));
  const int b = i / model.free_dofs();
  const std::string where = DescribeDof(model, i % model.free_dofs());
  return model.blade_count() > 1 ? fmt::format("blade {}, {}", b + 1, where) : where;
}

}  // namespace rotorbeam
