#pragma once
// Human-readable console output of results.

#include <string>

#include "rotorbeam/analysis/campbell.h"
#include "rotorbeam/analysis/equilibrium_summary.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/analysis/stability.h"

namespace rotorbeam {

std::string FormatEquilibrium(const EquilibriumSummary& s);
/// The modes table; for a rotor of more than one blade a `blade` column (1-based) and the
/// mode's multiplicity `x` (identical blades' modes listed once).
std::string FormatModes(const ModesResult& modes, double omega, int blades);

/// Frequencies [Hz] of each branch (columns) over speed (rows).
std::string CampbellTable(const CampbellResult& c);

/// Per speed the least stable mode (largest real part): its label, frequency, real part and
/// damping ratio; then the unstable ranges.
std::string StabilityTable(const StabilityResult& s);

}  // namespace rotorbeam
