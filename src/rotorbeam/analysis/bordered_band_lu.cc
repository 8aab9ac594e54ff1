#include "rotorbeam/analysis/bordered_band_lu.h"

#include <algorithm>

#include "rotorbeam/math/lapack.h"

namespace rotorbeam {

bool BorderedBandLU::Factorize(const Eigen::SparseMatrix<double>& P, int border) {
  P_ = P;
  norm_P_ = 0;
  for (int r = 0; r < P_.outerSize(); ++r) {
    double sum = 0;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(P_, r); it; ++it)
      sum += std::abs(it.value());
    norm_P_ = std::max(norm_P_, sum);
  }
  refinements_ = 0;
  banded_ = FactorizeBanded(P, border);
  return banded_ || FactorizeGeneral();
}

bool BorderedBandLU::FactorizeGeneral() const {
  banded_ = false;
  general_.compute(Eigen::SparseMatrix<double>(P_));
  return general_.info() == Eigen::Success;
}

void BorderedBandLU::SolveInPlace(Eigen::Ref<Eigen::VectorXd> b) const {
  if (!banded_) {
    const Eigen::VectorXd rhs = b;
    b = general_.solve(rhs);
    return;
  }
  // The banded solve, refined until its backward error is at most kBackwardError (header).
  const Eigen::VectorXd rhs = b;
  const double norm_b = rhs.lpNorm<Eigen::Infinity>();
  SolveBanded(b);
  for (int step = 0;; ++step) {
    Eigen::VectorXd r = rhs;
    r.noalias() -= P_ * b;
    if (r.lpNorm<Eigen::Infinity>() <=
        kBackwardError * (norm_P_ * b.lpNorm<Eigen::Infinity>() + norm_b))
      return;
    if (step == kMaxRefinements) break;
    SolveBanded(r);
    b += r;
    ++refinements_;
  }
  // Still inaccurate: A is too near singular beside its border for the elimination.
  if (FactorizeGeneral()) b = general_.solve(rhs);
}

bool BorderedBandLU::FactorizeBanded(const Eigen::SparseMatrix<double>& P, int border) {
  n_ = static_cast<int>(P.rows());
  nb_ = n_ - border;
  kl_ = ku_ = 0;
  for (int c = 0; c < nb_; ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(P, c); it; ++it)
      if (it.row() < nb_) {
        kl_ = std::max(kl_, static_cast<int>(it.row()) - c);
        ku_ = std::max(ku_, c - static_cast<int>(it.row()));
      }
  // dgbtrf's storage: A(i, j) at row kl + ku + i - j of column j, with kl rows above for the
  // fill-in of the row interchanges.
  const int ld = 2 * kl_ + ku_ + 1;
  band_ = Eigen::MatrixXd::Zero(ld, nb_);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nb_, border);
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(border, border);
  C_ = Eigen::MatrixXd::Zero(border, nb_);
  for (int c = 0; c < n_; ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(P, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (r < nb_ && c < nb_) band_(kl_ + ku_ + r - c, c) = it.value();
      else if (r < nb_) B(r, c - nb_) = it.value();
      else if (c < nb_) C_(r - nb_, c) = it.value();
      else E(r - nb_, c - nb_) = it.value();
    }
  }
  pivots_.assign(nb_, 0);
  if (nb_ > 0 && BandLuFactor(nb_, kl_, ku_, band_.data(), ld, pivots_.data()) != 0) return false;
  if (border == 0) return true;
  A_inv_B_ = B;
  if (nb_ > 0 && BandLuSolve(nb_, kl_, ku_, border, band_.data(), ld, pivots_.data(),
                             A_inv_B_.data(), nb_) != 0)
    return false;
  S_.compute(E - C_ * A_inv_B_);
  return S_.isInvertible();
}

void BorderedBandLU::SolveBanded(Eigen::Ref<Eigen::VectorXd> b) const {
  // dgbtrs' algorithm on dgbtrf's factors, written out: the reference BLAS it calls (dger and
  // dtbsv, a call per column at these bandwidths of ~15) costs ten times the arithmetic.
  // L: the row interchanges and multipliers below the diagonal, column by column.
  const int k = kl_ + ku_;  // U's upper bandwidth; its diagonal in row k of the storage
  for (int j = 0; j + 1 < nb_ && kl_ > 0; ++j) {
    const int lm = std::min(kl_, nb_ - 1 - j), p = pivots_[j] - 1;
    if (p != j) std::swap(b(p), b(j));
    b.segment(j + 1, lm) -= b(j) * band_.col(j).segment(k + 1, lm);
  }
  // U: back substitution, column by column.
  for (int j = nb_ - 1; j >= 0; --j) {
    b(j) /= band_(k, j);
    const int i0 = std::max(0, j - k);
    b.segment(i0, j - i0) -= b(j) * band_.col(j).segment(k - (j - i0), j - i0);
  }
  const int border = n_ - nb_;
  if (border == 0) return;
  // y = A^-1 b1 is in b's head: x2 = S^-1 (b2 - C y), x1 = y - A^-1 B x2.
  const Eigen::VectorXd x2 = S_.solve(b.tail(border) - C_ * b.head(nb_));
  b.head(nb_) -= A_inv_B_ * x2;
  b.tail(border) = x2;
}

}  // namespace rotorbeam
