#pragma once
// Mode labels as fan plots give them: F1, L2, T1/F3.

#include <string>
#include <vector>

#include "rotorbeam/analysis/modes.h"

namespace rotorbeam {

/// The share of a mode's energy above which a second type is named in its label.
constexpr double kSecondTypeShare = 0.25;

/// Labels of modes given in order of frequency by their energy fractions: a mode counts in
/// the order of every type with more than kSecondTypeShare of its energy, rigid or elastic
/// (the flap hinge mode F1, the first elastic flap mode F2), the dominant type first and a
/// second one appended (a torsion-flap mode T1/F3). The counts make every label unique.
std::vector<std::string> LabelModesByType(const std::vector<EnergyFractions>& in_order);

}  // namespace rotorbeam
