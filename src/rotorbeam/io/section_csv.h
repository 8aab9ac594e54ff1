#pragma once
// Spanwise section properties from a CSV table (`blade.sections_file`): a header row naming
// the section keys of docs/case-file.md (vector keys by component: tension_center_xi, ..._eta,
// shear_center_xi, ..._eta, GA_xi, GA_eta), then one station per row, SI units; lines
// starting with '#' and blank lines are skipped; an empty field is an omitted key.

#include <string>
#include <vector>

namespace rotorbeam {

/// The column names a header may use, in this order: s, I00, ..., EA_polar, then
/// tension_center_xi, tension_center_eta, shear_center_xi, shear_center_eta, GA_xi, GA_eta.
std::vector<std::string> SectionCsvColumns();

/// The table as YAML text of a list of section maps, one YAML line per CSV line, so that the
/// case reader validates the stations as it does `blade.sections` and its messages give the
/// table's line numbers. Throws InputError (file `csv_path`, key path `key_path` or its
/// column) for what is wrong with the table itself: no header, an unknown or repeated
/// column, a row with another number of fields, a field that is not a number.
std::string SectionCsvToYaml(const std::string& csv, const std::string& csv_path,
                             const std::string& key_path);

}  // namespace rotorbeam
