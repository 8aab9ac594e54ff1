#pragma once
// Cases built in code for the tests: a uniform straight beam, and a general blade that
// exercises every term (twist, a swept and coned polyline axis, all section offsets, root
// offset/pitch/cone, a point mass, gravity).

#include "rotorbeam/mbs/case.h"

namespace rotorbeam::testing {

struct UniformBeam {
  double length = 1.0;     ///< [m]
  double I00 = 1.0;        ///< [kg/m]
  double EA = 1.0e8;       ///< [N]
  double EI_flap = 1.0e4;  ///< [N m^2]
  double EI_lag = 1.0e5;   ///< [N m^2]
  double GJ = 1.0e4;       ///< [N m^2]
  double I20 = 1.0e-3;     ///< [kg m] chordwise second moment
  double I02 = 1.0e-4;     ///< [kg m]
  int elements = 20;
};

/// A slender beam (rotary inertia negligible, I02/(I00 L^2) = 1e-10) for the classical
/// cantilever checks.
inline UniformBeam SlenderCantilever(int elements) {
  UniformBeam b;
  b.length = 2.0;
  b.I00 = 3.0;
  b.EA = 4.0e8;
  b.EI_flap = 1.0e4;
  b.EI_lag = 9.0e4;
  b.GJ = 2.0e4;
  b.I20 = b.I02 = 1.2e-9;
  b.elements = elements;
  return b;
}

/// The nondimensional rotating cantilever: L = m = EI_flap = 1, so that rotor speed and flap
/// frequencies [rad/s] are lambda and omega_bar; stiff in lag, axially and in torsion.
inline UniformBeam NondimensionalCantilever(int elements) {
  UniformBeam b;
  b.length = b.I00 = b.EI_flap = 1.0;
  b.EI_lag = 1.0e3;
  b.EA = 1.0e8;
  b.GJ = 1.0e3;
  b.I20 = b.I02 = 1e-9;
  b.elements = elements;
  return b;
}

inline SectionStation UniformStation(const UniformBeam& b, double s) {
  SectionStation st;
  st.s = s;
  st.I00 = b.I00;
  st.I20 = b.I20;
  st.I02 = b.I02;
  st.EA = b.EA;
  st.EI_flap = b.EI_flap;
  st.EI_lag = b.EI_lag;
  st.GJ = b.GJ;
  return st;
}

inline Case UniformBeamCase(const UniformBeam& b, double omega = 0.0) {
  Case c;
  c.name = "uniform-beam";
  c.rotor.omega = omega;
  c.blade.axis = {{Eigen::Vector3d::Zero(), 0.0}, {Eigen::Vector3d(b.length, 0, 0), 0.0}};
  c.blade.sections = {UniformStation(b, 0.0), UniformStation(b, b.length)};
  c.blade.mesh.elements = b.elements;
  return c;
}

inline Case GeneralBladeCase(double omega = 40.0) {
  Case c;
  c.name = "general-blade";
  c.rotor.omega = omega;
  c.rotor.gravity = Eigen::Vector3d(0, 0, -9.81);
  RootStep off;
  off.kind = RootStep::Kind::offset;
  off.offset = Eigen::Vector3d(0.3, 0.0, 0.0);
  RootStep pitch;
  pitch.kind = RootStep::Kind::rotate;
  pitch.rotate = RotateAxis::pitch;
  pitch.angle_deg = 8.0;
  RootStep cone;
  cone.kind = RootStep::Kind::rotate;
  cone.rotate = RotateAxis::cone;
  cone.angle_deg = 3.0;
  c.root = {off, cone, pitch};
  // straight inboard, then a swept-back and drooped tip
  c.blade.axis = {{Eigen::Vector3d(0, 0, 0), 4.0},
                  {Eigen::Vector3d(1.6, 0, 0), -4.0},
                  {Eigen::Vector3d(2.0, -0.08, -0.02), -6.0}};
  const double length = 1.6 + Eigen::Vector3d(0.4, -0.08, -0.02).norm();
  auto station = [](double s, double scale) {
    SectionStation st;
    st.s = s;
    st.I00 = 6.0 * scale;
    st.I10 = 0.03 * scale;
    st.I01 = -0.004 * scale;
    st.I20 = 0.02 * scale;
    st.I02 = 0.0015 * scale;
    st.I11 = 0.0002 * scale;
    st.EA = 2.0e8 * scale;
    st.EI_flap = 4.0e4 * scale;
    st.EI_lag = 8.0e5 * scale;
    st.EI_cross = 2.0e3 * scale;
    st.GJ = 3.0e4 * scale;
    st.tension_center = Eigen::Vector2d(0.01, -0.002);
    st.shear_center = Eigen::Vector2d(-0.008, 0.001);
    st.EA_polar = 2.0e5 * scale;
    return st;
  };
  // a jump in the properties at s = 1.0
  c.blade.sections = {station(0.0, 1.2), station(1.0, 1.0), station(1.0, 0.8),
                      station(length, 0.6)};
  c.blade.point_masses = {{1.9, 0.4, Eigen::Vector3d(0.0, 0.02, 0.0)}};
  c.blade.mesh.elements = 12;
  return c;
}

inline RootStep Hinge(HingeAxis axis, double stiffness = 0.0, double damping = 0.0,
                      double neutral_deg = 0.0) {
  RootStep h;
  h.kind = RootStep::Kind::hinge;
  h.hinge = axis;
  h.stiffness = stiffness;
  h.damping = damping;
  h.neutral_deg = neutral_deg;
  return h;
}

/// A force element's marker at `point` of the frame after root step `root_step` (-1: the hub).
inline MarkerSpec AtFrame(int root_step, const Eigen::Vector3d& point) {
  MarkerSpec m;
  m.body = root_step < 0 ? MarkerSpec::Body::hub : MarkerSpec::Body::chain;
  m.root_step = root_step;
  m.point = point;
  return m;
}

/// A marker on the blade section at arc length s, offset (xi, eta).
inline MarkerSpec OnBlade(double s, double xi = 0.0, double eta = 0.0) {
  MarkerSpec m;
  m.body = MarkerSpec::Body::blade;
  m.s = s;
  m.offset = Eigen::Vector2d(xi, eta);
  return m;
}

inline RootStep Offset(double x, double y = 0.0, double z = 0.0) {
  RootStep o;
  o.kind = RootStep::Kind::offset;
  o.offset = Eigen::Vector3d(x, y, z);
  return o;
}

/// The general blade on a full root chain: offset, flap hinge with a spring, offset, lag
/// hinge with spring and damper, a rigid body (the hub-side bearing), pitch hinge with a
/// spring (the pitch link), then the general blade's own cone and pitch; structural damping.
inline Case ArticulatedBladeCase(double omega = 40.0) {
  Case c = GeneralBladeCase(omega);
  RootStep body;
  body.kind = RootStep::Kind::rigid_body;
  body.rigid_body.mass = 2.0;
  body.rigid_body.cg = Eigen::Vector3d(0.05, 0.01, -0.005);
  body.rigid_body.inertia << 0.01, 0.001, 0.0, 0.001, 0.02, 0.0, 0.0, 0.0, 0.015;
  const std::vector<RootStep> own = c.root;
  c.root = {Offset(0.2),
            Hinge(HingeAxis::flap, 2.0e4, 0.0, 2.0),
            Offset(0.05, 0.01, 0.0),
            Hinge(HingeAxis::lag, 5.0e4, 300.0),
            body,
            Hinge(HingeAxis::pitch, 8.0e3, 0.0, 1.0)};
  c.root.insert(c.root.end(), own.begin() + 1, own.end());  // the cone and pitch rotations
  c.model.structural_damping.type = StructuralDampingSpec::Type::stiffness_proportional;
  c.model.structural_damping.beta = 2.0e-4;
  return c;
}

/// A uniform blade from a hinge at e R to the tip R (R = 5 m, e = 0.05, 10 kg/m) on a flap
/// and a lag hinge with springs, so stiff that it moves as a rigid body in its hinge modes
/// (its first elastic mode is ~3000 times higher: the hinge frequencies move by ~1e-7).
struct RigidArticulated {
  static constexpr double R = 5.0, e = 0.05, mass = 10.0;
  /// The blade's inertia about the hinge, m (R - e R)^3 / 3 [kg m^2].
  static double HingeInertia() { return mass * (R * (1 - e)) * (R * (1 - e)) * (R * (1 - e)) / 3; }
};

inline Case RigidArticulatedCase(double omega, double k_flap, double k_lag) {
  UniformBeam b;
  b.length = RigidArticulated::R * (1 - RigidArticulated::e);
  b.I00 = RigidArticulated::mass;
  b.EA = 1e12;
  b.EI_flap = b.EI_lag = 1e10;
  b.GJ = 1e8;
  b.I20 = b.I02 = 1e-3;
  b.elements = 8;
  Case c = UniformBeamCase(b, omega);
  c.root = {Offset(RigidArticulated::e * RigidArticulated::R), Hinge(HingeAxis::flap, k_flap),
            Hinge(HingeAxis::lag, k_lag)};
  return c;
}

}  // namespace rotorbeam::testing
