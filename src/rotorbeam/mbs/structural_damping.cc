#include "rotorbeam/mbs/structural_damping.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "rotorbeam/ffr/element_terms.h"
#include "rotorbeam/math/symmetric_eigen.h"
#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {
namespace {

// Element matrices (16 x 16 at 10 e) summed onto the flexible DOFs (root node dropped).
template <typename F>
Eigen::SparseMatrix<double> AssembleFlexible(const Model& model, F&& element_matrix) {
  std::vector<Eigen::Triplet<double>> t;
  for (int e = 0; e < model.element_count(); ++e) {
    const Matrix16d m = element_matrix(model.elements[e]);
    for (int i = 0; i < kElementDofs; ++i) {
      for (int j = 0; j < kElementDofs; ++j) {
        const int gi = Model::ElementOffset(e) + i - kNodeDofs;
        const int gj = Model::ElementOffset(e) + j - kNodeDofs;
        if (gi >= 0 && gj >= 0 && m(i, j) != 0.0) t.emplace_back(gi, gj, m(i, j));
      }
    }
  }
  Eigen::SparseMatrix<double> out(model.flexible_dofs(), model.flexible_dofs());
  out.setFromTriplets(t.begin(), t.end());
  return out;
}

}  // namespace

Eigen::SparseMatrix<double> AssembleStructuralDamping(const Model& model,
                                                      const std::string& source) {
  const StructuralDampingSpec& spec = model.options.structural_damping;
  if (spec.type == StructuralDampingSpec::Type::none) return {};
  const Eigen::SparseMatrix<double> K =
      AssembleFlexible(model, [](const BeamElement& el) { return el.K_linear; });
  if (spec.type == StructuralDampingSpec::Type::stiffness_proportional) return spec.beta * K;

  // M_ff of eq. (13) in the undeformed state.
  const Eigen::SparseMatrix<double> M = AssembleFlexible(model, [](const BeamElement& el) {
    const Vector16d zero = Vector16d::Zero();
    const ElementTerms t = CalcElementTerms(el, zero, zero, zero, FrameMotion{},
                                            ShapeFunctions::complemented,
                                            ElementDerivatives::flexible_state);
    return Matrix16d(t.M.bottomRows<kElementDofs>());
  });
  const int n = model.flexible_dofs();
  const int r = static_cast<int>(spec.ratios.size());
  if (r > n) {
    throw InputError(source, "model.structural_damping.ratios",
                     "at most " + std::to_string(n) + " ratios (the blade's flexible DOFs), got " +
                         std::to_string(r));
  }
  // Dense: the clamped blade's modes once per model (n^3; a few ms at 20 elements).
  const Eigen::MatrixXd Md = M, Kd = K;
  const SymmetricEigenpairs es = SolveSymmetricDefinite(Kd, Md);
  if (!es.ok) {
    throw InputError(source, "model.structural_damping",
                     "the clamped blade's modes could not be computed (its mass or stiffness "
                     "matrix is not finite or the mass matrix not positive definite)");
  }
  const Eigen::MatrixXd B = Md * es.X.leftCols(r);
  Eigen::VectorXd c(r);
  for (int i = 0; i < r; ++i) c(i) = 2 * spec.ratios[i] * std::sqrt(std::max(es.lambda(i), 0.0));
  const Eigen::MatrixXd D = B * c.asDiagonal() * B.transpose();
  return D.sparseView(1e-14 * D.cwiseAbs().maxCoeff());
}

}  // namespace rotorbeam
