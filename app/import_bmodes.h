#pragma once
// `rotorbeam import-bmodes MAIN.bmi [-o case.yaml]`: a BModes v3 blade as a rotorbeam case
// (the mapping in docs/bmodes.md).

#include <string>

namespace rotorbeam {

/// Reads the BModes blade, checks that the written case is one `check` accepts, and writes it
/// atomically to `out_path` (empty: the .bmi path with the extension .yaml; "-": stdout).
/// Bad or unmappable input throws InputError (exit 2) and writes nothing.
int RunImportBModes(const std::string& bmi_path, const std::string& out_path);

}  // namespace rotorbeam
