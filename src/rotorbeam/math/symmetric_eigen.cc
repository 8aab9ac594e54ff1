#include "rotorbeam/math/symmetric_eigen.h"

#include <Eigen/Eigenvalues>

namespace rotorbeam {

SymmetricEigenpairs SolveSymmetricDefinite(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M,
                                           Eigenvectors vectors) {
  const int options = (vectors == Eigenvectors::computed ? Eigen::ComputeEigenvectors
                                                         : Eigen::EigenvaluesOnly) |
                      Eigen::Ax_lBx;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, options);
  SymmetricEigenpairs out;
  if (es.info() != Eigen::Success || !es.eigenvalues().allFinite()) return out;
  out.lambda = es.eigenvalues();
  if (vectors == Eigenvectors::computed) {
    out.X = es.eigenvectors();
    if (!out.X.allFinite()) return out;
  }
  out.ok = true;
  return out;
}

}  // namespace rotorbeam
