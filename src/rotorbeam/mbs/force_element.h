#pragma once
// Force elements between markers of one blade's bodies (docs/case-file.md, "Force
// elements"): points fixed in the hub frame or in the frame after a named root step, or
// points of a blade section. Each element is a deflection e(x) of its variables x (the
// hinge angles that move its markers and, for a marker on the blade, the 16 DOFs of the
// element it is on) and a force law sigma(e, e'):
//   spring_damper: e = |p_to - p_from| - free length, sigma = f(e) + f_d(e'), along the line;
//   bushing: e = (R_from^T (p_to - p_from) - d_0, theta), theta the rotation vector of
//     R_from^T R_to R_0^T (of any angle up to 180 degrees), (d_0, R_0) the relative pose
//     with every hinge at zero and the blade undeformed, all in the frame of `from`;
//     sigma = diag(k) e + diag(c) e'.
// A blade marker is the section point at the offset c = (0, xi, eta) of its reference point:
// u = X + S_tra q + R(S_rot q) R_0 c in the floating frame (eq. 2's fields, the section
// turned by T(r_I) as the inertia terms turn it), and the floating frame's pose follows from
// the hinge angles.
// Its virtual work -sigma . de = -sigma^T G dx, G = de/dx, gives the generalized forces (docs/
// equations.md, "Force elements"); in the residual, as the hinge springs:
//   Q = G^T sigma,   e' = G x',
//   dQ/dx  = G^T (sigma_e G + sigma_e' E) + sum_k sigma_k H_k,   E = d(e')/dx,
//   dQ/dx' = G^T sigma_e' G,
// with H_k the Hessian of e_k and row k of E equal to (H_k x')^T. G and H_k are exact, from
// second-order forward differentiation (math/jet2.h) of e through the chain's poses.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rotorbeam/beam/beam_element.h"
#include "rotorbeam/mbs/case.h"
#include "rotorbeam/mbs/force_law.h"
#include "rotorbeam/mbs/root_chain.h"

namespace rotorbeam {

/// A marker resolved on the blade's model.
struct Marker {
  MarkerSpec::Body body = MarkerSpec::Body::hub;
  int root_step = -1;                               ///< chain: the frame after this step
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< hub, chain: in that frame [m]
  // blade: the section point
  int element = -1;                                 ///< the element it is on
  Eigen::Vector3d X = Eigen::Vector3d::Zero();      ///< its reference point, undeformed (FFR) [m]
  Eigen::Matrix3d R_0 = Eigen::Matrix3d::Identity();  ///< the section frame in the FFR
  ShapeMatrix S = ShapeMatrix::Zero();              ///< S_tra, S_rot at the point
  Eigen::Vector3d c = Eigen::Vector3d::Zero();      ///< (0, xi, eta): the section offset [m]
  bool on_blade() const { return body == MarkerSpec::Body::blade; }
};

struct ForceElement {
  ForceElementSpec::Type type = ForceElementSpec::Type::spring_damper;
  std::string name;
  std::string key_path;
  Marker from, to;
  /// e depends on hinges 0 to hinges - 1 (those that move either marker; all of them for a
  /// marker on the blade) and on the element DOFs of blade markers.
  int hinges = 0;
  // spring_damper
  ForceLaw elastic, damping;
  double free_length = 0.0;  ///< [m]
  // bushing
  Eigen::Matrix<double, 6, 1> stiffness = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> damping6 = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Vector3d d_0 = Eigen::Vector3d::Zero();      ///< [m] in the frame of `from`
  Eigen::Matrix3d R_0 = Eigen::Matrix3d::Identity();  ///< R_from^T R_to

  /// The variables x: hinge angles 0 to hinges - 1, then the 16 DOFs of `from`'s element if
  /// it is on the blade, then those of `to`'s.
  int variable_count() const {
    return hinges + kElementDofs * (from.on_blade() + to.on_blade());
  }
};

/// The hinges that move a marker's body: hinges 0 to this number - 1 (all of them for the
/// blade, whose floating frame is the chain's last).
int HingesMoving(const RootChain& chain, MarkerSpec::Body body, int root_step);

/// Whether a hinge or the blade's elasticity lies between two markers: otherwise they keep
/// their distance and pose, and an element between them does nothing.
bool MarkersMoveApart(const RootChain& chain, const MarkerSpec& a, const MarkerSpec& b);

/// The element of a validated spec with its markers resolved (a blade marker by the model
/// builder): the hinges it depends on, the free length `reference` and the relative pose
/// with every hinge at zero and the blade undeformed. A spring_damper whose markers coincide
/// there is refused (InputError naming `source` and the key path).
ForceElement MakeForceElement(const ForceElementSpec& spec, const RootChain& chain,
                              const Marker& from, const Marker& to, const std::string& source);

struct ForceElementLoads {
  Eigen::VectorXd e, e_rate, sigma;  ///< deflection, its rate, the force law (1 or 6 each)
  Eigen::VectorXd Q;                 ///< generalized forces on the variables
  Eigen::MatrixXd K, D;              ///< dQ/dx, dQ/dx', if asked
};

/// Q (and K, D with `jacobians`) at the variables x and their rates x_d.
ForceElementLoads EvaluateForceElement(const RootChain& chain, const ForceElement& f,
                                       const Eigen::VectorXd& x, const Eigen::VectorXd& x_d,
                                       bool jacobians);

/// The potential energy of the element's springs at the variables x [J].
double ForceElementEnergy(const RootChain& chain, const ForceElement& f, const Eigen::VectorXd& x);

}  // namespace rotorbeam
