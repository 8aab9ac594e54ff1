#pragma once
// The lowest undamped modes of a linearization: the reduction basis of the modal model
// (modal_model.h) and of the rotor's stability analysis (stability.h).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>

namespace rotorbeam {

struct ModalBasis {
  Eigen::MatrixXd Phi;     ///< n x N, M_s-orthonormal columns
  Eigen::VectorXd lambda;  ///< [1/s^2], ascending
  std::string message;     ///< why it failed; empty when solved
};

/// The N lowest eigenpairs of K_s phi = lambda M_s phi, K_s and M_s the symmetric parts of K
/// and M. Dense where N is not small against n, else sparse shift-invert (Spectra) about
/// sigma = -1 s^-2: below every eigenvalue of a stable equilibrium, and K_s - sigma M_s stays
/// regular where a free hinge makes K_s singular. Each column's sign makes its entry of
/// largest magnitude positive.
ModalBasis LowestModes(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                       int N);

}  // namespace rotorbeam
