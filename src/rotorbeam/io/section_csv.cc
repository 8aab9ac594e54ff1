#include "rotorbeam/io/section_csv.h"

#include <algorithm>
#include <array>
#include <fmt/format.h>
#include <sstream>
#include <string_view>
#include <vector>

#include "rotorbeam/mbs/input_error.h"

namespace rotorbeam {
namespace {

constexpr std::array<std::string_view, 15> kScalars = {
    "s", "r", "r_R", "I00", "I10", "I01", "I20", "I02",
    "I11", "EA", "EI_flap", "EI_lag", "EI_cross", "GJ", "EA_polar"};
// Two-component section keys, a column per component: KEY_xi, KEY_eta.
constexpr std::array<std::string_view, 3> kVectors = {"tension_center", "shear_center", "GA"};

std::string Trim(std::string_view t) {
  const auto a = t.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const auto b = t.find_last_not_of(" \t\r");
  return std::string(t.substr(a, b - a + 1));
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::string_view rest = line;
  for (;;) {
    const auto comma = rest.find(',');
    out.push_back(Trim(rest.substr(0, comma)));
    if (comma == std::string_view::npos) return out;
    rest = rest.substr(comma + 1);
  }
}

// A number's text (signs, digits, point, exponent; nan/inf spelled out, which the reader
// refuses with its own message): nothing that YAML would read as structure.
bool NumberLike(const std::string& f) {
  return !f.empty() && std::all_of(f.begin(), f.end(), [](char c) {
    return (c >= '0' && c <= '9') || std::string_view("+-.eEnaifNAIFty").find(c) !=
                                         std::string_view::npos;
  });
}

}  // namespace

std::vector<std::string> SectionCsvColumns() {
  std::vector<std::string> columns(kScalars.begin(), kScalars.end());
  for (std::string_view v : kVectors) {
    columns.push_back(std::string(v) + "_xi");
    columns.push_back(std::string(v) + "_eta");
  }
  return columns;
}

std::string SectionCsvToYaml(const std::string& csv, const std::string& csv_path,
                             const std::string& key_path) {
  std::istringstream in(csv);
  std::string line, yaml;
  std::vector<std::string> columns;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') {
      yaml += "\n";
      continue;
    }
    const std::vector<std::string> fields = Split(t);
    if (columns.empty()) {  // the header
      for (const std::string& f : fields) {
        const std::vector<std::string> known = SectionCsvColumns();
        if (std::find(known.begin(), known.end(), f) == known.end()) {
          throw InputError(csv_path, key_path, fmt::format(
              "unknown column '{}' in the header (expected section keys: {})", f,
              fmt::join(known, ", ")),
              number, 1);
        }
        if (std::find(columns.begin(), columns.end(), f) != columns.end()) {
          throw InputError(csv_path, key_path, fmt::format("column '{}' given twice", f), number,
                           1);
        }
        columns.push_back(f);
      }
      yaml += "# header\n";
      continue;
    }
    if (fields.size() != columns.size()) {
      throw InputError(csv_path, key_path,
                       fmt::format("expected {} fields as in the header, got {}", columns.size(),
                                   fields.size()),
                       number, 1);
    }
    std::vector<std::string> items;
    std::array<std::array<std::string, 2>, kVectors.size()> vec;
    for (size_t i = 0; i < fields.size(); ++i) {
      const std::string& f = fields[i];
      if (f.empty()) continue;
      if (!NumberLike(f)) {
        throw InputError(csv_path, key_path + "." + columns[i],
                         fmt::format("expected a number, got '{}'", f.substr(0, 40)), number, 1);
      }
      bool vector = false;
      for (size_t v = 0; v < kVectors.size(); ++v) {
        for (int k = 0; k < 2; ++k) {
          if (columns[i] == std::string(kVectors[v]) + (k == 0 ? "_xi" : "_eta")) {
            vec[v][k] = f;
            vector = true;
          }
        }
      }
      if (!vector) items.push_back(columns[i] + ": " + f);
    }
    for (size_t v = 0; v < kVectors.size(); ++v) {
      if (vec[v][0].empty() && vec[v][1].empty()) continue;
      items.push_back(fmt::format("{}: [{}, {}]", kVectors[v], vec[v][0].empty() ? "0" : vec[v][0],
                                  vec[v][1].empty() ? "0" : vec[v][1]));
    }
    yaml += "- {" + fmt::format("{}", fmt::join(items, ", ")) + "}\n";
  }
  if (columns.empty()) throw InputError(csv_path, key_path, "expected a header row of section keys");
  return yaml;
}

}  // namespace rotorbeam
