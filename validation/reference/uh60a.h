#pragma once
// References for the UH-60A case: the published fan plot, and two simple estimates
// computed from the case's data alone (not from rotorbeam's solvers), against which the
// sensitivity to the hub surrogates is checked:
//  - the lag hinge mode of the blade taken as rigid: a single-DOF oscillator about the lag
//    hinge, I_z zeta'' + c zeta' + Omega^2 e S_x zeta = 0 (the centrifugal restoring moment of
//    a particle at p from a hinge at e R is m Omega^2 e p_x per radian); and the same law,
//    omega^2 = k / I + nu0^2 Omega^2, fitted to the published lag hinge branch's raw points;
//  - the first torsion mode of the blade as a rod in torsion on the pitch-link spring:
//    (GJ theta')' - k_p theta + omega^2 I_p theta = 0 with I_p = I20 + I02 and the propeller
//    moment's stiffness k_p = Omega^2 (I20 - I02) cos(2 theta_tw) (paper eq. (19) per unit
//    length), GJ theta'(0) = k theta(0) - omega^2 I_root theta(0) at the root, theta'(L) = 0.

#include <map>
#include <string>
#include <vector>

#include "rotorbeam/mbs/case.h"

namespace rotorbeam {

/// A digitized fan plot: branch labels and frequencies [Hz] over Omega / Omega_0.
struct FanPlot {
  std::vector<std::string> labels;           ///< as in the file's header (l1, f1, ...)
  std::vector<double> speed_ratio;           ///< Omega / Omega_0
  std::vector<std::vector<double>> hz;       ///< hz[branch][k], at speed_ratio[k]
  /// The row at `ratio` (exactly one of the file's speeds), in the order of `labels`.
  std::vector<double> At(double ratio) const;
};

/// Reads the resampled fan plot table (`fanplot_uh60a_bowen-davies-PhD.txt`: a header line
/// `x,l1,f1,...`, then one speed ratio per line; commas or blanks between the fields).
/// Throws std::runtime_error if unreadable.
FanPlot ReadFanPlot(const std::string& path);

/// A branch of the raw digitized fan plot: its points as digitized (the plot's pixel rows).
struct FanPlotPoints {
  std::vector<double> speed_ratio;  ///< Omega / Omega_0
  std::vector<double> hz;           ///< frequency [Hz]
};

/// Reads the raw digitized fan plot (`Fanplot_Bowen_Davies_Diss.csv`): for each branch a line
/// `x label`, then its points `speed_ratio hz` (tabs, blanks or commas between the fields).
/// Branch label -> points. Throws std::runtime_error if unreadable or empty.
std::map<std::string, FanPlotPoints> ReadRawFanPlot(const std::string& path);

/// A rigid blade on a hinge with a spring: omega^2 = k / I + nu0^2 Omega^2 (the centrifugal
/// part nu0^2 = e S / I for a lag hinge), omega = 2 pi f, Omega = x Omega_0.
struct HingeWithSpringFit {
  double spring_over_inertia = 0;  ///< k / I [1/s^2]
  double nu0_squared = 0;          ///< centrifugal stiffness over Omega^2 I
  double omega0 = 0;               ///< Omega_0 [rad/s]
  int points = 0;                  ///< how many points the fit used
  double HzAt(double speed_ratio) const;
};

/// The law above fitted by least squares (in omega^2) to the points with x >= x_min.
/// Throws std::invalid_argument with fewer than 3 points.
HingeWithSpringFit FitHingeWithSpring(const FanPlotPoints& branch, double omega0, double x_min);

struct RigidLagHingeEstimate {
  double inertia = 0;        ///< I_z about the lag hinge: blade, section I20, rigid bodies [kg m^2]
  double stiffness = 0;      ///< Omega^2 e S_x + hinge spring [N m/rad]
  double damping = 0;        ///< the lag hinge's damper [N m s/rad]
  double natural_hz = 0;     ///< sqrt(k / I) / (2 pi)
  double damping_ratio = 0;  ///< c / (2 sqrt(k I))
  double damped_hz = 0;      ///< natural_hz sqrt(1 - zeta^2)
};

/// For a root chain of offsets (along x), hinges and rigid bodies, without rotations; the
/// blade's mass (I00, I20) integrated along its axis. Throws std::invalid_argument otherwise.
RigidLagHingeEstimate RigidLagHinge(const Case& c, double omega);

/// The lowest torsion frequency [Hz] of the rod model above on `elements` linear finite
/// elements over the blade's arc length, the pitch hinge's spring at the root and, as root
/// inertia, the feathering inertia (I_xx) of the rigid bodies outboard of the pitch hinge.
double TorsionRodFrequency(const Case& c, double omega, int elements = 400);

}  // namespace rotorbeam
