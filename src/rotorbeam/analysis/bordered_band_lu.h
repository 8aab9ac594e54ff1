#pragma once
// LU factorization of a blade's matrices as their structure has them: the beam's DOFs give a
// banded block (each element couples its two nodes only), bordered by the last few rows and
// columns of the hinge DOFs, which couple with every element:
//   P = [A B; C E],  A banded (n - h square), E h x h, h = the border (the hinges).
// A is factorized in band storage with partial pivoting (LAPACK dgbtrf), the border through
// the Schur complement S = E - C A^-1 B (dense, h x h). A solve costs O(n (2 kl + ku)) for
// bandwidths kl, ku, without the general sparse LU's indirection.
//
// The elimination of the border is block LU, which is only as stable as A is well conditioned
// in the directions the border sees: where A is nearly singular beside a border that makes P
// regular, the cancellation in x1 = A^-1 (b1 - B x2) costs digits that a pivoting LU of P
// keeps [Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed. 2002, sec. 13.2].
// Its a-priori bound (the growth ||L|| ||U|| / ||P||) is far too pessimistic for a blade's
// matrices (it grows with the element count while the actual error does not), so every
// banded solve is checked instead: the normwise backward error
//   eta(x) = ||b - P x|| / (||P|| ||x|| + ||b||)   (infinity norm)
// must be at most kBackwardError, after at most kMaxRefinements steps of iterative refinement
// (x += P^-1 (b - P x)) where the first solve misses it; otherwise the general sparse LU
// (Eigen's SparseLU) is factorized then and solves this and every later right-hand side.
// So each solution has eta <= kBackwardError (or is the general LU's), and its forward error
// is at most about cond(P) kBackwardError, whichever LAPACK implementation does the band's
// arithmetic. The check costs one sparse product with P per solve.

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <vector>

namespace rotorbeam {

class BorderedBandLU {
 public:
  /// The backward error every banded solve meets: about 100 times the unit round-off, what a
  /// backward stable LU gives (the blade matrices' banded solves have 1e-18 to 1e-16).
  static constexpr double kBackwardError = 1e-14;
  static constexpr int kMaxRefinements = 2;

  /// Factorizes P with its last `border` rows and columns as the border; false where P is
  /// singular (the general LU finds an exactly zero pivot). Where A or S is singular (a zero
  /// pivot, S of lower rank), the general LU is used from the start.
  bool Factorize(const Eigen::SparseMatrix<double>& P, int border);

  /// x = P^-1 b, in place. Not for concurrent use of one object (the fall-back to the general
  /// LU happens in a solve).
  void SolveInPlace(Eigen::Ref<Eigen::VectorXd> b) const;
  Eigen::VectorXd Solve(Eigen::VectorXd b) const {
    SolveInPlace(b);
    return b;
  }

  /// Whether the banded elimination is in use (else the general LU).
  bool banded() const { return banded_; }
  int lower_bandwidth() const { return kl_; }
  int upper_bandwidth() const { return ku_; }
  /// Refinement steps taken since the factorization.
  int refinements() const { return refinements_; }

 private:
  bool FactorizeBanded(const Eigen::SparseMatrix<double>& P, int border);
  void SolveBanded(Eigen::Ref<Eigen::VectorXd> b) const;
  bool FactorizeGeneral() const;

  Eigen::SparseMatrix<double, Eigen::RowMajor> P_;  // for the residuals b - P x
  double norm_P_ = 0;                               // ||P||, infinity norm
  mutable bool banded_ = false;
  mutable int refinements_ = 0;
  mutable Eigen::SparseLU<Eigen::SparseMatrix<double>> general_;
  int n_ = 0, nb_ = 0, kl_ = 0, ku_ = 0;
  Eigen::MatrixXd band_;       // LAPACK band storage of A and its LU factors
  std::vector<int> pivots_;    // LAPACK's row interchanges
  Eigen::MatrixXd A_inv_B_;    // A^-1 B
  Eigen::MatrixXd C_;          // the border rows over A's columns
  Eigen::FullPivLU<Eigen::MatrixXd> S_;  // the Schur complement
};

}  // namespace rotorbeam
