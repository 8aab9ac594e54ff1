#pragma once
// Provenance of results (docs/results.md): every JSON result carries the program version and the
// SHA-256 of each input file of the case (the case file, then its `blade.sections_file`
// table), so that a result can be traced to its input; `sha256sum FILE` gives the same digest.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "rotorbeam/mbs/case.h"

namespace rotorbeam {

/// The program version, CMake's PROJECT_VERSION (e.g. "0.1.0"), as `rotorbeam --version`.
const char* ProgramVersion();

/// SHA-256 of `bytes` (Nettle's), 64 lowercase hex digits.
std::string Sha256Hex(std::string_view bytes);

/// {"program": "rotorbeam", "version": ProgramVersion(), "inputs": [{"file", "sha256"}, ...]}
/// for a case's Case::inputs, in order (a case read from a string: its source name and text).
nlohmann::json ProvenanceJson(const std::vector<CaseInput>& inputs);

/// `result` with "provenance": ProvenanceJson(inputs) added. The one path by which the CLI's
/// --json results and the Python package's to_dict() get it (the simulate JSON, streamed,
/// calls ProvenanceJson itself: time_series.h).
nlohmann::json WithProvenance(nlohmann::json result, const std::vector<CaseInput>& inputs);

}  // namespace rotorbeam
