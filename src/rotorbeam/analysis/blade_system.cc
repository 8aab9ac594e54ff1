#include "rotorbeam/analysis/blade_system.h"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "rotorbeam/analysis/blade_assembly.h"

namespace rotorbeam {

double BladeAzimuth(const Model& model, int blade) {
  return 2 * std::numbers::pi * blade / model.blade_count();
}

BladeDrive SteadyDrive(const Model& model, double omega, double load_factor, int blade) {
  BladeDrive d;
  d.omega = omega;
  d.azimuth = BladeAzimuth(model, blade);
  d.load_factor = load_factor;
  return d;
}

Eigen::VectorXd ExpandToFull(const Model& model, const Eigen::VectorXd& z) {
  Eigen::VectorXd full = Eigen::VectorXd::Zero(model.full_dofs());
  full.tail(model.flexible_dofs()) = z.head(model.flexible_dofs());
  return full;
}

Linearization EvaluateBlade(const Model& model, const Eigen::VectorXd& z,
                            const Eigen::VectorXd& zd, const Eigen::VectorXd& zdd,
                            const BladeDrive& drive, Jacobians jacobians) {
  return AssembleBlade(model, z, zd, zdd, drive, jacobians);
}

Linearization Linearize(const Model& model, const Eigen::VectorXd& z, const BladeDrive& drive,
                        bool stiffness_only) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(z.size());
  return EvaluateBlade(model, z, zero, zero, drive,
                       stiffness_only ? Jacobians::stiffness : Jacobians::all);
}

Eigen::VectorXd CalcResidual(const Model& model, const Eigen::VectorXd& z,
                             const BladeDrive& drive) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(z.size());
  return EvaluateBlade(model, z, zero, zero, drive, Jacobians::none).residual;
}

RootLoads CalcRootLoads(const Model& model, const Eigen::VectorXd& z, const BladeDrive& drive) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(z.size());
  return EvaluateBlade(model, z, zero, zero, drive, Jacobians::none).root_loads;
}

Eigen::Vector3d TipDisplacement(const Model& model, const Eigen::VectorXd& z) {
  const int tip = Model::NodeOffset(model.element_count()) - kNodeDofs;
  return z.segment<3>(tip);
}

double TipElasticTwist(const Model& model, const Eigen::VectorXd& z) {
  const int tip = Model::NodeOffset(model.element_count()) - kNodeDofs;
  return model.elements.back().E.col(0).dot(z.segment<3>(tip + 3));
}

std::string DescribeDof(const Model& model, int i) {
  if (i >= model.flexible_dofs()) return "hinge " + model.chain.hinges[i - model.flexible_dofs()].name;
  const int full = i + kNodeDofs, k = full % kDofStride;
  static const char* kNodal[] = {"translation x", "translation y", "translation z",
                                 "rotation x",    "rotation y",    "rotation z"};
  static const char* kEnd[] = {"axial strain at end A", "twist rate at end A",
                               "axial strain at end B", "twist rate at end B"};
  return k < kNodeDofs ? fmt::format("node {}, {}", full / kDofStride, kNodal[k])
                       : fmt::format("element {}, {}", full / kDofStride + 1, kEnd[k - kNodeDofs]);
}

std::string FirstNonFinite(const Model& model, const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v(i))) return DescribeDof(model, static_cast<int>(i));
  return {};
}

}  // namespace rotorbeam
