#pragma once
// Numerical health and plausibility checks: a model that computes but may compute badly, or
// whose input looks like a slip (a unit, a typo), gets a warning (the CLI prints it on stderr
// and lists it in the JSON result's `warnings`; results are still computed). Errors are the
// case reader's.

#include <string>
#include <vector>

#include "rotorbeam/mbs/case.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {

/// Limits of the checks.
struct HealthLimits {
  /// Ratio of a section property (I00, I20, I02 and the stiffnesses) at one station to the
  /// same at the next station apart from it above which a warning is given: three orders of
  /// magnitude over one interpolation interval is what a unit slip makes (N vs kN, kg/m vs
  /// g/m); real blades change by less. A jump (two stations at one s) is deliberate and only
  /// checked against stiffness_jump.
  double property_jump = 1e3;
  /// Ratio of a section stiffness (EA, EI_flap, EI_lag, GJ, GA_xi, GA_eta) at one station to
  /// the same at the next station, jumps included, above which the warning also says that it
  /// costs digits: six orders of magnitude is a unit slip (MPa-mm^4 vs N m^2) or a quasi-rigid
  /// piece beside a flexible one, which costs digits in every solve.
  double stiffness_jump = 1e6;
  /// |angle| [deg] of a `_deg` key beyond which a warning is given: more than a full turn is
  /// no blade's pitch, twist or hinge angle.
  double angle_deg = 360.0;
  /// Tip speed omega R [m/s] above which a warning is given: beyond the speed of sound in air
  /// no rotor turns, so the speed is likely an rpm entered as rad/s.
  double tip_speed = 340.0;
  /// Estimated 2-norm condition number of the Jacobi-scaled mass matrix (free DOFs, at rest,
  /// undeformed) above which a warning is given. Round-off in a solve with M grows like
  /// cond(M) eps: at 1e12 only about four of the sixteen digits of a double are left.
  double mass_condition = 1e12;
};

/// The condition number of the blade's mass matrix at rest (free DOFs), Jacobi-scaled
/// (S M S with S = diag(M)^(-1/2), so that the units of the DOFs do not count: unscaled, real
/// blades have 1e12 to 1e14 from rotations beside translations alone), estimated by power
/// iteration for the largest eigenvalue and inverse iteration (LDL^T) for the smallest; the
/// estimate is a lower bound, close after the iterations done here. Infinity when the matrix
/// is not positive definite.
double EstimateMassCondition(const Model& model);

/// One sentence per problem found, each naming the key path (`blade.sections[3].GJ`) or the
/// matrix; empty for a healthy model. The speeds checked are rotor.omega (with --omega
/// applied) and those of rotor.omega_profile.
std::vector<std::string> CheckNumericalHealth(const Case& c, const Model& model,
                                              const HealthLimits& limits = {});

}  // namespace rotorbeam
