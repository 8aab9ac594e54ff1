#pragma once
// Machine-readable results (docs/results.md).

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "rotorbeam/analysis/campbell.h"
#include "rotorbeam/analysis/equilibrium_summary.h"
#include "rotorbeam/analysis/modes.h"
#include "rotorbeam/analysis/stability.h"
#include "rotorbeam/analysis/sweep.h"

namespace rotorbeam {

nlohmann::json ToJson(const EquilibriumSummary& s);

/// `modes`: {"omega", "equilibrium", "stable", "modes": [...]}; per rev uses omega (0 at
/// rest: null); "stable": ModesResult::stable.
nlohmann::json ToJson(const EquilibriumSummary& eq, const ModesResult& modes);

/// `campbell`: {"omega": [..], "stable": [..] (per speed), "modes": [{"label", "type",
/// "rigid", "frequency_hz", "damping_ratio", "real_part", "overdamped", "frequency_per_rev",
/// "energy_fractions"}, ...], "completed", "interrupted"} (a sweep stopped
/// by Ctrl-C: the speeds completed, "completed": false).
nlohmann::json ToJson(const CampbellResult& c);

/// `sweep`: {"sweep": {"parameter", "values" (those computed), "shape_functions", "completed",
/// "interrupted", "input" (a pitch sweep's)}, "points": [the equilibrium's keys (null where it
/// failed, with "message"), and with modes "stable" and "modes"]}.
nlohmann::json ToJson(const SweepResult& s);

/// `stability`: {"omega": [..], "method": "mbc" | "floquet", "modes_per_blade", "modes":
/// [{"label", "frequency_hz", "damping_ratio", "real_part"} (each per speed, null where the
/// speed has no such mode or failed)], "unstable": [{"from", "to", "max_real_part"}],
/// "stable": [per speed: true, false, or null where it failed], "failed": [{"omega",
/// "message"}], "unresolved": [per speed: Floquet's roots left out, decaying too fast to
/// resolve], "completed", "interrupted"}.
nlohmann::json ToJson(const StabilityResult& s);

/// WithProvenance(ToJson(c), inputs) with "warnings" (analysis/numerical_health.h), written to
/// `out` one branch at a time, so that the JSON of a long sweep is never held whole in memory
/// (the CLI's `campbell --json`).
void WriteCampbellJson(const CampbellResult& c, const std::vector<CaseInput>& inputs,
                       const std::vector<std::string>& warnings, std::ostream& out);

}  // namespace rotorbeam
