#pragma once
// What the fuzz target does with one input, shared with the replay test so that both run the
// same code: read the case (docs/case-file.md), then build its model, the checks that
// `rotorbeam check` makes.

#include <string>

#include "rotorbeam/io/case_reader.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {

/// Returns for a valid case, throws InputError for bad input (docs/cli.md, exit status 2); any other
/// outcome (another exception, a crash, a sanitizer report, a hang) is a bug.
inline void ReadAndBuild(const std::string& yaml) {
  const Case c = ReadCaseString(yaml, "fuzz-input.yaml");
  BuildModel(c);
}

}  // namespace rotorbeam
