#include "import_bmodes.h"

#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "rotorbeam/io/atomic_file.h"
#include "rotorbeam/io/bmodes_import.h"

namespace rotorbeam {

int RunImportBModes(const std::string& bmi_path, const std::string& out_path) {
  const std::string out =
      out_path.empty() ? std::filesystem::path(bmi_path).replace_extension(".yaml").string()
                       : out_path;
  const BModesImport imported = ImportBModes(bmi_path, out);
  WriteFileAtomically(out, imported.yaml);
  if (out != "-") {
    std::cout << fmt::format(
        "{}: wrote {} ({} sections, {} elements from BModes' nselt {}, {} point masses)\n",
        bmi_path, out, imported.blade.sections.size(), imported.c.blade.mesh.nodes_s.size() - 1,
        imported.blade.el_loc.size() - 1, imported.c.blade.point_masses.size());
  }
  return 0;
}

}  // namespace rotorbeam
