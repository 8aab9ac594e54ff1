#pragma once
// Machine-readable results (SPEC.md "Machine-readable results").

#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "rotorbeam/analysis/campbell.h"
#include "rotorbeam/analysis/equilibrium_summary.h"
#include "rotorbeam/analysis/modes.h"

namespace rotorbeam {

nlohmann::json ToJson(const EquilibriumSummary& s);

/// `modes`: {"omega", "equilibrium", "stable", "modes": [...]}; per rev uses omega (0 at
/// rest: null); "stable": ModesResult::stable.
nlohmann::json ToJson(const EquilibriumSummary& eq, const ModesResult& modes);

/// `campbell`: {"omega": [..], "stable": [..] (per speed), "modes": [{"label", "type",
/// "frequency_hz", "damping_ratio",
/// "frequency_per_rev", "energy_fractions"}, ...], "completed", "interrupted"} (a sweep stopped
/// by Ctrl-C: the speeds completed, "completed": false).
nlohmann::json ToJson(const CampbellResult& c);

/// WithProvenance(ToJson(c), inputs), written to `out` one branch at a time, so that the JSON
/// of a long sweep is never held whole in memory (the CLI's `campbell --json`).
void WriteCampbellJson(const CampbellResult& c, const std::vector<CaseInput>& inputs,
                       std::ostream& out);

}  // namespace rotorbeam
