#pragma once
// The root chain's frames (root_chain.h) with the first derivatives of their motion and of
// their joints' partial velocities by the chain variables x = (beta, beta', beta''), 3 per
// joint variable (the hinges, and the support's coordinates where beta has them):
// what the assembly needs to carry eq. (1)'s terms through the frame motion to the hinges.
// Forward automatic differentiation, one direction per pass with a dual number of fixed size:
// any number of hinges, and no heap allocation per operation.

#include <Eigen/Core>
#include <vector>

#include "rotorbeam/ffr/frame_motion.h"
#include "rotorbeam/mbs/root_chain.h"

namespace rotorbeam {

/// One frame of the chain, its quantities in its own components.
struct FrameJacobian {
  FrameMotion m;  ///< origin acceleration a, omega, alpha, gravity g
  /// d(a, omega, alpha, g)/dx: 12 x 3 NJ, columns beta_j at j, beta'_j at NJ + j, beta''_j
  /// at 2 NJ + j.
  Eigen::Matrix<double, 12, Eigen::Dynamic> dm;
  /// Partial velocity of each joint variable (root_chain.h): origin velocity t_j [m] and
  /// angular velocity n_j per unit rate.
  std::vector<Eigen::Vector3d> t, n;
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> dt, dn;  ///< their d/dx
};

struct ChainJacobian {
  FrameJacobian ffr;                  ///< the blade's floating frame
  std::vector<FrameJacobian> bodies;  ///< the frame of each rigid body
};

/// The chain's frames at hinge angles beta, rates beta_d and accelerations beta_dd; with
/// `derivatives` false the d/dx matrices have no columns.
ChainJacobian EvaluateChainJacobian(const RootChain& chain, const HubMotion& hub,
                                    const std::vector<double>& beta,
                                    const std::vector<double>& beta_d,
                                    const std::vector<double>& beta_dd, bool derivatives);

}  // namespace rotorbeam
