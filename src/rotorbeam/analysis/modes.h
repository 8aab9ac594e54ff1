#pragma once
// Linearized eigen-analysis about an equilibrium (docs/equations.md, "Analyses"): the first-order
// form of eq. (1), [I 0; 0 M] z' = [0 I; -K -D] z, its lowest eigenvalues by sparse
// shift-invert (Spectra), frequency, damping ratio, energy fractions and mode type.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <complex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotorbeam/math/enum_names.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {

struct EnergyFractions {
  double flap = 0, lag = 0, torsion = 0, axial = 0;
};

/// The direction of motion with the largest share of a mode's kinetic energy.
enum class ModeType { flap, lag, torsion, axial };
template <>
struct NameTable<ModeType> {
  static constexpr std::array<EnumName<ModeType>, 4> names = {{{ModeType::flap, "flap"},
                                                               {ModeType::lag, "lag"},
                                                               {ModeType::torsion, "torsion"},
                                                               {ModeType::axial, "axial"}}};
};
/// "flap", "lag", "torsion", "axial".
inline const char* ToString(ModeType type) { return NameOf(type).data(); }
/// The largest of the four fractions.
ModeType TypeOf(const EnergyFractions& f);

struct Mode {
  std::complex<double> lambda;  ///< eigenvalue [1/s]
  double frequency_hz = 0;      ///< |Im lambda| / (2 pi)
  double damping_ratio = 0;     ///< -Re lambda / |lambda| (1 for a decaying real root)
  EnergyFractions energy;
  ModeType type = ModeType::flap;  ///< the largest energy fraction's direction
  /// The blade's strain energy under 1% of the mode's potential energy: a hinge mode of a
  /// stiff blade, or a free hinge's motion at lambda = 0.
  bool rigid = false;
  /// Over the free DOFs, normalized so that the largest entry of `nodes` (a node's
  /// translation [m] or rotation [rad] in the hub frame, the hinges' motion included) is 1.
  Eigen::VectorXcd shape;
  /// The motion of each node (row i: node i, the root's 0) in the floating frame's axes at
  /// equilibrium, the hinges' rigid motion of the blade included: columns 0-2 the
  /// translation du + sum_j n_j x (x - o_j) dbeta_j [m], 3-5 the rotation
  /// dtheta + sum_j n_j dbeta_j [rad], for the shape as normalized.
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 6> nodes;
  /// shape^H M shape [kg for a translation-normalized shape, kg m^2 for a rotation or hinge
  /// angle]: the generalized (modal) mass of the normalized shape.
  double generalized_mass = 0;
  int blade = 0;                ///< which blade of the rotor
  /// Of a rotor's modes: the number of blades with this mode (identical blades at the same
  /// equilibrium have the same modes), on the first blade's mode; 0 on the others' copies.
  int multiplicity = 1;
  /// Re lambda [1/s]: the decay rate (negative) or growth rate of the mode.
  double real_part() const { return lambda.real(); }
  /// A real root (an overdamped motion, e.g. a lag hinge behind a strong damper): it decays
  /// (or grows) without oscillating.
  bool overdamped() const { return lambda.imag() == 0.0 && lambda.real() != 0.0; }
};

struct ModesResult {
  bool ok = false;
  std::string message;
  /// Sorted by frequency, then by |lambda|: the `count` lowest modes that oscillate or are
  /// free motions (lambda = 0), and besides them the overdamped roots found among them,
  /// which do not count.
  std::vector<Mode> modes;
  Eigen::SparseMatrix<double> M;  ///< the mass matrix of the linearization (for MAC)
  Eigen::SparseMatrix<double> K;  ///< its tangent stiffness (a sweep's next Newton start)
  /// No eigenvalue found (all that the eigen-solver computed, not only the modes kept) has
  /// a positive real part beyond round-off: see SolveModes.
  bool stable = true;
  std::string instability;  ///< the eigenvalue that makes it unstable, said; empty if stable
};

/// Frequencies [Hz] of the modes of one type, lowest first (overdamped roots left out).
std::vector<double> FrequenciesOfType(const ModesResult& modes, ModeType type);

/// The directions in which mode shapes and energies are split, at element e (FFR): along the
/// element axis, in the rotor plane across it (lag), and normal to both (flap).
struct SpanBasis {
  Eigen::Vector3d axial, lag, flap;
};
SpanBasis SpanBasisAt(const Model& model, int element);

/// The energy fractions (Mode::energy) of the shapes in the columns of `shapes` (over the free
/// DOFs, real or complex) of the blade `model` about its state q.
std::vector<EnergyFractions> CalcEnergyFractions(const Model& model, const Eigen::VectorXd& q,
                                                 const Eigen::MatrixXcd& shapes);

/// The `count` lowest modes of blade `blade` about its equilibrium q at rotor speed omega
/// [rad/s] that oscillate or are free motions, with the overdamped roots among them, and
/// whether that equilibrium is stable: a real positive eigenvalue (a mode of zero frequency
/// that grows: the blade diverges from a static state that is a maximum of its potential,
/// e.g. an inverted hinge) or a complex one with a positive real part (flutter) makes it
/// unstable.
ModesResult SolveModes(const Model& model, const Eigen::VectorXd& q, double omega, int count,
                       int blade = 0);

/// The rotor's modes: with the hub's rotation prescribed the blades are uncoupled, so the
/// rotor's modes are each blade's (`count` per blade, about its equilibrium q[b]), merged and
/// sorted by frequency; N identical blades give N copies of each frequency, the first
/// blade's with the `multiplicity` N, the others' 0.
ModesResult SolveRotorModes(const Model& model, const std::vector<Eigen::VectorXd>& q,
                            double omega, int count);

}  // namespace rotorbeam
