#include "rotorbeam/analysis/rotor_system.h"

#include <Eigen/Dense>
#include <fmt/format.h>
#include <memory>

#include "rotorbeam/analysis/bordered_band_lu.h"
#include "rotorbeam/mbs/input_error.h"

namespace rotorbeam {
namespace {

// The weight of a support direction's mass along it (none on a rotation's inertia) [N].
double SupportWeight(const Model& model, const SupportAxisSpec& a, double load_factor) {
  if (IsRotation(a.direction)) return 0.0;
  return a.inertia * load_factor * model.rotor.gravity.dot(SupportAxis(a.direction));
}

// The rotor's matrix from the blades' extended ones A[b] (their own rows and columns at the
// blade's offset, the support's at the support's, summed over the blades) and the support's
// own diagonal `own`, written column after column in order: the blades' blocks are disjoint
// and the support's rows and columns come last, so nothing is sorted. A support entry sums the
// blades' in their order, then its own.
SparseMatrix AssembleRotorMatrix(const Model& model, const std::vector<SparseMatrix>& A,
                                 const Eigen::VectorXd& own) {
  const int N = model.blade_count(), ns = model.support_count(), n = RotorDofs(model),
            os = SupportOffset(model);
  Eigen::Index nnz = ns;
  for (const SparseMatrix& a : A) nnz += a.nonZeros();
  SparseMatrix out(n, n);
  out.reserve(nnz);
  for (int b = 0; b < N; ++b) {
    const int nz = model.BladeModel(b).free_dofs(), o = BladeOffset(model, b);
    for (int j = 0; j < nz; ++j) {
      out.startVec(o + j);
      for (SparseMatrix::InnerIterator it(A[b], j); it; ++it) {
        const int i = static_cast<int>(it.row());
        out.insertBack(i < nz ? o + i : os + i - nz, o + j) = it.value();
      }
    }
  }
  Eigen::VectorXd ss(ns);
  std::vector<bool> present(ns);
  for (int k = 0; k < ns; ++k) {
    out.startVec(os + k);
    ss.setZero();
    std::fill(present.begin(), present.end(), false);
    present[k] = true;  // the support's own term
    for (int b = 0; b < N; ++b) {
      const int nz = model.BladeModel(b).free_dofs(), o = BladeOffset(model, b);
      for (SparseMatrix::InnerIterator it(A[b], nz + k); it; ++it) {
        const int i = static_cast<int>(it.row());
        if (i < nz) {
          out.insertBack(o + i, os + k) = it.value();
        } else {
          ss(i - nz) += it.value();
          present[i - nz] = true;
        }
      }
    }
    ss(k) += own(k);
    for (int i = 0; i < ns; ++i)
      if (present[i]) out.insertBack(os + i, os + k) = ss(i);
  }
  out.finalize();
  return out;
}

// The rotor's stiffness K (on the unknowns: every blade coordinate and the support directions
// `held`) solved by its structure: each blade's diagonal block K_bb factorized alone (its band
// with the hinge border, as the blade's equilibrium factorizes it: BorderedBandLU), the
// support's rows and columns by their Schur
// complement S = K_ss - sum_b K_sb K_bb^-1 K_bs (dense, n_s x n_s). The blades couple only
// through the support, so the cost is the blades' own, linear in the blades and elements.
class RotorStiffnessLU {
 public:
  bool Factorize(const Model& model, const SparseMatrix& K, const std::vector<int>& held) {
    held_ = held;
    os_ = SupportOffset(model);
    const int nh = static_cast<int>(held.size());
    blades_.clear();
    Eigen::MatrixXd S(nh, nh);
    for (int i = 0; i < nh; ++i)
      for (int j = 0; j < nh; ++j) S(i, j) = K.coeff(os_ + held[i], os_ + held[j]);
    for (int b = 0; b < model.blade_count(); ++b) {
      Blade& bl = *blades_.emplace_back(std::make_unique<Blade>());
      bl.o = BladeOffset(model, b);
      bl.n = model.BladeModel(b).free_dofs();
      if (!bl.lu.Factorize(SparseMatrix(K.block(bl.o, bl.o, bl.n, bl.n)),
                           model.BladeModel(b).hinge_count()))
        return false;
      Eigen::MatrixXd K_bs(bl.n, nh);
      bl.K_sb.resize(nh, bl.n);
      for (int j = 0; j < nh; ++j) {
        for (int i = 0; i < bl.n; ++i) {
          K_bs(i, j) = K.coeff(bl.o + i, os_ + held[j]);
          bl.K_sb(j, i) = K.coeff(os_ + held[j], bl.o + i);
        }
      }
      bl.X = K_bs;
      for (int j = 0; j < nh; ++j) bl.lu.SolveInPlace(bl.X.col(j));
      S -= bl.K_sb * bl.X;
    }
    schur_.compute(S);
    return nh == 0 || schur_.rcond() > 1e-14;
  }

  // K dx = r on the unknowns, r and dx of the rotor's size (zero at a support direction not
  // held).
  Eigen::VectorXd Solve(const Eigen::VectorXd& r) const {
    const int nh = static_cast<int>(held_.size());
    Eigen::VectorXd rs(nh);
    for (int j = 0; j < nh; ++j) rs(j) = r(os_ + held_[j]);
    std::vector<Eigen::VectorXd> y(blades_.size());
    for (size_t b = 0; b < blades_.size(); ++b) {
      const Blade& bl = *blades_[b];
      y[b] = bl.lu.Solve(r.segment(bl.o, bl.n));
      rs -= bl.K_sb * y[b];
    }
    const Eigen::VectorXd xs = nh > 0 ? Eigen::VectorXd(schur_.solve(rs)) : Eigen::VectorXd();
    Eigen::VectorXd dx = Eigen::VectorXd::Zero(r.size());
    for (size_t b = 0; b < blades_.size(); ++b) {
      const Blade& bl = *blades_[b];
      dx.segment(bl.o, bl.n) = nh > 0 ? Eigen::VectorXd(y[b] - bl.X * xs) : y[b];
    }
    for (int j = 0; j < nh; ++j) dx(os_ + held_[j]) = xs(j);
    return dx;
  }

 private:
  struct Blade {
    int o = 0, n = 0;
    BorderedBandLU lu;
    Eigen::MatrixXd K_sb, X;  // X = K_bb^-1 K_bs
  };
  std::vector<std::unique_ptr<Blade>> blades_;  // the factorizations do not move
  std::vector<int> held_;
  int os_ = 0;
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_;
};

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
  std::vector<SparseMatrix> K, D, M;  // the blades' extended matrices
  for (int b = 0; b < model.blade_count(); ++b) {
    BladeDrive drive = hub;
    drive.azimuth = hub.azimuth + BladeAzimuth(model, b);
    const int nz = model.BladeModel(b).free_dofs();
    Linearization lin = EvaluateBlade(
        model.BladeModel(b), BladeCoordinates(model, Z, b), BladeCoordinates(model, Zd, b),
        BladeCoordinates(model, Zdd, b), drive, jacobians);
    out.residual.segment(BladeOffset(model, b), nz) = lin.residual.head(nz);
    out.residual.tail(ns) += lin.residual.tail(ns);
    out.root_loads.push_back(lin.root_loads);
    out.drive_torque.push_back(lin.drive_torque);
    if (!stiffness) continue;
    K.push_back(std::move(lin.K));
    if (!matrices) continue;
    D.push_back(std::move(lin.D));
    M.push_back(std::move(lin.M));
  }
  // The support's own mass, damper, spring and weight.
  Eigen::VectorXd k_s(ns), d_s(ns), m_s(ns);
  for (int k = 0; k < ns; ++k) {
    const SupportAxisSpec& a = model.support[k];
    const int i = os + k;
    out.residual(i) += a.inertia * Zdd(i) + a.damping * Zd(i) + a.stiffness * Z(i) -
                       SupportWeight(model, a, hub.load_factor);
    k_s(k) = a.stiffness;
    d_s(k) = a.damping;
    m_s(k) = a.inertia;
  }
  if (!stiffness) return out;
  out.K = AssembleRotorMatrix(model, K, k_s);
  if (!matrices) return out;
  out.D = AssembleRotorMatrix(model, D, d_s);
  out.M = AssembleRotorMatrix(model, M, m_s);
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
  const int n = RotorDofs(model);
  // The unknowns: every blade coordinate and the support directions held by a spring.
  std::vector<int> held;
  for (int k = 0; k < model.support_count(); ++k)
    if (model.support[k].stiffness > 0) held.push_back(k);
  // Round-off floor of the correction: 1e-13 of the blade's size (m, rad).
  const double floor = 1e-13 * std::max(model.axis_length, 1.0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  RotorStatic out;
  out.Z = start;
  RotorStiffnessLU lu;
  double last = 0;  // the last correction's size
  for (out.iterations = 1; out.iterations <= kMaxIterations; ++out.iterations) {
    const RotorEvaluation e = EvaluateRotor(model, out.Z, zero, zero, hub, Jacobians::stiffness);
    if (!lu.Factorize(model, e.K, held)) {
      out.message = "the rotor's stiffness matrix on its support is singular";
      return out;
    }
    const Eigen::VectorXd dx = lu.Solve(-e.residual);
    if (!dx.allFinite()) {
      out.message = "a non-finite correction of the rotor's static state";
      return out;
    }
    out.Z += dx;
    // converged: this correction, or the next one that Newton's quadratic convergence
    // predicts from the last two (|dx_k|^2 / |dx_k-1|), below the tolerance
    const double size = dx.lpNorm<Eigen::Infinity>();
    const double tolerance = std::max(floor, 1e-11 * out.Z.lpNorm<Eigen::Infinity>());
    if (size <= tolerance || (last > 0 && size <= 1e-2 * last && size * size / last <= tolerance)) {
      out.converged = true;
      return out;
    }
    last = size;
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
