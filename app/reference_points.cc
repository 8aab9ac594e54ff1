// `campbell --reference FILE`: reference frequencies (a test, a published fan plot) to draw
// on the Campbell picture. The file is a CSV table with a header row naming its columns:
//   omega_rad_s | omega_fraction    the rotor speed [rad/s], or as a fraction of the case's
//                                   speed (rotor.omega, or --omega)
//   frequency_hz | frequency_per_rev
//   label                           optional: the mode's name; equal labels share a marker
// `#` lines and blank lines are skipped. Read, validated and handed to the plotting module
// as `omega_rad_s,frequency_hz,label`.

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "rotorbeam/mbs/input_error.h"

namespace rotorbeam {
namespace {

constexpr std::streamsize kMaxBytes = 1 << 20;
constexpr int kMaxReferencePoints = 100000;

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(Trim(field));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

}  // namespace

std::string ReferencePointsCsv(const std::string& path, double omega) {
  const auto error = [&](int line, const std::string& key, const std::string& what) {
    return InputError(path, "--reference" + (key.empty() ? "" : " " + key), what, line);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw error(0, "", "cannot read the file");
  std::string text(static_cast<size_t>(kMaxBytes) + 1, '\0');
  in.read(text.data(), kMaxBytes + 1);
  text.resize(static_cast<size_t>(in.gcount()));
  if (static_cast<std::streamsize>(text.size()) > kMaxBytes)
    throw error(0, "", "at most 1 MiB");

  std::istringstream lines(text);
  std::string raw;
  int line_no = 0;
  std::vector<std::string> header;
  int col_speed = -1, col_freq = -1, col_label = -1;
  bool fraction = false, per_rev = false;
  std::string out = "omega_rad_s,frequency_hz,label\n";
  int points = 0;
  while (std::getline(lines, raw)) {
    ++line_no;
    const std::string line = Trim(raw);
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = Split(line);
    if (header.empty()) {
      header = fields;
      for (size_t i = 0; i < header.size(); ++i) {
        const std::string& h = header[i];
        const int k = static_cast<int>(i);
        int* slot = h == "omega_rad_s" || h == "omega_fraction"        ? &col_speed
                    : h == "frequency_hz" || h == "frequency_per_rev" ? &col_freq
                    : h == "label"                                    ? &col_label
                                                                      : nullptr;
        if (!slot) {
          throw error(line_no, "column '" + h + "'",
                      "expected the columns omega_rad_s or omega_fraction, frequency_hz or "
                      "frequency_per_rev, and optionally label");
        }
        if (*slot >= 0) throw error(line_no, "column '" + h + "'", "a second column of its kind");
        *slot = k;
        if (h == "omega_fraction") fraction = true;
        if (h == "frequency_per_rev") per_rev = true;
      }
      if (col_speed < 0 || col_freq < 0) {
        throw error(line_no, "header",
                    "expected a speed column (omega_rad_s or omega_fraction) and a frequency "
                    "column (frequency_hz or frequency_per_rev)");
      }
      if (fraction && !(omega > 0)) {
        throw error(line_no, "column 'omega_fraction'",
                    "a fraction of the case's speed needs a speed above 0 (rotor.omega or --omega)");
      }
      continue;
    }
    if (fields.size() != header.size()) {
      throw error(line_no, "",
                  fmt::format("expected {} fields as in the header, got {}", header.size(),
                              fields.size()));
    }
    const auto number = [&](int col) {
      const std::string& f = fields[col];
      double v = 0;
      size_t used = 0;
      try {
        v = std::stod(f, &used);
      } catch (const std::logic_error&) {
        used = 0;
      }
      if (f.empty() || used != f.size() || !std::isfinite(v) || v < 0) {
        throw error(line_no, "column '" + header[col] + "'",
                    "expected a finite number >= 0, got '" + f + "'");
      }
      return v;
    };
    const double w = number(col_speed) * (fraction ? omega : 1.0);
    double f = number(col_freq);
    if (per_rev) {
      if (!(w > 0)) {
        throw error(line_no, "column 'frequency_per_rev'",
                    "a frequency per rev needs a speed above 0");
      }
      f *= w / (2 * std::numbers::pi);
    }
    const std::string label = col_label >= 0 ? fields[col_label] : "";
    if (label.find('"') != std::string::npos)
      throw error(line_no, "column 'label'", "no quotes in a label");
    if (++points > kMaxReferencePoints)
      throw error(line_no, "", fmt::format("at most {} points", kMaxReferencePoints));
    out += fmt::format("{:.17g},{:.17g},{}\n", w, f, label);
  }
  if (header.empty()) throw error(0, "", "expected a header row and points, got none");
  if (points == 0) throw error(line_no, "", "expected at least one point after the header");
  return out;
}

}  // namespace rotorbeam
