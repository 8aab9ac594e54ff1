#include "rotorbeam/analysis/mode_labels.h"

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <utility>

namespace rotorbeam {
namespace {

// The types of a mode with more than `share` of its energy, largest first.
std::vector<std::pair<double, ModeType>> Content(const EnergyFractions& e, double share) {
  std::vector<std::pair<double, ModeType>> c = {{e.flap, ModeType::flap},
                                                {e.lag, ModeType::lag},
                                                {e.torsion, ModeType::torsion},
                                                {e.axial, ModeType::axial}};
  std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::pair<double, ModeType>> out;
  for (const auto& x : c)
    if (x.first > share || out.empty()) out.push_back(x);
  return out;
}

char Letter(ModeType type) {
  switch (type) {
    case ModeType::flap: return 'F';
    case ModeType::lag: return 'L';
    case ModeType::torsion: return 'T';
    case ModeType::axial: return 'A';
  }
  return '?';
}

}  // namespace

std::vector<std::string> LabelModesByType(const std::vector<EnergyFractions>& in_order) {
  std::map<ModeType, int> seen;
  std::vector<std::string> labels;
  for (const EnergyFractions& e : in_order) {
    const auto c = Content(e, kSecondTypeShare);
    std::string label;
    for (size_t k = 0; k < std::min<size_t>(2, c.size()); ++k) {
      if (k) label += "/";
      label += fmt::format("{}{}", Letter(c[k].second), ++seen[c[k].second]);
    }
    labels.push_back(label);
  }
  return labels;
}

}  // namespace rotorbeam
