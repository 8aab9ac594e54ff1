#pragma once
// Model: what does not change during an analysis, built once from a Case: the blade
// mesh and elements, the DOF map, the root chain, the rotor.
//
// Blade DOFs: the full vector holds, per node i, its 6 DOFs at 10 i and, per element e, its
// 4 differential DOFs at 10 e + 6, so element e's 16 DOFs are the contiguous block at 10 e.
// The root node is clamped to the floating frame (the FFR is the frame at the end of the
// root chain), so the flexible DOFs are the full ones less the first 6. The blade's
// generalized coordinates z ("free DOFs") are the flexible DOFs followed by the hinge angles
// of its root chain: a banded block bordered by a few rows. With a hub support, the blades
// share its coordinates s (`hub.support`'s directions): a blade's extended coordinates are
// (z, s), the support's following the hinge angles.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "rotorbeam/beam/beam_element.h"
#include "rotorbeam/mbs/case.h"
#include "rotorbeam/mbs/force_element.h"
#include "rotorbeam/mbs/root_chain.h"

namespace rotorbeam {

/// A discrete force and moment on the blade (paper eq. 16), in the FFR.
struct PointLoad {
  int element = 0;
  double x = 0;  ///< zeta / L on the element
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< [N]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< [N m]
  TimeFunction time;  ///< factor on force and moment over time
};

/// The full DOF vector's period: a node's DOFs and its element's differential ones.
inline constexpr int kDofStride = kNodeDofs + kDifferentialDofs;

struct Model {
  std::string name;
  Rotor rotor;
  ModelOptions options;
  RootChain chain;
  std::vector<ForceElement> force_elements;  ///< between the hub, the chain's frames, the blade
  std::vector<SupportAxisSpec> support;      ///< the hub's support, as chain.support
  /// Pose of the FFR (blade root frame) in the hub frame H with all hinge angles zero: R_HF
  /// maps FFR components to H.
  Eigen::Matrix3d R_HF = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_HF = Eigen::Vector3d::Zero();  ///< [m] FFR origin in H
  std::vector<double> node_s;                      ///< arc length of each node [m]
  std::vector<BeamElement> elements;
  std::vector<PointLoad> loads;
  double blade_mass = 0;  ///< [kg] sections and point masses
  double axis_length = 0;  ///< [m] arc length of the reference axis
  /// Structural damping D_ff of eq. (1) on the flexible DOFs; 0 x 0 when there is none.
  Eigen::SparseMatrix<double> D_ff;
  /// The models of the blades that depart from this one (`rotor.blade_changes`), and per
  /// blade the index of its own among them (-1, or empty: this one).
  std::vector<Model> changed;
  std::vector<int> changed_index;

  /// Blade b's model: this one, or its changed one.
  const Model& BladeModel(int blade) const {
    return changed_index.empty() || changed_index[blade] < 0 ? *this : changed[changed_index[blade]];
  }
  /// Whether every blade has this model.
  bool identical_blades() const { return changed.empty(); }

  int element_count() const { return static_cast<int>(elements.size()); }
  int full_dofs() const { return kDofStride * element_count() + kNodeDofs; }
  int flexible_dofs() const { return full_dofs() - kNodeDofs; }
  int hinge_count() const { return chain.hinge_count(); }
  /// Size of one blade's generalized coordinates z = (flexible DOFs, hinge angles).
  int free_dofs() const { return flexible_dofs() + hinge_count(); }
  /// Index of hinge j's angle in z.
  int HingeIndex(int j) const { return flexible_dofs() + j; }
  int support_count() const { return chain.support_count(); }
  /// Size of a blade's extended coordinates (z, s).
  int extended_dofs() const { return free_dofs() + support_count(); }
  /// Index of support coordinate k in (z, s).
  int SupportIndex(int k) const { return free_dofs() + k; }
  int blade_count() const { return rotor.blades; }
  /// Full index of element e's first DOF.
  static int ElementOffset(int e) { return kDofStride * e; }
  /// Full index of node i's first DOF.
  static int NodeOffset(int i) { return kDofStride * i; }
};

/// A variable of a force element (ForceElement::variable_count) in the blade's coordinates:
/// hinge `index`, or the full blade DOF `index` (which may be one of the clamped root node's).
struct ForceElementDof {
  bool hinge = true;
  int index = 0;
};
std::vector<ForceElementDof> ForceElementDofs(const ForceElement& f);

/// The element's variables (its ForceElementDofs) at the blade's generalized coordinates z
/// (or their rates): the clamped root node's DOFs are zero.
Eigen::VectorXd ForceElementVariables(const Model& model, const std::vector<ForceElementDof>& dofs,
                                      const Eigen::VectorXd& z);

/// Discretizes the case: nodes at every property jump and axis vertex (inserted, or the
/// nearest mesh node moved there), elements with their section points and point masses.
Model BuildModel(const Case& c);

}  // namespace rotorbeam
