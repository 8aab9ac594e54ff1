#include "import_bmodes.h"

#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "rotorbeam/io/atomic_file.h"
#include "rotorbeam/io/bmodes_import.h"
#include "rotorbeam/io/case_reader.h"
#include "rotorbeam/mbs/input_error.h"
#include "rotorbeam/mbs/model.h"

namespace rotorbeam {

int RunImportBModes(const std::string& bmi_path, const std::string& out_path) {
  const std::string out =
      out_path.empty() ? std::filesystem::path(bmi_path).replace_extension(".yaml").string()
                       : out_path;
  const BModesBlade blade = ReadBModesBlade(bmi_path);
  const Case imported = MakeCaseFromBModes(blade);
  const std::string yaml = WriteBModesCaseYaml(blade, imported);
  // The written text goes through the case reader and the model builder, as `check` does;
  // a failure here is a value the importer let through, reported against the BModes file.
  try {
    BuildModel(ReadCaseString(yaml, out));
  } catch (const InputError& e) {
    throw InputError(bmi_path, "", fmt::format("the imported case is not valid: {}", e.what()));
  }
  WriteFileAtomically(out, yaml);
  if (out != "-") {
    std::cout << fmt::format(
        "{}: wrote {} ({} sections, {} elements from BModes' nselt {}, {} point masses)\n",
        bmi_path, out, blade.sections.size(), imported.blade.mesh.nodes_s.size() - 1,
        blade.el_loc.size() - 1, imported.blade.point_masses.size());
  }
  return 0;
}

}  // namespace rotorbeam
