#pragma once
// The root chain of one blade (`root` in the case): a tree branch from the hub to the blade's
// floating frame of rigid offsets, rigid rotations, revolute hinges with springs and dampers,
// and rigid bodies, in relative (minimal) coordinates: one angle beta_j per hinge
// (docs/equations.md, "Multibody").
//
// The kinematics are recursive, each frame's quantities in its own components: angular
// velocity omega and acceleration alpha, origin velocity v and acceleration a (absolute,
// the hub centre fixed), gravity g, and, for each joint variable, the frame's partial
// velocity (t_j, n_j): the velocity of its origin and its angular velocity per unit rate of
// that variable (zero for a joint downstream). They are templates so that automatic
// differentiation (mbs/chain_jacobian.h) gives their derivatives by the hinge angles, rates
// and accelerations: the frame motion's terms linear in beta'' make the mass matrix rows of
// eq. (1).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "rotorbeam/math/rotation.h"
#include "rotorbeam/mbs/case.h"

namespace rotorbeam {

struct ChainHinge {
  std::string name;          ///< "flap", "lag", "pitch" (a second of a kind: "flap_2")
  std::string key_path;      ///< `root[i]`
  Eigen::Vector3d axis;      ///< signed unit axis in the hinge frame (docs/case-file.md angle signs)
  double stiffness = 0;      ///< [N m/rad]
  double damping = 0;        ///< [N m s/rad]
  double neutral = 0;        ///< [rad]
};

struct ChainBody {
  RigidBodySpec spec;
  std::string key_path;
};

struct RootChain {
  struct Step {
    enum class Kind { offset, rotate, hinge, body };
    Kind kind = Kind::offset;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();       ///< Kind::offset [m]
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< Kind::rotate
    int index = 0;                                           ///< hinge or body index
  };
  std::vector<Step> steps;
  std::vector<ChainHinge> hinges;
  std::vector<ChainBody> bodies;

  int hinge_count() const { return static_cast<int>(hinges.size()); }
};

/// The chain of `root` (validated by the reader).
RootChain MakeRootChain(const std::vector<RootStep>& root);

/// Kinematic state of one frame of the chain, in its own components.
template <typename T>
struct ChainFrame {
  Vec3<T> omega, alpha, v, a, g;
  Mat3<T> R;  ///< orientation in the blade's hub frame (frame components -> hub components)
  Vec3<T> p;  ///< origin in the blade's hub frame [m]
  /// Partial velocity of each joint variable: origin velocity t_j and angular velocity n_j
  /// per unit rate (a hinge: its axis n_j, and t_j = n_j x (0 - o_j) for a point o_j on it).
  std::vector<Vec3<T>> t, n;
};

template <typename T>
struct ChainState {
  ChainFrame<T> ffr;                  ///< the blade's floating frame (end of the chain)
  std::vector<ChainFrame<T>> bodies;  ///< the frame each rigid body is fixed in
};

/// The hub's motion for one blade: it spins at omega (rate omega_dot) about +z; the blade
/// sits at azimuth psi, which turns the inertial gravity g_inertial into hub components.
struct HubMotion {
  double omega = 0, omega_dot = 0, psi = 0;
  Eigen::Vector3d g_inertial = Eigen::Vector3d::Zero();
};

/// The chain's frames for hinge angles beta, rates beta_d and accelerations beta_dd.
template <typename T>
ChainState<T> EvaluateChain(const RootChain& chain, const HubMotion& hub,
                            const std::vector<T>& beta, const std::vector<T>& beta_d,
                            const std::vector<T>& beta_dd) {
  ChainFrame<T> f;
  f.omega = Vec3<T>(T(0), T(0), T(hub.omega));
  f.alpha = Vec3<T>(T(0), T(0), T(hub.omega_dot));
  f.v = Vec3<T>::Zero();
  f.a = Vec3<T>::Zero();
  f.g = (RotZ(hub.psi).transpose() * hub.g_inertial).cast<T>();
  f.R = Mat3<T>::Identity();
  f.p = Vec3<T>::Zero();
  f.t.assign(beta.size(), Vec3<T>::Zero());
  f.n = f.t;
  ChainState<T> out;
  // Every vector turns into the child's components by R^T.
  auto rotate = [](ChainFrame<T>* x, const Mat3<T>& R) {
    const Mat3<T> Rt = R.transpose();
    x->omega = Rt * x->omega;
    x->alpha = Rt * x->alpha;
    x->v = Rt * x->v;
    x->a = Rt * x->a;
    x->g = Rt * x->g;
    for (auto& t : x->t) t = Rt * t;
    for (auto& n : x->n) n = Rt * n;
    x->R = x->R * R;
  };
  for (const RootChain::Step& s : chain.steps) {
    switch (s.kind) {
      case RootChain::Step::Kind::offset: {
        const Vec3<T> d = s.offset.cast<T>();
        f.v += f.omega.cross(d);
        f.a += f.alpha.cross(d) + f.omega.cross(f.omega.cross(d));
        for (size_t j = 0; j < f.t.size(); ++j) f.t[j] += f.n[j].cross(d);
        f.p += f.R * d;
        break;
      }
      case RootChain::Step::Kind::rotate:
        rotate(&f, s.rotation.cast<T>());
        break;
      case RootChain::Step::Kind::hinge: {
        const Vec3<T> n = chain.hinges[s.index].axis.cast<T>();
        const T& b = beta[s.index];
        rotate(&f, RotationFromVector<T>(Vec3<T>(n * b)));
        // The axis is the same in parent and child: omega_c = omega_p + n beta',
        // alpha_c = alpha_p + omega_p x n beta' + n beta''.
        f.alpha += f.omega.cross(n * beta_d[s.index]) + n * beta_dd[s.index];
        f.omega += n * beta_d[s.index];
        f.n[s.index] = n;  // t: the origin is on the axis
        break;
      }
      case RootChain::Step::Kind::body:
        out.bodies.push_back(f);
        break;
    }
  }
  out.ffr = std::move(f);
  return out;
}

/// The pose in the blade's hub frame of the frame after chain step `step` (-1: the hub frame
/// itself) at hinge angles beta: the frames that force elements' markers are fixed in.
template <typename T>
struct FramePose {
  Mat3<T> R;  ///< frame components -> hub components
  Vec3<T> p;  ///< origin [m]
};
template <typename T>
FramePose<T> PoseAfterStep(const RootChain& chain, int step, const std::vector<T>& beta) {
  FramePose<T> f{Mat3<T>::Identity(), Vec3<T>::Zero()};
  for (int i = 0; i <= step; ++i) {
    const RootChain::Step& s = chain.steps[i];
    switch (s.kind) {
      case RootChain::Step::Kind::offset:
        f.p += f.R * s.offset.cast<T>();
        break;
      case RootChain::Step::Kind::rotate:
        f.R = f.R * s.rotation.cast<T>();
        break;
      case RootChain::Step::Kind::hinge: {
        const Vec3<T> n = chain.hinges[s.index].axis.cast<T>();
        f.R = f.R * RotationFromVector<T>(Vec3<T>(n * beta[s.index]));
        break;
      }
      case RootChain::Step::Kind::body:
        break;
    }
  }
  return f;
}

/// The number of hinges among steps 0 to `step` (-1: none): the frame after `step` moves
/// with hinges 0 to that number - 1 alone.
int HingesUpTo(const RootChain& chain, int step);

/// The pose of the blade's floating frame in the hub frame with every hinge angle zero: the
/// undeformed geometry that the model is built in and that stations by radius refer to.
struct ZeroAnglePose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< FFR components -> hub components
  Eigen::Vector3d p = Eigen::Vector3d::Zero();      ///< [m] FFR origin in the hub frame
};
ZeroAnglePose PoseAtZeroAngles(const RootChain& chain);

}  // namespace rotorbeam
