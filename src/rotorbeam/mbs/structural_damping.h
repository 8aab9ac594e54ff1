#pragma once
// Structural damping D_ff of eq. (1) (`model.structural_damping`): none (as in the paper),
// stiffness-proportional D_ff = beta K_ff with the blade's linear elastic stiffness, or modal:
// given damping ratios zeta_i of the lowest modes of the clamped blade at rest,
// D_ff = M Phi diag(2 zeta_i omega_i) Phi^T M with Phi mass-normalized (Phi^T M Phi = I), so
// that each of those modes gets its ratio and the others none.

#include <Eigen/SparseCore>
#include <string>

namespace rotorbeam {

struct Model;

/// D_ff on the flexible DOFs, from the elements' linear stiffness and undeformed mass;
/// 0 x 0 for none. Throws InputError when more ratios are given than the blade has modes.
Eigen::SparseMatrix<double> AssembleStructuralDamping(const Model& model,
                                                      const std::string& source);

}  // namespace rotorbeam
