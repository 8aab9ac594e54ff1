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
  /// The hub support's directions (`hub.support`), upstream of the hub's spin and shared by
  /// every blade; their coordinates follow the hinge angles among the joint variables.
  std::vector<SupportDirection> support;

  int hinge_count() const { return static_cast<int>(hinges.size()); }
  int support_count() const { return static_cast<int>(support.size()); }
  int joint_count() const { return hinge_count() + support_count(); }
};

/// The chain of `root` (validated by the reader) below the support's directions.
RootChain MakeRootChain(const std::vector<RootStep>& root,
                        const std::vector<SupportAxisSpec>& support = {});

/// Kinematic state of one frame of the chain, in its own components.
template <typename T>
struct ChainFrame {
  Vec3<T> omega, alpha, v, a, g;
  Mat3<T> R;  ///< orientation in the blade's hub frame (frame components -> hub components)
  Vec3<T> p;  ///< origin in the blade's hub frame [m]
  /// Partial velocity of each joint variable, then of the hub's spin psi: origin velocity t_j
  /// and angular velocity n_j per unit rate (a hinge: its axis n_j, and t_j = n_j x (0 - o_j)
  /// for a point o_j on it).
  std::vector<Vec3<T>> t, n;
};

template <typename T>
struct ChainState {
  ChainFrame<T> ffr;                  ///< the blade's floating frame (end of the chain)
  std::vector<ChainFrame<T>> bodies;  ///< the frame each rigid body is fixed in
  Vec3<T> hub_position = Vec3<T>::Zero();  ///< [m] the hub centre moved by the support, inertial
};

/// The hub's motion for one blade: it spins at omega (rate omega_dot) about +z; the blade
/// sits at azimuth psi, which turns the inertial gravity g_inertial into hub components.
struct HubMotion {
  double omega = 0, omega_dot = 0, psi = 0;
  Eigen::Vector3d g_inertial = Eigen::Vector3d::Zero();
};

/// The chain's frames for joint values beta, rates beta_d and accelerations beta_dd: the hinge
/// angles, then, if given (beta of joint_count() entries), the support's coordinates; without
/// them (hinge_count() entries) the support is at rest.
///
/// The support comes first in the kinematics: from the airframe (at rest, inertial
/// components), the translations along x, y, z, the roll and pitch rotations, then the hub's
/// prescribed spin psi about its z, then the root steps.
template <typename T>
ChainState<T> EvaluateChain(const RootChain& chain, const HubMotion& hub,
                            const std::vector<T>& beta, const std::vector<T>& beta_d,
                            const std::vector<T>& beta_dd) {
  const bool supported = static_cast<int>(beta.size()) > chain.hinge_count();
  ChainFrame<T> f;
  f.omega = Vec3<T>::Zero();
  f.alpha = Vec3<T>::Zero();
  f.v = Vec3<T>::Zero();
  f.a = Vec3<T>::Zero();
  f.g = hub.g_inertial.cast<T>();
  f.R = Mat3<T>::Identity();
  f.p = Vec3<T>::Zero();
  const size_t spin = beta.size();
  f.t.assign(spin + 1, Vec3<T>::Zero());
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
  // A revolute joint about n (fixed in parent and child) at angle b: omega_c = omega_p + n b',
  // alpha_c = alpha_p + omega_p x n b' + n b''.
  auto revolute = [&](const Vec3<T>& n, const T& b, const T& bd, const T& bdd) {
    rotate(&f, RotationFromVector<T>(Vec3<T>(n * b)));
    f.alpha += f.omega.cross(n * bd) + n * bdd;
    f.omega += n * bd;
  };
  // The origin moved by d relative to the frame, at rate d_d and acceleration d_dd in it.
  auto move = [&](const Vec3<T>& d, const Vec3<T>& d_d, const Vec3<T>& d_dd) {
    f.v += f.omega.cross(d) + d_d;
    f.a += f.alpha.cross(d) + f.omega.cross(f.omega.cross(d)) + T(2) * f.omega.cross(d_d) + d_dd;
    for (size_t j = 0; j < f.t.size(); ++j) f.t[j] += f.n[j].cross(d);
    f.p += f.R * d;
  };
  if (supported) {
    for (size_t k = 0; k < chain.support.size(); ++k) {
      const size_t j = chain.hinge_count() + k;
      const SupportDirection d = chain.support[k];
      const Vec3<T> e = SupportAxis(d).cast<T>();
      if (IsRotation(d)) {
        revolute(e, beta[j], beta_d[j], beta_dd[j]);
        f.n[j] = e;  // t: the hub centre is on the axis
      } else {
        move(Vec3<T>(e * beta[j]), Vec3<T>(e * beta_d[j]), Vec3<T>(e * beta_dd[j]));
        f.t[j] = e;
      }
    }
  }
  // The hub's spin, prescribed: a revolute joint about z without a variable of its own.
  rotate(&f, RotZ(hub.psi).cast<T>());
  const Vec3<T> z = Vec3<T>::UnitZ();
  f.alpha += f.omega.cross(z * T(hub.omega)) + z * T(hub.omega_dot);
  f.omega += z * T(hub.omega);
  f.n[spin] = z;
  out.hub_position = f.p;
  f.R = Mat3<T>::Identity();  // poses are in the hub frame
  f.p = Vec3<T>::Zero();
  for (const RootChain::Step& s : chain.steps) {
    switch (s.kind) {
      case RootChain::Step::Kind::offset:
        move(s.offset.cast<T>(), Vec3<T>::Zero(), Vec3<T>::Zero());
        break;
      case RootChain::Step::Kind::rotate:
        rotate(&f, s.rotation.cast<T>());
        break;
      case RootChain::Step::Kind::hinge: {
        const Vec3<T> n = chain.hinges[s.index].axis.cast<T>();
        revolute(n, beta[s.index], beta_d[s.index], beta_dd[s.index]);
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
