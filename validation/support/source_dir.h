#pragma once
// The source tree, where the tests find the example cases and the reference data: the
// environment's ROTORBEAM_SOURCE_DIR (CTest sets it), else the tree the test was built from,
// so that a test program run by hand finds them too.

#include <cstdlib>
#include <string>

namespace rotorbeam::testing {

inline std::string SourceDir() {
  const char* dir = std::getenv("ROTORBEAM_SOURCE_DIR");
  return dir != nullptr ? dir : ROTORBEAM_BUILT_FROM;
}

/// SourceDir() + "/" + path.
inline std::string SourcePath(const std::string& path) { return SourceDir() + "/" + path; }

}  // namespace rotorbeam::testing
