#pragma once
// Force elements between markers of one blade's bodies (docs/case-file.md, "Force
// elements"): points fixed in the hub frame or in the frame after a named root step. Each
// element is a deflection e(beta) of the hinge angles and a force law sigma(e, e'):
//   spring_damper: e = |p_to - p_from| - free length, sigma = f(e) + f_d(e'), along the line;
//   bushing: e = (R_from^T (p_to - p_from) - d_0, theta), theta the rotation vector of
//     R_from^T R_to R_0^T (of any angle up to 180 degrees), (d_0, R_0) the relative pose
//     with every hinge at zero, all in the frame of `from`; sigma = diag(k) e + diag(c) e'.
// Its virtual work -sigma . de = -sigma^T G dbeta, G = de/dbeta, gives the generalized forces
// on the hinges (docs/equations.md, "Force elements"); in the residual, as the hinge springs:
//   Q = G^T sigma,   e' = G beta',
//   dQ/dbeta  = G^T (sigma_e G + sigma_e' E) + sum_k sigma_k H_k,   E = d(e')/dbeta,
//   dQ/dbeta' = G^T sigma_e' G,
// with H_k the Hessian of e_k and row k of E equal to (H_k beta')^T. G and H_k are exact, from
// second-order forward differentiation (math/jet2.h) of e through the chain's poses.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rotorbeam/mbs/case.h"
#include "rotorbeam/mbs/force_law.h"
#include "rotorbeam/mbs/root_chain.h"

namespace rotorbeam {

struct ForceElement {
  ForceElementSpec::Type type = ForceElementSpec::Type::spring_damper;
  std::string name;
  std::string key_path;
  MarkerSpec from, to;
  /// e depends on hinges 0 to hinges - 1 alone (those that move either marker).
  int hinges = 0;
  // spring_damper
  ForceLaw elastic, damping;
  double free_length = 0.0;  ///< [m]
  // bushing
  Eigen::Matrix<double, 6, 1> stiffness = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> damping6 = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Vector3d d_0 = Eigen::Vector3d::Zero();      ///< [m] in the frame of `from`
  Eigen::Matrix3d R_0 = Eigen::Matrix3d::Identity();  ///< R_from^T R_to
};

/// The element of a validated spec on the blade's chain: the hinges it depends on, the
/// reference free length and relative pose at zero hinge angles.
ForceElement MakeForceElement(const ForceElementSpec& spec, const RootChain& chain);

struct ForceElementLoads {
  Eigen::VectorXd e, e_rate, sigma;  ///< deflection, its rate, the force law (1 or 6 each)
  Eigen::VectorXd Q;                 ///< generalized forces on hinges 0 to hinges - 1
  Eigen::MatrixXd K, D;              ///< dQ/dbeta, dQ/dbeta' (hinges x hinges), if asked
};

/// Q (and K, D with `jacobians`) at hinge angles beta and rates beta_d (all of the chain's).
ForceElementLoads EvaluateForceElement(const RootChain& chain, const ForceElement& f,
                                       const std::vector<double>& beta,
                                       const std::vector<double>& beta_d, bool jacobians);

/// The potential energy of the element's springs at hinge angles beta [J].
double ForceElementEnergy(const RootChain& chain, const ForceElement& f,
                          const std::vector<double>& beta);

}  // namespace rotorbeam
