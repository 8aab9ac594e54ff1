#pragma once
// A modal reduced model of the rotor about its equilibrium, for real-time use (`simulate
// --model modal`; docs/performance.md). Per blade, the linearization of R(z, z', z'', t) = 0
// (blade_system.h) about the equilibrium z_eq at the constant speed omega,
//
//   M dz'' + D dz' + K dz = -R(z_eq, 0, 0, t),                                       (1)
//
// is projected onto the N lowest undamped modes Phi of (K_s, M), K_s = (K + K^T)/2, with
// z = z_eq + Phi q and Phi^T M Phi = I:
//
//   M_q q'' + D_q q' + K_q q = f(t),  M_q = Phi^T M Phi, D_q = Phi^T D Phi, K_q = Phi^T K Phi,
//   f(t) = -Phi^T R(z_eq, 0, 0, t) = f_0 + G g_H(t) + L c(t).                          (2)
//
// R is affine in the gravity's hub components g_H (which turn with the blade's azimuth:
// g_H = R_z(psi)^T g_inertial) and in the external loads' time factors c_i (eq. 16), so (2)
// is exact at z_eq: gravity's 1/rev forcing and every load history are kept. M, D, K are those
// of the equilibrium (gyroscopic terms, D_ff and the hinge dampers in D); what changes of
// gravity and loads do to the stiffness is of second order and dropped, as are all terms of
// second order in q (large deflections) and any change of speed.
//
// Outputs, all to the order of the model: the tip results and hinge angles are linear in z;
// the root loads are linearized in (q, q', q'') by central differences and affine in g_H and
// c; each energy is its second-order Taylor expansion about z_eq (see ModalBlade).

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "rotorbeam/analysis/equilibrium.h"
#include "rotorbeam/analysis/simulation.h"

namespace rotorbeam {

struct ModalOptions {
  int modes = 10;  ///< N per blade, 1 ... the blade's generalized coordinates
  EquilibriumOptions equilibrium;
};

/// c + g^T x + 1/2 x^T H x (H symmetric).
struct QuadraticForm {
  double c = 0;
  Eigen::VectorXd g;
  Eigen::MatrixXd H;
  double operator()(const Eigen::VectorXd& x) const { return c + g.dot(x) + 0.5 * x.dot(H * x); }
};

/// One blade's reduced model. Outputs y = y_0 + Y_z q + Y_v q' + Y_a q'' + Y_g g_H + Y_c c.
struct ModalBlade {
  Eigen::VectorXd z_eq;            ///< the equilibrium [m, rad]
  Eigen::MatrixXd Phi;             ///< n x N, M-orthonormal
  Eigen::VectorXd frequency_hz;    ///< of the undamped modes, sqrt(lambda) / (2 pi)
  Eigen::MatrixXd M, D, K;         ///< N x N, eq. (2)
  Eigen::VectorXd f0;              ///< eq. (2): the forcing without gravity and loads
  Eigen::MatrixXd G;               ///< N x 3, per hub component of gravity [per m/s^2]
  Eigen::MatrixXd L;               ///< N x loads, per unit time factor
  /// Tip (ux, uy, uz, elastic twist) and hinge angles: linear in z (the tip node's DOFs).
  Eigen::VectorXd tip_0, hinges_0;
  Eigen::MatrixXd Tip, Hinges;     ///< 4 x N, hinges x N
  /// Root (force, moment) and the drive torque: the equilibrium's derivatives, central
  /// differences.
  Eigen::VectorXd root_0;          ///< 7, without gravity and loads
  Eigen::MatrixXd Root_z, Root_v, Root_a, Root_g, Root_c;  ///< 7 x (N, N, N, 3, loads)
  /// Energies to second order in (q, q'):
  ///   strain  U_eq + (Phi^T f_int) q + 1/2 q^T (Phi^T K_elastic Phi) q;
  ///   springs exact (quadratic in the hinge angles);
  ///   gravity sum_k g_H,k V_k(q), V_k with gradient -G_k and the Hessian of R's gravity part;
  ///   transport T0: gradient Phi^T Q_c (Q_c = f_int + springs - R without gravity and loads,
  ///     the centrifugal loads), Hessian from the same split of K;
  ///   relative T2 = 1/2 q'^T M_q q';  absolute T = T2 + T0 + q'^T (p + P q), the cross term
  ///     T1 by central differences of CalcBladeEnergy (T1 is linear in z').
  QuadraticForm strain, transport;
  QuadraticForm gravity[3];
  Eigen::VectorXd cross_p;
  Eigen::MatrixXd cross_P;
};

struct ModalModel {
  bool ok = false;
  std::string message;  ///< why it could not be built (no equilibrium, no modes)
  double omega = 0;     ///< [rad/s]
  int modes = 0;
  std::vector<ModalBlade> blades;
  int equilibrium_iterations = 0;  ///< Newton iterations of the blades' equilibria
};

/// The requests a reduced model cannot serve, as input errors (mbs/input_error.h: exit 2 in
/// the CLI, InputError in Python) naming the case's key or the option: a varying
/// `rotor.omega_profile`, a start other than the equilibrium (`--from`), more modes than a
/// blade has generalized coordinates (`--modal-modes`).
void CheckModalRequest(const Case& c, const Model& model, bool from_equilibrium, int modes);

/// Builds the reduced model of every blade at the rotor's constant speed (`rotor.omega`;
/// the blades are identical and share one model when gravity has no component in the rotor
/// plane). Throws std::invalid_argument for a varying `rotor.omega_profile` or a mode count
/// outside 1 ... free_dofs(); a failed equilibrium or eigen-solution is a status.
ModalModel BuildModalModel(const Model& model, const ModalOptions& options);

/// Blade `blade`'s outputs at time t [s] from its modal coordinates q, rates v and
/// accelerations a: what SimulateModal gives the sink.
BladeSample CalcModalSample(const Model& model, const ModalBlade& mb, int blade, double t,
                            const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                            const Eigen::VectorXd& a);

/// Integrates eq. (2) of every blade from its equilibrium (q = q' = 0) with the
/// generalized-alpha method of Simulate (the same parameters from options.rho_inf, the same
/// steps dt / substeps); the iteration matrix M_q + gamma' D_q + beta' K_q is inverted once.
/// The samples are those of Simulate, rebuilt from z = z_eq + Phi q. Throws
/// std::invalid_argument when options.from_equilibrium is false.
SimulationResult SimulateModal(const Model& model, const ModalModel& modal,
                               const SimulationOptions& options,
                               const std::function<void(const SimulationSample&)>& sink,
                               const std::function<bool()>& keep_going = {});

}  // namespace rotorbeam
