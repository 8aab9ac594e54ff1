#pragma once
// Case reader: YAML (docs/case-file.md) -> validated Case. The only user of yaml-cpp.

#include <string>
#include <vector>

#include "rotorbeam/mbs/case.h"

namespace rotorbeam {

/// Reads and validates a case file. Throws InputError naming the file, line/column, key path
/// and what was expected.
Case ReadCaseFile(const std::string& path);

/// Same, from YAML text; `source` names it in messages.
Case ReadCaseString(const std::string& yaml, const std::string& source);

/// The key path of every key the reader accepts, as its messages print them but with list
/// items as `[i]`: "rotor.omega", "root[i].hinge", "blade.sections[i].GJ", ... (top-level
/// keys bare: "name"). The reader refuses any other key with this same list.
std::vector<std::string> AcceptedCaseKeys();

}  // namespace rotorbeam
