#pragma once
// The equations of motion of one blade on its root chain, in its generalized coordinates
// z = (flexible DOFs r_I, hinge angles beta) (Model's DOF map):
//
//   R(z, z', z'') = M(z) z'' + (forces) = 0
//
// flexible rows: the lower rows of paper eq. (1), M_ff r_I'' + D_ff r_I' + f_int(r_I)
//   - Q_v^f - Q_g^f - Q_e^f, where the FFR's motion (v, omega and their rates) follows from the
//   hub rotation and the hinge angles, rates and accelerations;
// hinge rows: the FFR body's upper rows of eq. (1) (the rigid-body loads with m_RR, S_t,
//   J_theta_theta, S_bar, J_theta_f), and those of the chain's rigid bodies, projected onto
//   each hinge with its partial velocities (the moment about the hinge axis), plus the
//   hinge's spring and damper.
//
// The hub's rotation is prescribed, so the blades of a rotor do not load each other: each
// blade is one such system, at its own azimuth.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>

#include "rotorbeam/mbs/model.h"

namespace rotorbeam {

using SparseMatrix = Eigen::SparseMatrix<double>;

/// What drives one blade at an instant.
struct BladeDrive {
  double omega = 0;        ///< hub speed [rad/s] about +z
  double omega_dot = 0;    ///< [rad/s^2]
  double azimuth = 0;      ///< blade azimuth [rad] (hub angle + blade position): where gravity points
  double time = 0;         ///< [s], for the time functions of the external loads
  double load_factor = 1;  ///< scales gravity and the external loads (continuation)
};

/// Azimuth of blade b on the hub at hub angle 0: 2 pi b / N.
double BladeAzimuth(const Model& model, int blade);

/// Constant speed omega at t = 0, blade b's azimuth.
BladeDrive SteadyDrive(const Model& model, double omega, double load_factor = 1.0, int blade = 0);

/// Generalized coordinates -> full blade DOF vector (root node clamped, zeros).
Eigen::VectorXd ExpandToFull(const Model& model, const Eigen::VectorXd& z);

/// Loads the blade applies to the root chain at the root node, in the FFR.
struct RootLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< [N]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< [N m]
};

/// R and, as asked, its Jacobians, in the blade's coordinates z; in its extended coordinates
/// (z, s) when z has Model::extended_dofs() entries, the support's rows (the blade's loads on
/// the support's coordinates) and columns included: K = dR/dz (structural + geometric + centrifugal +
/// propeller-moment terms, hinge springs), D = dR/dz' (gyroscopic, D_ff, hinge dampers),
/// M = dR/dz''. The terms of M(z) z'' that depend on z are not differentiated in K (they
/// vanish at an equilibrium, where z'' = 0).
struct Linearization {
  SparseMatrix K, D, M;
  SparseMatrix K_elastic;  ///< d f_int / dz alone (strain energy Hessian)
  Eigen::VectorXd residual;
  Eigen::VectorXd f_internal;  ///< the internal-force part f_int of the residual
  RootLoads root_loads;
  /// [N m] the moment about the shaft that the hub's drive applies to the blade and its chain
  /// to keep the prescribed speed (the spin's row of the residual, with the sign of a load).
  double drive_torque = 0;
};
enum class Jacobians { none, stiffness, all };

Linearization EvaluateBlade(const Model& model, const Eigen::VectorXd& z,
                            const Eigen::VectorXd& zd, const Eigen::VectorXd& zdd,
                            const BladeDrive& drive, Jacobians jacobians);

/// About a static state (z' = z'' = 0). With `stiffness_only`, D and M are left empty.
Linearization Linearize(const Model& model, const Eigen::VectorXd& z, const BladeDrive& drive,
                        bool stiffness_only = false);

/// Static residual R(z, 0, 0).
Eigen::VectorXd CalcResidual(const Model& model, const Eigen::VectorXd& z,
                             const BladeDrive& drive);

/// Root loads in a static state.
RootLoads CalcRootLoads(const Model& model, const Eigen::VectorXd& z, const BladeDrive& drive);

/// Where generalized coordinate i is, for messages: "node 3, rotation y", "element 2,
/// twist rate at end B", "hinge lag".
std::string DescribeDof(const Model& model, int i);

/// The first non-finite (NaN or inf) entry of v, described; empty when all are finite.
std::string FirstNonFinite(const Model& model, const Eigen::VectorXd& v);

/// Tip results relative to the FFR: translation of the last node and the elastic twist
/// (its rotation vector along the tip element axis, paper theta_flex) [rad].
Eigen::Vector3d TipDisplacement(const Model& model, const Eigen::VectorXd& z);
double TipElasticTwist(const Model& model, const Eigen::VectorXd& z);

}  // namespace rotorbeam
