#pragma once
// Linearized eigen-analysis about an equilibrium (DESIGN.md "Analyses"): the first-order
// form of eq. (1), [I 0; 0 M] z' = [0 I; -K -D] z, its lowest eigenvalues by sparse
// shift-invert (Spectra), frequency, damping ratio, energy fractions and mode type.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <complex>
#include <string>
#include <vector>

#include "rotorbeam/mbs/model.h"

namespace rotorbeam {

struct EnergyFractions {
  double flap = 0, lag = 0, torsion = 0, axial = 0;
};

struct Mode {
  std::complex<double> lambda;  ///< eigenvalue [1/s]
  double frequency_hz = 0;      ///< |Im lambda| / (2 pi)
  double damping_ratio = 0;     ///< -Re lambda / |lambda|
  EnergyFractions energy;
  std::string type;             ///< flap | lag | torsion | axial | rigid
  Eigen::VectorXcd shape;       ///< free DOFs; largest nodal translation or rotation = 1
  int blade = 0;                ///< which blade of the rotor
};

struct ModesResult {
  bool ok = false;
  std::string message;
  std::vector<Mode> modes;  ///< sorted by frequency
  Eigen::SparseMatrix<double> M;  ///< the mass matrix of the linearization (for MAC)
  Eigen::SparseMatrix<double> K;  ///< its tangent stiffness (a sweep's next Newton start)
  /// No eigenvalue found (all that the eigen-solver computed, not only the modes kept) has
  /// a positive real part beyond round-off: see SolveModes.
  bool stable = true;
  std::string instability;  ///< the eigenvalue that makes it unstable, said; empty if stable
};

/// Frequencies [Hz] of the modes of one type, lowest first.
std::vector<double> FrequenciesOfType(const ModesResult& modes, const std::string& type);

/// The directions in which mode shapes and energies are split, at element e (FFR): along the
/// element axis, in the rotor plane across it (lag), and normal to both (flap).
struct SpanBasis {
  Eigen::Vector3d axial, lag, flap;
};
SpanBasis SpanBasisAt(const Model& model, int element);

/// The `count` lowest modes of blade `blade` about its equilibrium q at rotor speed omega
/// [rad/s], and whether that equilibrium is stable: a real positive eigenvalue (a mode of
/// zero frequency that grows: the blade diverges from a static state that is a maximum of
/// its potential, e.g. an inverted hinge) or a complex one with a positive real part
/// (flutter) makes it unstable.
ModesResult SolveModes(const Model& model, const Eigen::VectorXd& q, double omega, int count,
                       int blade = 0);

/// The rotor's modes: with the hub's rotation prescribed the blades are uncoupled, so the
/// rotor's modes are each blade's (`count` per blade, about its equilibrium q[b]), merged and
/// sorted by frequency; N identical blades give N copies of each frequency.
ModesResult SolveRotorModes(const Model& model, const std::vector<Eigen::VectorXd>& q,
                            double omega, int count);

}  // namespace rotorbeam
