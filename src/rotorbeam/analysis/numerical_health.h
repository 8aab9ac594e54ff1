#pragma once
// Numerical health checks (docs/case-file.md, "Warnings"): a model that computes but may compute badly gets a warning
// (the CLI prints it on stderr; results are still computed). Errors are the case reader's.

#include <string>
#include <vector>

#include "rotorbeam/mbs/case.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {

/// Limits of the checks.
struct HealthLimits {
  /// Ratio of a section stiffness (EA, EI_flap, EI_lag, GJ, GA_xi, GA_eta) at one station to
  /// the same at the next station above which a warning is given: a jump of six orders of
  /// magnitude is a unit slip (N vs kN m^2 is three; MPa-mm^4 vs N m^2 six) or a quasi-rigid
  /// piece beside a flexible one, which costs digits in every solve.
  double stiffness_jump = 1e6;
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
/// matrix; empty for a healthy model.
std::vector<std::string> CheckNumericalHealth(const Case& c, const Model& model,
                                              const HealthLimits& limits = {});

}  // namespace rotorbeam
