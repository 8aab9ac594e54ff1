#include "rotorbeam/analysis/modes.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <Eigen/SparseLU>
#include <Spectra/GenEigsRealShiftSolver.h>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <stdexcept>

#include "rotorbeam/analysis/blade_system.h"
#include "rotorbeam/analysis/bordered_band_lu.h"
#include "rotorbeam/ffr/section_moments.h"
#include "rotorbeam/math/symmetric_eigen.h"
#include "rotorbeam/math/real_sparse_product.h"

namespace rotorbeam {
namespace {

// Shift-invert operator of the first-order system A z = lambda B z with
// A = [0 I; -K -D], B = [I 0; 0 M]: y = (A - sigma B)^{-1} B x. With y = (y1, y2):
// y2 = x1 + sigma y1 and (K + sigma D + sigma^2 M) y1 = -(M x2 + (D + sigma M) x1), so only
// the n x n matrix P(sigma) is factorized, banded but for the hinge border; the right-hand
// side is one product of the row-major [D + sigma M, M] with x.
class StateSpaceShiftInvert {
 public:
  using Scalar = double;
  StateSpaceShiftInvert(const SparseMatrix& K, const SparseMatrix& D, const SparseMatrix& M,
                        int border)
      : K_(K), D_(D), M_(M), n_(K.rows()), border_(border) {}

  Eigen::Index rows() const { return 2 * n_; }
  Eigen::Index cols() const { return 2 * n_; }
  bool ok() const { return ok_; }

  void set_shift(double sigma) {
    sigma_ = sigma;
    SparseMatrix P = K_ + sigma * D_ + (sigma * sigma) * M_;
    ok_ = lu_.Factorize(P, border_);
    const SparseMatrix D_sigma = D_ + sigma * M_;
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(D_sigma.nonZeros() + M_.nonZeros());
    for (int side = 0; side < 2; ++side) {
      const SparseMatrix& A = side ? M_ : D_sigma;
      for (Eigen::Index c = 0; c < A.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(A, c); it; ++it)
          t.emplace_back(it.row(), side * n_ + it.col(), -it.value());
    }
    rhs_matrix_.resize(n_, 2 * n_);
    rhs_matrix_.setFromTriplets(t.begin(), t.end());
  }

  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, 2 * n_), x1(x_in, n_);
    Eigen::Map<Eigen::VectorXd> y1(y_out, n_), y2(y_out + n_, n_);
    y1.noalias() = rhs_matrix_ * x;
    lu_.SolveInPlace(y1);
    y2 = x1 + sigma_ * y1;
  }

 private:
  const SparseMatrix &K_, &D_, &M_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> rhs_matrix_;  // -[D + sigma M, M]
  Eigen::Index n_;
  int border_;
  double sigma_ = 0;
  bool ok_ = false;
  BorderedBandLU lu_;
};

// Kinetic-energy split of mode shapes r (velocity lambda r; the common factor cancels) into
// translation along the axis, in the rotor plane across it, normal to it, and the rotation
// about the axis (docs/results.md, `energy_fractions`). A hinge angle moves the blade rigidly: its
// points by n_j x (x - o_j), its sections by n_j. Each of the four is, at a mass point, a
// fixed real combination of the element's DOFs and the hinge angles: the rows are formed
// once at the equilibrium q, and each mode costs four dot products per point.
class EnergySplit {
 public:
  EnergySplit(const Model& model, const Eigen::VectorXd& q) : model_(model) {
    const Eigen::VectorXd full_q = ExpandToFull(model, q);
    const int nh = model.hinge_count();
    std::vector<double> beta(nh);
    for (int j = 0; j < nh; ++j) beta[j] = q(model.HingeIndex(j));
    const ChainState<double> chain = EvaluateChain<double>(model.chain, {}, beta, beta, beta);
    for (int j = 0; j < nh; ++j) {
      t_.push_back(chain.ffr.t[j]);
      n_.push_back(chain.ffr.n[j]);
    }
    for (int i = 0; i <= model.element_count(); ++i) {
      const Eigen::Vector3d X = i < model.element_count() ? model.elements[i].X_A
                                                          : model.elements.back().X_B;
      node_x_.push_back(i > 0 ? Eigen::Vector3d(X + full_q.segment<3>(Model::NodeOffset(i)))
                              : X);
    }
    for (int e = 0; e < model.element_count(); ++e) {
      const BeamElement& el = model.elements[e];
      const SpanBasis b = SpanBasisAt(model, e);
      Eigen::Matrix3d dirs;  // rows: axial, lag, flap
      dirs << b.axial.transpose(), b.lag.transpose(), b.flap.transpose();
      const Vector16d qe = full_q.segment<kElementDofs>(Model::ElementOffset(e));
      auto add = [&](const SectionPoint& p, double w) {
        Point pt;
        pt.offset = Model::ElementOffset(e);
        pt.rows.topRows<3>() = dirs * p.S.topRows<3>();
        pt.rows.row(3) = b.axial.transpose() * p.S.bottomRows<3>();
        pt.hinge.resize(4, nh);
        const Eigen::Vector3d x = p.X + p.S.topRows<3>() * qe;
        for (int j = 0; j < nh; ++j) {
          pt.hinge.col(j).head<3>() = dirs * (chain.ffr.t[j] + chain.ffr.n[j].cross(x));
          pt.hinge(3, j) = b.axial.dot(chain.ffr.n[j]);
        }
        const SectionMomentsFFR<double> sm =
            RotateSectionMoments<double>(p, Eigen::Vector3d(p.S.bottomRows<3>() * qe));
        pt.weight << w * p.I00, w * p.I00, w * p.I00, w * b.axial.dot(sm.J2 * b.axial);
        points_.push_back(pt);
      };
      for (const SectionPoint& p : el.points) add(p, p.weight);
      for (const SectionPoint& p : el.lumped) add(p, 1.0);
    }
  }

  // The nodes' motion in shape r (Mode::nodes).
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 6> NodeMotions(
      const Eigen::VectorXcd& r) const {
    const int nh = model_.hinge_count(), nodes = model_.element_count() + 1;
    Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 6> out(nodes, 6);
    for (int i = 0; i < nodes; ++i) {
      Eigen::Vector3cd t = Eigen::Vector3cd::Zero(), w = Eigen::Vector3cd::Zero();
      if (i > 0) {  // the root node is clamped to the floating frame
        const int o = Model::NodeOffset(i) - kNodeDofs;
        t = r.segment<3>(o);
        w = r.segment<3>(o + 3);
      }
      for (int j = 0; j < nh; ++j) {
        const std::complex<double> beta = r(model_.HingeIndex(j));
        t += (t_[j] + n_[j].cross(node_x_[i])).cast<std::complex<double>>() * beta;
        w += n_[j].cast<std::complex<double>>() * beta;
      }
      out.row(i) << t.transpose(), w.transpose();
    }
    return out;
  }

  EnergyFractions operator()(const Eigen::VectorXcd& r) const {
    const int nf = model_.flexible_dofs(), nh = model_.hinge_count();
    // real and imaginary parts apart: the rows are real
    Eigen::VectorXd re = Eigen::VectorXd::Zero(model_.full_dofs()), im = re;
    re.tail(nf) = r.head(nf).real();
    im.tail(nf) = r.head(nf).imag();
    Eigen::VectorXd hre(nh), him(nh);
    for (int j = 0; j < nh; ++j) {
      hre(j) = r(model_.HingeIndex(j)).real();
      him(j) = r(model_.HingeIndex(j)).imag();
    }
    Eigen::Vector4d e = Eigen::Vector4d::Zero();  // axial, lag, flap, torsion
    for (const Point& p : points_) {
      const Eigen::Vector4d vr = p.rows * re.segment<kElementDofs>(p.offset) + p.hinge * hre;
      const Eigen::Vector4d vi = p.rows * im.segment<kElementDofs>(p.offset) + p.hinge * him;
      e += p.weight.cwiseProduct(vr.cwiseAbs2() + vi.cwiseAbs2());
    }
    EnergyFractions f{.flap = e(2), .lag = e(1), .torsion = e(3), .axial = e(0)};
    const double sum = e.sum();
    if (sum > 0) {
      f.flap /= sum;
      f.lag /= sum;
      f.torsion /= sum;
      f.axial /= sum;
    }
    return f;
  }

 private:
  struct Point {
    int offset;                                  // the element's first DOF in the full vector
    Eigen::Matrix<double, 4, kElementDofs> rows;  // the four components by the element's DOFs
    Eigen::Matrix<double, 4, Eigen::Dynamic> hinge;  // ... by hinge angle
    Eigen::Vector4d weight;  // mass (three times) and torsional inertia t^T J2 t
  };
  const Model& model_;
  std::vector<Point> points_;
  std::vector<Eigen::Vector3d> t_, n_;  // hinges' partial velocities at equilibrium (FFR)
  std::vector<Eigen::Vector3d> node_x_;  // node positions at equilibrium (FFR)
};

// |r^H A r| for each column r of R, A real.
Eigen::VectorXd QuadraticForms(const SparseMatrix& A, const Eigen::MatrixXcd& R) {
  const Eigen::MatrixXcd AR = RealSparseTimes(A, R);
  Eigen::VectorXd out(R.cols());
  for (Eigen::Index c = 0; c < R.cols(); ++c) out(c) = std::abs(R.col(c).dot(AR.col(c)));
  return out;
}

// The zero-frequency motions of free hinges: lambda = 0 with one eigenvector per free
// direction, which a Krylov method (one vector per distinct eigenvalue) does not separate.
// They span the null space of K: two steps of block inverse iteration from the hinge unit
// vectors with the shift 1e-10 max|K_ii|, then Rayleigh-Ritz on (K, M), keeping the vectors
// with sqrt(x^T K x / x^T M x) below lambda_free. In the basis that is 1 at one hinge and 0
// at the others' (the free hinges found by pivoting).
std::vector<Eigen::VectorXd> FreeHingeMotions(const Model& model, const Linearization& lin,
                                              double lambda_free) {
  const int n = model.free_dofs(), h = model.hinge_count();
  std::vector<Eigen::VectorXd> out;
  if (h == 0) return out;
  SparseMatrix K = lin.K;
  const double delta = 1e-10 * K.diagonal().cwiseAbs().maxCoeff();
  for (int i = 0; i < n; ++i) K.coeffRef(i, i) += delta;
  Eigen::SparseLU<SparseMatrix> lu(K);
  if (lu.info() != Eigen::Success) return out;
  Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(n, h);
  for (int j = 0; j < h; ++j) Y(model.HingeIndex(j), j) = 1;
  for (int step = 0; step < 2; ++step) {
    const Eigen::MatrixXd X = lu.solve(Y);
    Y = Eigen::HouseholderQR<Eigen::MatrixXd>(X).householderQ() * Eigen::MatrixXd::Identity(n, h);
  }
  const Eigen::MatrixXd Kr = Y.transpose() * (lin.K * Y), Mr = Y.transpose() * (lin.M * Y);
  const SymmetricEigenpairs es =
      SolveSymmetricDefinite(0.5 * (Kr + Kr.transpose()), 0.5 * (Mr + Mr.transpose()));
  if (!es.ok) return out;
  std::vector<Eigen::Index> null;
  for (Eigen::Index c = 0; c < h; ++c)
    if (std::sqrt(std::abs(es.lambda(c))) <= lambda_free) null.push_back(c);
  const Eigen::Index d = static_cast<Eigen::Index>(null.size());
  if (d == 0) return out;
  Eigen::MatrixXd N(n, d), Nh(h, d);
  for (Eigen::Index c = 0; c < d; ++c) N.col(c) = Y * es.X.col(null[c]);
  for (int j = 0; j < h; ++j) Nh.row(j) = N.row(model.HingeIndex(j));
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> pivots(Nh.transpose());
  Eigen::MatrixXd B(d, d);
  for (Eigen::Index c = 0; c < d; ++c) B.row(c) = Nh.row(pivots.colsPermutation().indices()(c));
  const Eigen::MatrixXd aligned = N * B.inverse();
  for (Eigen::Index c = 0; c < d; ++c) out.push_back(aligned.col(c));
  return out;
}

}  // namespace

std::vector<EnergyFractions> CalcEnergyFractions(const Model& model, const Eigen::VectorXd& q,
                                                 const Eigen::MatrixXcd& shapes) {
  const EnergySplit split(model, q);
  std::vector<EnergyFractions> out;
  for (Eigen::Index c = 0; c < shapes.cols(); ++c) out.push_back(split(shapes.col(c)));
  return out;
}

ModeType TypeOf(const EnergyFractions& f) {
  const std::pair<double, ModeType> c[] = {{f.flap, ModeType::flap},
                                           {f.lag, ModeType::lag},
                                           {f.torsion, ModeType::torsion},
                                           {f.axial, ModeType::axial}};
  return std::max_element(std::begin(c), std::end(c),
                          [](const auto& a, const auto& b) { return a.first < b.first; })
      ->second;
}

std::vector<double> FrequenciesOfType(const ModesResult& modes, ModeType type) {
  std::vector<double> f;
  for (const Mode& m : modes.modes)
    if (m.type == type && !m.overdamped()) f.push_back(m.frequency_hz);
  return f;
}

SpanBasis SpanBasisAt(const Model& model, int element) {
  const BeamElement& el = model.elements[element];
  const Eigen::Vector3d n_shaft = model.R_HF.transpose() * Eigen::Vector3d::UnitZ();
  SpanBasis b;
  b.axial = el.E.col(0);
  const Eigen::Vector3d lag = n_shaft.cross(b.axial);
  b.lag = lag.norm() > 1e-9 ? Eigen::Vector3d(lag.normalized()) : Eigen::Vector3d(el.E.col(1));
  b.flap = b.axial.cross(b.lag);
  return b;
}

namespace {

struct Eigenpairs {
  bool converged = false;
  Eigen::VectorXcd lambda;
  Eigen::MatrixXcd z;  // first-order state vectors (displacement part first)
};

// The real part that the skew part K_a = (K - K^T) / 2 of the tangent gives the root lambda
// with the vector x, to first order: for M, K symmetric and D = G + C, the left vector of
// (lambda^2 M + lambda D + K) x = 0 is conj(x) where D is skew (gyroscopic), and a
// perturbation K_a moves lambda by -x^H K_a x / x^H (2 lambda M + D) x; its magnitude.
double CirculatoryShift(const Linearization& lin, std::complex<double> lambda,
                        const Eigen::VectorXcd& x) {
  const Eigen::VectorXd xr = x.real(), xi = x.imag();
  // x^H K_a x = i (xr^T K_a xi - xi^T K_a xr) = 2 i xr^T K_a xi (K_a skew, its real quadratic
  // forms zero), and xr^T K_a xi = (xr^T K xi - xi^T K xr) / 2
  const double kx = 0.5 * (xr.dot(lin.K * xi) - xi.dot(lin.K * xr));
  const std::complex<double> numerator(0.0, 2 * kx);
  const Eigen::VectorXcd Mx = lin.M * x, Dx = lin.D * x;
  const std::complex<double> denominator = 2.0 * lambda * x.dot(Mx) + x.dot(Dx);
  return std::abs(denominator) > 0 ? std::abs(numerator / denominator) : 0.0;
}

// The nev eigenvalues of the linearization nearest the shift, with their vectors: Arnoldi
// on the shift-inverted first-order system (Spectra) with a growing subspace; a small
// system that still fails (tightly clustered or huge spread of eigenvalues) is solved
// densely, which is cheap at that size.
Eigenpairs SolveEigenpairs(const Linearization& lin, StateSpaceShiftInvert& op, Eigen::Index nev,
                           double sigma, std::string* message) {
  const Eigen::Index n = lin.K.rows();
  Eigenpairs out;
  // Subspace: 2 nev + 5 converges in one pass or two for the example cases and the
  // benchmark's sweep (2.5 nev costs 10% more there: orthogonalization ~ ncv^2 n, the Schur
  // form ~ ncv^3); one that does not converge within a few restarts is enlarged rather than
  // iterated (restarts of a too small subspace can stall).
  const Eigen::Index ncv = std::min<Eigen::Index>(2 * n, std::max<Eigen::Index>(2 * nev + 5, 20));
  const auto enlarge = [&](Eigen::Index m) {  // by nev / 2 twice, then doubled
    return std::min<Eigen::Index>(2 * n, m < ncv + nev ? m + std::max<Eigen::Index>(8, nev / 2)
                                                       : 2 * m);
  };
  for (Eigen::Index ncv_try = ncv; !out.converged; ncv_try = enlarge(ncv_try)) {
    Spectra::GenEigsRealShiftSolver<StateSpaceShiftInvert> eigs(op, nev, ncv_try, sigma);
    if (!op.ok()) {
      *message = "modes: the shifted stiffness matrix is singular";
      return out;
    }
    eigs.init();
    // Four restarts at most, to a residual of 1e-9 |theta| (at 1e-10 the restarts stalled on
    // the benchmark's sweep with subspaces of 45 to 49). Spectra throws where its Schur form
    // of the projected matrix fails (exactly repeated eigenvalues, free hinges at rest):
    // enlarged too.
    bool computed = true;
    try {
      eigs.compute(Spectra::SortRule::LargestMagn, 4, 1e-9);
    } catch (const std::runtime_error&) {
      computed = false;
    }
    if (computed && eigs.info() == Spectra::CompInfo::Successful) {
      out.lambda = eigs.eigenvalues();
      out.z = eigs.eigenvectors();
      out.converged = true;
    }
    if (ncv_try == 2 * n) break;
  }
  if (!out.converged && n <= 400) {
    const Eigen::MatrixXd M = lin.M, K = lin.K, D = lin.D;
    const Eigen::LDLT<Eigen::MatrixXd> Mf(M);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -Mf.solve(K);
    A.bottomRightCorner(n, n) = -Mf.solve(D);
    const Eigen::EigenSolver<Eigen::MatrixXd> es(A);
    if (es.info() == Eigen::Success) {
      out.lambda = es.eigenvalues();
      out.z = es.eigenvectors();
      out.converged = true;
    }
  }
  if (!out.converged) *message = "modes: the eigen-solver did not converge";
  return out;
}

}  // namespace

ModesResult SolveModes(const Model& model, const Eigen::VectorXd& q, double omega, int count,
                       int blade) {
  ModesResult res;
  const Linearization lin = Linearize(model, q, SteadyDrive(model, omega, 1.0, blade));
  const Eigen::Index n = model.free_dofs();
  StateSpaceShiftInvert op(lin.K, lin.D, lin.M, model.hinge_count());
  // A small negative shift keeps P(sigma) regular for zero-frequency (rigid) modes.
  const double sigma = -1e-2;
  // Each oscillatory mode is a conjugate pair: ask for both, and some margin. An overdamped
  // root takes one of those places without being a mode of the `count`: where the count is
  // not reached, the eigenvalues are solved for again with one place more for each.
  Eigen::Index nev = std::min<Eigen::Index>(2 * n - 2, 2 * count + 2);
  for (;;) {
    res.modes.clear();
    res.stable = true;
    res.instability.clear();
    const Eigenpairs pairs = SolveEigenpairs(lin, op, nev, sigma, &res.message);
    if (!pairs.converged) return res;
    const Eigen::VectorXcd& lambda = pairs.lambda;
    const double lambda_max = lambda.cwiseAbs().maxCoeff();
    // A free hinge's motion (|lambda| at round-off beside the other modes') has neither
    // strain nor potential energy, both at round-off: rigid, at lambda = 0.
    const double lambda_free = 1e-6 * lambda_max;
    // Stability: Re lambda > 0 beyond round-off and beyond the tangent's asymmetry. The
    // eigenvalues of undamped (gyroscopic) modes are imaginary to the solver's accuracy, 1e-9
    // relative, where K is symmetric; 1e-6 |lambda| (a damping ratio of -1e-6) is far above
    // that and far below any instability that matters. K is not quite symmetric about a
    // deformed state: the inertial loads are projected with the complemented S, the
    // linearization of the section's turn, not the exact Jacobian of its position, so they
    // are the gradient of a potential only to first order in the elastic rotations (a
    // relative asymmetry of 3e-8 on the 20-element example at 30 rad/s). Nothing else in the
    // model is circulatory (no aerodynamics; loads and force elements have potentials), so the
    // real part that the asymmetry gives a mode (CirculatoryShift, twice it for its
    // first-order estimate) is the formulation's, not an instability.
    for (Eigen::Index i = 0; i < lambda.size() && res.stable; ++i) {
      const std::complex<double> l = lambda(i);
      if (std::abs(l) <= lambda_free || l.real() <= 1e-6 * std::abs(l)) continue;
      if (l.real() <= 1e-6 * std::abs(l) + 2 * CirculatoryShift(lin, l, pairs.z.col(i).head(n)))
        continue;
      res.stable = false;
      res.instability =
          std::abs(l.imag()) <= 1e-9 * std::abs(l)
              ? fmt::format("a real positive eigenvalue {:.4g} 1/s: the equilibrium is not a "
                            "minimum of the potential energy, a static divergence",
                            l.real())
              : fmt::format("the eigenvalue {:.4g} {:+.4g}i 1/s ({:.4g} Hz) grows: flutter",
                            l.real(), std::abs(l.imag()),
                            std::abs(l.imag()) / (2 * std::numbers::pi));
    }
    // A root whose imaginary part is round-off beside it is real: overdamped.
    const double real_root = 1e-9;
    const auto add = [&](std::complex<double> l, Eigen::VectorXcd r) {
      Mode m;
      const bool free_motion = std::abs(l) <= lambda_free;
      m.lambda = free_motion ? 0.0 : std::abs(l.imag()) <= real_root * std::abs(l) ? l.real() : l;
      m.frequency_hz = std::abs(m.lambda.imag()) / (2 * std::numbers::pi);
      m.damping_ratio = std::abs(m.lambda) > 0 ? -m.lambda.real() / std::abs(m.lambda) : 0.0;
      m.rigid = free_motion;
      m.shape = std::move(r);
      m.blade = blade;
      res.modes.push_back(std::move(m));
    };
    bool any_free = false;
    for (Eigen::Index i = 0; i < lambda.size(); ++i)
      any_free = any_free || std::abs(lambda(i)) <= lambda_free;
    const std::vector<Eigen::VectorXd> free =
        any_free ? FreeHingeMotions(model, lin, lambda_free) : std::vector<Eigen::VectorXd>{};
    for (Eigen::Index i = 0; i < lambda.size(); ++i) {
      const std::complex<double> l = lambda(i);
      if (l.imag() < -real_root * std::abs(l)) continue;  // one of each conjugate pair
      if (!free.empty() && std::abs(l) <= lambda_free) continue;  // added from the null space
      add(l, pairs.z.col(i).head(n));
    }
    for (const Eigen::VectorXd& x : free) add(0.0, x.cast<std::complex<double>>());
    std::sort(res.modes.begin(), res.modes.end(), [](const Mode& a, const Mode& b) {
      return a.frequency_hz != b.frequency_hz ? a.frequency_hz < b.frequency_hz
                                              : std::abs(a.lambda) < std::abs(b.lambda);
    });
    // The count is of the modes that are not overdamped roots: keep those up to the
    // `count`-th such mode.
    int counted = 0;
    size_t keep = 0;
    while (keep < res.modes.size() && counted < count) counted += !res.modes[keep++].overdamped();
    const int overdamped = static_cast<int>(keep) - counted;
    if (counted < count && overdamped > 0 && nev < 2 * n - 2) {
      nev = std::min<Eigen::Index>(2 * n - 2, nev + overdamped);
      continue;
    }
    res.modes.resize(keep);
    break;
  }
  // Normalize by the nodes' motion in the hub frame, the hinges' included: its largest
  // translation or rotation real and 1 (so that a rigid hinge mode is normalized at the tip,
  // not by its hinge angle). Then the energies and types of the modes kept: rigid where the
  // strain energy is below 1% of the potential energy.
  const EnergySplit split(model, q);
  Eigen::MatrixXcd shapes(n, static_cast<Eigen::Index>(res.modes.size()));
  for (size_t i = 0; i < res.modes.size(); ++i) {
    Mode& m = res.modes[i];
    m.nodes = split.NodeMotions(m.shape);
    Eigen::Index row = 0, col = 0;
    m.nodes.cwiseAbs().maxCoeff(&row, &col);
    const std::complex<double> largest = m.nodes(row, col);
    if (std::abs(largest) > 0) {
      m.shape /= largest;
      m.nodes /= largest;
    }
    shapes.col(i) = m.shape;
  }
  const Eigen::VectorXd potential = QuadraticForms(lin.K, shapes);
  const Eigen::VectorXd strain = QuadraticForms(lin.K_elastic, shapes);
  const Eigen::VectorXd mass = QuadraticForms(lin.M, shapes);
  for (size_t i = 0; i < res.modes.size(); ++i) {
    Mode& m = res.modes[i];
    m.energy = split(m.shape);
    m.generalized_mass = mass(i);
    m.type = TypeOf(m.energy);
    m.rigid = m.rigid || strain(i) < 0.01 * potential(i);
  }
  res.M = lin.M;
  res.K = lin.K;
  res.ok = true;
  return res;
}

ModesResult SolveRotorModes(const Model& model, const std::vector<Eigen::VectorXd>& q,
                            double omega, int count) {
  ModesResult all;
  // Blades whose gravity in hub components is the same (gravity along the shaft, or none)
  // at the same equilibrium have the same equations, hence the same modes: solved once, the
  // others' modes copies (multiplicity 0) of the first's.
  const auto hub_gravity = [&](int b) {
    const double psi = BladeAzimuth(model, b);
    return Eigen::Vector3d(Eigen::AngleAxisd(-psi, Eigen::Vector3d::UnitZ()) * model.rotor.gravity);
  };
  const auto same_blade = [&](int a, int b) {
    return &model.BladeModel(a) == &model.BladeModel(b) &&
           (hub_gravity(a) - hub_gravity(b)).norm() <= 1e-12 * model.rotor.gravity.norm() &&
           (q[a] - q[b]).norm() <= 1e-12 * std::max(1.0, q[a].norm());
  };
  std::vector<std::pair<int, size_t>> distinct;  // blade, index of its first mode
  for (int b = 0; b < static_cast<int>(q.size()); ++b) {
    const auto original = std::find_if(distinct.begin(), distinct.end(),
                                       [&](const auto& d) { return same_blade(d.first, b); });
    if (original != distinct.end()) {
      const size_t first = original->second;
      const size_t n = static_cast<size_t>(std::count_if(
          all.modes.begin(), all.modes.end(), [&](const Mode& m) { return m.blade == original->first; }));
      for (size_t i = first; i < first + n; ++i) {
        Mode copy = all.modes[i];
        ++all.modes[i].multiplicity;
        copy.blade = b;
        copy.multiplicity = 0;
        all.modes.push_back(std::move(copy));
      }
      continue;
    }
    ModesResult one = SolveModes(model.BladeModel(b), q[b], omega, count, b);
    if (!one.ok) {
      one.message += q.size() > 1 ? " (blade " + std::to_string(b + 1) + ")" : "";
      return one;
    }
    distinct.emplace_back(b, all.modes.size());
    for (Mode& m : one.modes) all.modes.push_back(std::move(m));
    if (b == 0) all.M = std::move(one.M);
    if (all.stable && !one.stable) {
      all.stable = false;
      all.instability =
          one.instability + (q.size() > 1 ? " (blade " + std::to_string(b + 1) + ")" : "");
    }
  }
  std::stable_sort(all.modes.begin(), all.modes.end(),
                   [](const Mode& a, const Mode& b) { return a.frequency_hz < b.frequency_hz; });
  all.ok = true;
  return all;
}

}  // namespace rotorbeam
