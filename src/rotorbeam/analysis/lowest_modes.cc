#include "rotorbeam/analysis/lowest_modes.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/MatOp/SymShiftInvert.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "rotorbeam/math/symmetric_eigen.h"

namespace rotorbeam {

ModalBasis LowestModes(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                       int N) {
  using SparseMatrix = Eigen::SparseMatrix<double>;
  const SparseMatrix Ks = 0.5 * (K + SparseMatrix(K.transpose()));
  const SparseMatrix Ms = 0.5 * (M + SparseMatrix(M.transpose()));
  const int n = static_cast<int>(K.rows());
  ModalBasis b;
  if (4 * N > n) {
    const Eigen::MatrixXd Kd = Ks, Md = Ms;
    const SymmetricEigenpairs es = SolveSymmetricDefinite(Kd, Md);
    if (!es.ok) {
      b.message = "the eigen-solution of (K, M) failed";
      return b;
    }
    b.Phi = es.X.leftCols(N);
    b.lambda = es.lambda.head(N);
  } else {
    using Op = Spectra::SymShiftInvert<double, Eigen::Sparse, Eigen::Sparse>;
    using BOp = Spectra::SparseSymMatProd<double>;
    try {
      Op op(Ks, Ms);
      BOp bop(Ms);
      Spectra::SymGEigsShiftSolver<Op, BOp, Spectra::GEigsMode::ShiftInvert> eigs(
          op, bop, N, std::min(n, std::max(2 * N + 1, N + 20)), -1.0);
      eigs.init();
      eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
      if (eigs.info() != Spectra::CompInfo::Successful) {
        b.message = "the eigen-solution of (K, M) did not converge";
        return b;
      }
      const Eigen::VectorXd lambda = eigs.eigenvalues();
      const Eigen::MatrixXd Phi = eigs.eigenvectors();
      std::vector<int> order(N);
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](int i, int j) { return lambda(i) < lambda(j); });
      b.Phi.resize(n, N);
      b.lambda.resize(N);
      for (int j = 0; j < N; ++j) {
        b.Phi.col(j) = Phi.col(order[j]);
        b.lambda(j) = lambda(order[j]);
      }
    } catch (const std::exception& e) {
      b.message = e.what();
      return b;
    }
  }
  for (int j = 0; j < N; ++j) {
    Eigen::Index largest;
    b.Phi.col(j).cwiseAbs().maxCoeff(&largest);
    const double sign = b.Phi(largest, j) < 0 ? -1.0 : 1.0;
    b.Phi.col(j) *= sign / std::sqrt(b.Phi.col(j).dot(Ms * b.Phi.col(j)));
  }
  return b;
}

}  // namespace rotorbeam
