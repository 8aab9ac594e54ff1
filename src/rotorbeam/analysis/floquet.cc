#include "rotorbeam/analysis/floquet.h"

#include <Eigen/Dense>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "rotorbeam/analysis/multiblade.h"

namespace rotorbeam {

Eigen::MatrixXd FourierMatrix::operator()(double psi) const {
  Eigen::MatrixXd A = C[0];
  for (size_t h = 1; h < C.size(); ++h)
    A += C[h] * std::cos(static_cast<double>(h) * psi) + S[h] * std::sin(static_cast<double>(h) * psi);
  return A;
}

FourierMatrix FourierSeries(const std::vector<Eigen::MatrixXd>& samples, int harmonics,
                            double* beyond) {
  const int K = static_cast<int>(samples.size());
  FourierMatrix f;
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(samples[0].rows(), samples[0].cols());
  f.C.assign(harmonics + 1, zero);
  f.S.assign(harmonics + 1, zero);
  for (int k = 0; k < K; ++k) {
    const double psi = 2 * std::numbers::pi * k / K;
    f.C[0] += samples[k] / K;
    for (int h = 1; h <= harmonics; ++h) {
      f.C[h] += (2.0 / K) * std::cos(h * psi) * samples[k];
      f.S[h] += (2.0 / K) * std::sin(h * psi) * samples[k];
    }
  }
  if (beyond) {
    double largest = 0, rest = 0;
    for (int k = 0; k < K; ++k) {
      largest = std::max(largest, samples[k].norm());
      rest = std::max(rest, (samples[k] - f(2 * std::numbers::pi * k / K)).norm());
    }
    *beyond = largest > 0 ? rest / largest : 0.0;
  }
  return f;
}

namespace {

// Multipliers this close (relative) are one: a repeated multiplier split by round-off.
constexpr double kEqualMultipliers = 1e-8;
// ln det Phi(T) equals int tr A dt to this fraction of 1 + |int tr A dt| (Liouville).
constexpr double kLiouville = 1e-6;
constexpr double kPivotRange = 1e-10;
// Multipliers below this fraction of the largest are round-off of the monodromy matrix's
// eigen-solution (its error is 1e-16 of the largest) to more than 1e-8 of themselves.
constexpr double kResolvable = 1e-8;

// The first-order matrix at psi in the balanced state y = (W x, x') (CoordinateRates w):
// [0 W; -M^-1 K W^-1  -M^-1 D].
Eigen::MatrixXd FirstOrder(const PeriodicSystem& s, const Eigen::VectorXd& w, double psi) {
  const Eigen::MatrixXd M = s.M(psi);
  const int n = static_cast<int>(M.rows());
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n) = w.asDiagonal();
  A.bottomLeftCorner(n, n) = -lu.solve(s.K(psi)) * w.cwiseInverse().asDiagonal();
  A.bottomRightCorner(n, n) = -lu.solve(s.D(psi));
  return A;
}

// [a, B] = a B - B a for a = [0 diag(d); X Z] (n x n blocks; XZ = [X Z], its lower rows), the
// form of h A(t) in the balanced state: a B = [diag(d) B_lower; XZ B] and
// B a = B_right XZ + [0, B_left diag(d)], the cost of one product of 2n x 2n matrices, not two.
Eigen::MatrixXd BracketOfFirstOrder(const Eigen::VectorXd& d, const Eigen::MatrixXd& XZ,
                                    const Eigen::MatrixXd& B) {
  const Eigen::Index n = d.size();
  Eigen::MatrixXd out(2 * n, 2 * n);
  out.topRows(n) = d.asDiagonal() * B.bottomRows(n);
  out.bottomRows(n).noalias() = XZ * B;
  out.noalias() -= B.rightCols(n) * XZ;
  out.rightCols(n) -= B.leftCols(n) * d.asDiagonal();
  return out;
}

}  // namespace

FloquetResult SolveFloquet(const PeriodicSystem& system, int steps,
                           const std::function<Eigen::MatrixXd(double)>& observe,
                           const Eigen::VectorXd& weights) {
  FloquetResult out;
  const int n = static_cast<int>(system.M.C[0].rows());
  const double T = 2 * std::numbers::pi / system.omega, h = T / steps;
  // The three Gauss points of the step (Blanes, Casas and Ros 2000: the sixth-order Magnus
  // integrator with three commutators).
  const double r15 = std::sqrt(15.0);
  const double c1 = 0.5 - r15 / 10, c3 = 0.5 + r15 / 10;
  const auto bracket = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) -> Eigen::MatrixXd {
    return a * b - b * a;
  };
  const Eigen::VectorXd w = CoordinateRates(system.M.C[0], system.K.C[0]);
  const Eigen::VectorXd w_inverse = w.cwiseInverse(), d1 = h * w;  // a1 = [0 diag(d1); XZ1]
  // Y = Phi(t_k) of the balanced state, k = 0 ... steps; the solutions' coordinates at the
  // steps, observed: W_k = observe(psi_k) w^-1 Y_k's upper rows, stacked (n rows per step).
  Eigen::MatrixXd Y = Eigen::MatrixXd::Identity(2 * n, 2 * n), next(2 * n, 2 * n);
  Eigen::MatrixXd W(steps * n, 2 * n);
  double trace = 0;  // int_0^T tr A dt, by the steps' Gauss rule
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    W.middleRows(k * n, n).noalias() =
        observe(system.omega * t) * w_inverse.asDiagonal() * Y.topRows(n);
    const Eigen::MatrixXd A1 = FirstOrder(system, w, system.omega * (t + c1 * h));
    const Eigen::MatrixXd A2 = FirstOrder(system, w, system.omega * (t + 0.5 * h));
    const Eigen::MatrixXd A3 = FirstOrder(system, w, system.omega * (t + c3 * h));
    trace += h * (5 * A1.trace() + 8 * A2.trace() + 5 * A3.trace()) / 18;
    const Eigen::MatrixXd a1 = h * A2, a2 = (r15 * h / 3) * (A3 - A1),
                          a3 = (10 * h / 3) * (A3 - 2 * A2 + A1);
    const Eigen::MatrixXd XZ1 = a1.bottomRows(n);
    const Eigen::MatrixXd C1 = BracketOfFirstOrder(d1, XZ1, a2);
    const Eigen::MatrixXd C2 = (-1.0 / 60) * BracketOfFirstOrder(d1, XZ1, 2 * a3 + C1);
    const Eigen::MatrixXd Om = a1 + a3 / 12 + (1.0 / 240) * bracket(-20 * a1 - a3 + C1, a2 + C2);
    next.noalias() = Om.exp() * Y;
    Y.swap(next);
  }
  const std::string remedy = fmt::format(
      "fewer modes per blade (their highest frequencies times the step of {} per revolution "
      "are too large)",
      steps);
  if (!Y.allFinite()) {
    out.message = "the monodromy matrix is not finite: " + remedy;
    return out;
  }
  // Liouville's formula, det Phi(T) = exp(int_0^T tr A dt): an integration that the
  // stiffest modes spoil breaks it. The determinant is resolved where the LU's pivots span
  // less than kPivotRange (a mode that decays by more leaves it to round-off: then unchecked).
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Y);
  const Eigen::VectorXd pivots = lu.matrixLU().diagonal().cwiseAbs();
  const double log_det = pivots.array().log().sum();
  if (pivots.minCoeff() >= kPivotRange * pivots.maxCoeff() &&
      !(std::abs(log_det - trace) <= kLiouville * (1 + std::abs(trace)))) {
    out.message = fmt::format(
        "the monodromy matrix is not accurate (ln det Phi(T) = {:.6g} against Liouville's "
        "int tr A dt = {:.6g}): {}",
        log_det, trace, remedy);
    return out;
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> es(Y);
  if (es.info() != Eigen::Success) {
    out.message = "the eigen-solution of the monodromy matrix failed";
    return out;
  }
  const Eigen::VectorXcd mu = es.eigenvalues();
  const Eigen::MatrixXcd V = es.eigenvectors();
  const int H = steps / 2 - 1;
  const std::complex<double> i(0, 1);
  // the observation and its rate by psi at t = 0 (central differences of a trigonometric
  // matrix: 1e-10 relative)
  constexpr double kDpsi = 1e-5;
  const Eigen::MatrixXd O0 = observe(0.0);
  const Eigen::MatrixXd O0_psi = (observe(kDpsi) - observe(-kDpsi)) / (2 * kDpsi);
  std::vector<int> order;  // offsets d = 0, 1, -1, 2, -2, ...: a tie goes to the positive one
  order.push_back(0);
  for (int hh = 1; hh <= H; ++hh) order.insert(order.end(), {hh, -hh});
  // Equal multipliers (identical blades that the rotor does not couple) are one cluster.
  struct Cluster {
    std::vector<int> members;
    std::complex<double> lambda0;  // ln(mu) / T
    int g = 0;                     // the harmonic's estimate
  };
  std::vector<Cluster> clusters;
  std::vector<bool> done(2 * n, false);
  const double largest = mu.cwiseAbs().maxCoeff();
  for (int j = 0; j < 2 * n; ++j) {
    if (!done[j] && std::abs(mu(j)) < kResolvable * largest) {
      done[j] = true;
      ++out.unresolved;
    }
  }
  for (int j = 0; j < 2 * n; ++j) {
    if (done[j]) continue;
    Cluster c;
    for (int l = j; l < 2 * n; ++l)
      if (!done[l] && std::abs(mu(l) - mu(j)) <= kEqualMultipliers * std::abs(mu(j))) {
        c.members.push_back(l);
        done[l] = true;
      }
    c.lambda0 = std::log(mu(j)) / T;
    // The harmonic's estimate g from the observed rate at t = 0: a solution that is one
    // harmonic in the observed coordinates q has q' = (lambda0 + i g Omega) q there; the
    // search spans g - H ... g + H, so that few steps resolve a mode far above the speed.
    const Eigen::VectorXcd x0 = V.col(j).head(n).cwiseQuotient(w.cast<std::complex<double>>());
    const Eigen::VectorXcd q0 = O0.cast<std::complex<double>>() * x0;
    const Eigen::VectorXcd q0d = O0.cast<std::complex<double>>() * V.col(j).tail(n) +
                                 system.omega * O0_psi.cast<std::complex<double>>() * x0;
    const std::complex<double> rate = q0.dot(weights.asDiagonal() * q0d) /
                                      q0.dot(weights.asDiagonal() * q0);
    const double guess = (rate.imag() - c.lambda0.imag()) / system.omega;
    c.g = std::isfinite(guess) ? static_cast<int>(std::lround(guess)) : 0;
    clusters.push_back(std::move(c));
  }
  // Every solution's periodic part about its cluster's estimate, observed at the steps:
  // P_j(t_s) = exp(-(lambda0 + i g Omega) t_s) W_s V_j / steps, as the rows s of Ps (the n
  // observed coordinates of solution j in columns j n ... j n + n - 1); its discrete Fourier
  // coefficients F = twiddle Ps (row d + H: the harmonic g + d) in one product.
  const Eigen::MatrixXd OR = W * V.real(), OI = W * V.imag();
  Eigen::MatrixXcd Ps = Eigen::MatrixXcd::Zero(steps, 2 * n * n);
  for (const Cluster& c : clusters) {
    for (int st = 0; st < steps; ++st) {
      const std::complex<double> e =
          std::exp(-(c.lambda0 + i * (c.g * system.omega)) * (st * h)) / static_cast<double>(steps);
      for (const int j : c.members)
        for (int r = 0; r < n; ++r)
          Ps(st, j * n + r) = e * std::complex<double>(OR(st * n + r, j), OI(st * n + r, j));
    }
  }
  Eigen::MatrixXcd twiddle(2 * H + 1, steps);  // exp(-i d psi_s), d = -H ... H
  for (int hh = -H; hh <= H; ++hh)
    for (int st = 0; st < steps; ++st)
      twiddle(hh + H, st) = std::exp(-i * (2 * std::numbers::pi * hh * st / steps));
  const Eigen::MatrixXcd F = twiddle * Ps;
  // In a cluster, any basis of the solutions is an eigenbasis: the basis is chosen harmonic
  // by harmonic, each vector the one of the remaining space with the largest share of its
  // content in one harmonic (a generalized eigenproblem of the harmonic's and the whole
  // content's Gram matrices), so that each solution is one mode at one frequency.
  for (const Cluster& c : clusters) {
    const int k = static_cast<int>(c.members.size());
    std::vector<Eigen::MatrixXcd> Fc(2 * H + 1, Eigen::MatrixXcd(n, k));  // per harmonic
    for (int hh = 0; hh < 2 * H + 1; ++hh)
      for (int a = 0; a < k; ++a)
        Fc[hh].col(a) = F.row(hh).segment(c.members[a] * n, n).transpose();
    std::vector<Eigen::MatrixXcd> G(2 * H + 1);
    Eigen::MatrixXcd G_all = Eigen::MatrixXcd::Zero(k, k);
    for (int hh = 0; hh < 2 * H + 1; ++hh) {
      G[hh] = Fc[hh].adjoint() * weights.asDiagonal() * Fc[hh];
      G_all += G[hh];
    }
    Eigen::MatrixXcd U = Eigen::MatrixXcd::Identity(k, k);  // the space left, in the cluster
    while (U.cols() > 0) {
      const Eigen::MatrixXcd Gu = U.adjoint() * G_all * U;
      double best = -1;
      int best_h = 0;
      Eigen::MatrixXcd best_vectors;
      for (const int hh : order) {
        const Eigen::MatrixXcd Gh = U.adjoint() * G[hh + H] * U;
        if (U.cols() == 1) {  // the share itself, the vector Gu-normalized
          const double share = Gh(0, 0).real() / Gu(0, 0).real();
          if (share > best) {
            best = share;
            best_h = hh;
            best_vectors = Eigen::MatrixXcd::Constant(1, 1, 1 / std::sqrt(Gu(0, 0).real()));
          }
          continue;
        }
        const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXcd> ge(Gh, Gu);
        if (ge.info() != Eigen::Success) continue;
        const double share = ge.eigenvalues()(U.cols() - 1);
        if (share > best) {
          best = share;
          best_h = hh;
          best_vectors = ge.eigenvectors();
        }
      }
      if (best < 0) {
        out.message = "the harmonic content of the Floquet solutions could not be resolved";
        return out;
      }
      const Eigen::VectorXcd u = U * best_vectors.col(U.cols() - 1);
      FloquetExponent e;
      e.lambda = c.lambda0 + i * ((c.g + best_h) * system.omega);
      e.content = Fc[best_h + H] * u;
      out.exponents.push_back(std::move(e));
      U = U * best_vectors.leftCols(U.cols() - 1);  // Gu-orthogonal to u
    }
  }
  out.ok = true;
  return out;
}

}  // namespace rotorbeam
