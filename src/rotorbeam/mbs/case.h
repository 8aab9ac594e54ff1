#pragma once
// Case: the plain data of one case file (docs/case-file.md), validated by the reader.
// Units are SI; angles are kept in degrees exactly as entered (keys ending in _deg).

#include <Eigen/Core>
#include <array>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "rotorbeam/ffr/shape_function_choice.h"
#include "rotorbeam/math/enum_names.h"
#include "rotorbeam/section/section_station.h"

namespace rotorbeam {

/// Hub speed law for `simulate` (`rotor.omega_profile`).
struct OmegaProfile {
  enum class Type { constant, smooth_ramp, table };
  Type type = Type::constant;
  double omega = 0.0;     ///< W [rad/s], final speed of the smooth ramp
  double duration = 0.0;  ///< T [s], ramp time
  std::vector<std::pair<double, double>> table;  ///< (t [s], omega [rad/s]) for Type::table
};

template <>
struct NameTable<OmegaProfile::Type> {  // constant: no omega_profile
  static constexpr std::array<EnumName<OmegaProfile::Type>, 2> names = {
      {{OmegaProfile::Type::smooth_ramp, "smooth_ramp"}, {OmegaProfile::Type::table, "table"}}};
};

struct Rotor {
  double omega = 0.0;  ///< [rad/s] default speed for equilibrium/modes/simulate
  int blades = 1;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< [m/s^2] in the inertial frame
  OmegaProfile omega_profile;
};

/// A direction the hub moves in on the airframe (`hub.support`), in the non-rotating frame:
/// translations along the inertial x, y, z, then rotations through the hub centre about x
/// (roll) and about the rolled y (pitch).
enum class SupportDirection { x, y, z, roll, pitch };

template <>
struct NameTable<SupportDirection> {
  static constexpr std::array<EnumName<SupportDirection>, 5> names = {
      {{SupportDirection::x, "x"},
       {SupportDirection::y, "y"},
       {SupportDirection::z, "z"},
       {SupportDirection::roll, "roll"},
       {SupportDirection::pitch, "pitch"}}};
};

/// One direction of the hub's support: a mass (or moment of inertia) on a spring and a
/// damper to the airframe. The mass is the support's alone: the blades bring their own.
struct SupportAxisSpec {
  SupportDirection direction = SupportDirection::x;
  double inertia = 0.0;    ///< [kg] along x, y, z; [kg m^2] about roll, pitch
  double stiffness = 0.0;  ///< [N/m] or [N m/rad]
  double damping = 0.0;    ///< [N s/m] or [N m s/rad]
};

/// Whether a support direction turns (roll, pitch) rather than slides (x, y, z).
constexpr bool IsRotation(SupportDirection d) {
  return d == SupportDirection::roll || d == SupportDirection::pitch;
}

/// The airframe axis a support direction slides along or turns about: x (x, roll), y (y,
/// pitch: about the rolled y) or z.
inline Eigen::Vector3d SupportAxis(SupportDirection d) {
  return d == SupportDirection::x || d == SupportDirection::roll    ? Eigen::Vector3d::UnitX()
         : d == SupportDirection::y || d == SupportDirection::pitch ? Eigen::Vector3d::UnitY()
                                                                    : Eigen::Vector3d::UnitZ();
}

/// A support coordinate as results name it, with its unit ("x_m", "roll_deg"), and the factor
/// from its value [m, rad] to that unit.
inline std::string SupportCoordinateName(SupportDirection d) {
  return std::string(NameOf(d)) + (IsRotation(d) ? "_deg" : "_m");
}
constexpr double SupportCoordinateFactor(SupportDirection d) {
  return IsRotation(d) ? 180.0 / std::numbers::pi : 1.0;
}

enum class HingeAxis { flap, lag, pitch };     ///< revolute about current y, z, x
enum class RotateAxis { pitch, cone, sweep };  ///< rigid rotation (docs/case-file.md signs)

template <>
struct NameTable<HingeAxis> {
  static constexpr std::array<EnumName<HingeAxis>, 3> names = {
      {{HingeAxis::flap, "flap"}, {HingeAxis::lag, "lag"}, {HingeAxis::pitch, "pitch"}}};
};
template <>
struct NameTable<RotateAxis> {
  static constexpr std::array<EnumName<RotateAxis>, 3> names = {
      {{RotateAxis::pitch, "pitch"}, {RotateAxis::cone, "cone"}, {RotateAxis::sweep, "sweep"}}};
};

struct RigidBodySpec {
  double mass = 0.0;                                   ///< [kg]
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();        ///< [m] in the current chain frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   ///< [kg m^2] about the cg
};

/// One step of the chain from the hub to the blade root (`root[i]`), applied in order.
struct RootStep {
  enum class Kind { offset, hinge, rotate, rigid_body };
  Kind kind = Kind::offset;
  std::string name;  ///< optional: markers name the frame after this step by it
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< Kind::offset [m]
  HingeAxis hinge = HingeAxis::flap;                 ///< Kind::hinge
  double stiffness = 0.0;                            ///< [N m/rad]
  double damping = 0.0;                              ///< [N m s/rad]
  double neutral_deg = 0.0;
  RotateAxis rotate = RotateAxis::pitch;             ///< Kind::rotate
  double angle_deg = 0.0;
  RigidBodySpec rigid_body;                          ///< Kind::rigid_body
};

/// A point of the polyline reference axis, in the blade-root frame.
struct AxisPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m]
  double twist_deg = 0.0;
};

struct PointMass {
  double s = 0.0;     ///< [m] arc length
  double mass = 0.0;  ///< [kg]
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< (zeta, xi, eta) in the section frame
};

/// How an external load varies in time (`blade.loads[i].time`): a factor on its force and
/// moment. Static analyses take the factor at t = 0.
struct TimeFunction {
  enum class Type { constant, step, pulse, table };
  Type type = Type::constant;
  double start = 0.0;     ///< [s] step and pulse: the factor is 1 from here on
  double duration = 0.0;  ///< [s] pulse: ... for this long, then 0 again
  std::vector<std::pair<double, double>> table;  ///< (t [s], factor), linear, held outside
};

template <>
struct NameTable<TimeFunction::Type> {
  static constexpr std::array<EnumName<TimeFunction::Type>, 4> names = {
      {{TimeFunction::Type::constant, "constant"},
       {TimeFunction::Type::step, "step"},
       {TimeFunction::Type::pulse, "pulse"},
       {TimeFunction::Type::table, "table"}}};
};

/// An external force and moment at a station of the blade (paper eq. 16), FFR components.
struct ExternalLoad {
  double s = 0.0;  ///< [m] arc length
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< [N]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< [N m]
  TimeFunction time;
};

struct MeshSpec {
  int elements = 0;             ///< uniform elements, or 0 when nodes_s is given
  std::vector<double> nodes_s;  ///< explicit node arc lengths
};

struct BladeSpec {
  std::vector<AxisPoint> axis;
  std::vector<SectionStation> sections;
  std::vector<PointMass> point_masses;
  std::vector<ExternalLoad> loads;
  MeshSpec mesh;
};

/// Structural damping D_ff of eq. (1) (`model.structural_damping`); the paper uses none.
struct StructuralDampingSpec {
  enum class Type { none, stiffness_proportional, modal };
  Type type = Type::none;
  double beta = 0.0;           ///< [s] stiffness_proportional: D_ff = beta K_ff(0)
  std::vector<double> ratios;  ///< modal: damping ratios of the lowest clamped modes at rest
};

template <>
struct NameTable<StructuralDampingSpec::Type> {
  static constexpr std::array<EnumName<StructuralDampingSpec::Type>, 3> names = {
      {{StructuralDampingSpec::Type::none, "none"},
       {StructuralDampingSpec::Type::stiffness_proportional, "stiffness_proportional"},
       {StructuralDampingSpec::Type::modal, "modal"}}};
};

struct ModelOptions {
  ShapeFunctions shape_functions = ShapeFunctions::complemented;
  bool geometric_stiffness = true;
  StructuralDampingSpec structural_damping;
};

/// A file a case was read from and its SHA-256 (64 lowercase hex digits), so that a result
/// can be traced to its input (io/provenance.h).
struct CaseInput {
  std::string file;    ///< the case file as given; a section table as the case names it
  std::string sha256;  ///< of the file's bytes (of the text for a case read from a string)
};

/// A point fixed in a body (`force_elements[i].from`, `.to`): in the hub frame H, or in the
/// frame after a named root step, in that frame's components; or a point of a blade section.
struct MarkerSpec {
  enum class Body { hub, chain, blade };
  Body body = Body::hub;
  int root_step = -1;  ///< Body::chain: the named root step
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< hub, chain: the point [m]
  double s = 0.0;                                   ///< blade: arc length of the section [m]
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  ///< blade: (xi, eta) in the section [m]
};

/// A force law of a spring_damper: linear (force = coefficient * x) or a piecewise-linear
/// table of (x, force), extrapolated linearly beyond its ends.
struct ForceLawSpec {
  double coefficient = 0.0;                      ///< [N/m] or [N s/m]
  std::vector<std::pair<double, double>> table;  ///< (x, force [N]); empty: linear
};

/// A force element between two markers (`force_elements[i]`), one per blade.
struct ForceElementSpec {
  enum class Type { spring_damper, bushing };
  Type type = Type::spring_damper;
  std::string name;
  std::string key_path;  ///< `force_elements[i]`
  MarkerSpec from, to;
  // spring_damper: force along the line from `from` to `to`
  ForceLawSpec elastic;  ///< of the elongation [m]: stiffness or force_table
  ForceLawSpec damping;  ///< of the elongation rate [m/s]: damping or damping_table
  bool free_length_reference = true;  ///< the distance of the markers with every hinge at 0
  double free_length = 0.0;           ///< [m] otherwise
  // bushing: (translation, rotation) of `to` relative to `from`, in `from`'s frame
  Eigen::Matrix<double, 6, 1> stiffness = Eigen::Matrix<double, 6, 1>::Zero();  ///< N/m, N m/rad
  Eigen::Matrix<double, 6, 1> damping6 = Eigen::Matrix<double, 6, 1>::Zero();   ///< N s/m, N m s/rad
};

template <>
struct NameTable<ForceElementSpec::Type> {
  static constexpr std::array<EnumName<ForceElementSpec::Type>, 2> names = {
      {{ForceElementSpec::Type::spring_damper, "spring_damper"},
       {ForceElementSpec::Type::bushing, "bushing"}}};
};

/// A departure of one blade from the common one (`rotor.blade_changes[i]`): values set at key
/// paths of the case, as its messages print them (`root[2].damping`, `blade.sections[*].GJ`).
struct BladeChange {
  int blade = 0;  ///< 0-based
  /// (key path, the value as YAML text) in the order given
  std::vector<std::pair<std::string, std::string>> set;
};

struct Case {
  std::string name;
  std::string source;  ///< file name the case was read from (for messages)
  std::vector<CaseInput> inputs;  ///< the case file, then its blade.sections_file if any
  Rotor rotor;
  std::vector<RootStep> root;
  BladeSpec blade;
  std::vector<ForceElementSpec> force_elements;
  /// `hub.support`: the directions given, in the order x, y, z, roll, pitch; empty: the hub
  /// is fixed and each blade is a system of its own.
  std::vector<SupportAxisSpec> support;
  ModelOptions model;
  /// `rotor.blade_changes`, and for each the case of its blade: this one with the changes
  /// applied (and no blade changes of its own).
  std::vector<BladeChange> blade_changes;
  std::vector<Case> changed_blades;
};

/// Blade b's case (0-based): the case itself, or that of its blade change with what is
/// common to the rotor taken from the case (rotor, hub support, model options, name, source
/// and input files): a command line's --omega changes the case's rotor, and every blade's.
inline Case BladeCase(const Case& c, int blade) {
  for (std::size_t i = 0; i < c.blade_changes.size(); ++i) {
    if (c.blade_changes[i].blade != blade) continue;
    Case out = c.changed_blades[i];
    out.name = c.name;
    out.source = c.source;
    out.inputs = c.inputs;
    out.rotor = c.rotor;
    out.support = c.support;
    out.model = c.model;
    return out;
  }
  Case out = c;
  out.blade_changes.clear();
  out.changed_blades.clear();
  return out;
}

}  // namespace rotorbeam
