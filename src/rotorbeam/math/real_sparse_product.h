#pragma once
// A real sparse matrix times complex columns: A (X_re + i X_im) as one product of the
// row-major A with the row-major [X_re X_im], whose rows the inner loop runs along (Eigen's
// column-major sparse product with complex columns costs about twice as much).

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <complex>

namespace rotorbeam {

inline Eigen::MatrixXcd RealSparseTimes(const Eigen::SparseMatrix<double>& A,
                                        const Eigen::MatrixXcd& X) {
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Index m = X.cols();
  RowMajorMatrix x(X.rows(), 2 * m);
  x << X.real(), X.imag();
  const Eigen::SparseMatrix<double, Eigen::RowMajor> a = A;
  const RowMajorMatrix ax = a * x;
  Eigen::MatrixXcd out(A.rows(), m);
  out.real() = ax.leftCols(m);
  out.imag() = ax.rightCols(m);
  return out;
}

}  // namespace rotorbeam
