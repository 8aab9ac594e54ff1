#pragma once
// The dense symmetric-definite eigenproblem K x = lambda M x. One translation unit holds the
// solver (Eigen's GeneralizedSelfAdjointEigenSolver: Cholesky M = L L^T, then the symmetric
// eigenproblem of L^-1 K L^-T), so that its templates are compiled once for the program.

#include <Eigen/Core>

namespace rotorbeam {

enum class Eigenvectors { computed, skipped };

struct SymmetricEigenpairs {
  bool ok = false;         ///< false where the iteration failed or a result is not finite
  Eigen::VectorXd lambda;  ///< ascending
  Eigen::MatrixXd X;       ///< M-orthonormal columns, X^T M X = I (empty if skipped)
};

/// K symmetric, M symmetric positive definite; only their lower triangles are read.
SymmetricEigenpairs SolveSymmetricDefinite(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M,
                                           Eigenvectors vectors = Eigenvectors::computed);

}  // namespace rotorbeam
