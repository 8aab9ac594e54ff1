#pragma once

#include <optional>
#include <string_view>

namespace rotorbeam {

/// Which S projects the inertial loads Q_v^f (paper eq. 15, Tables 2/3): the complemented
/// S = S_tra - u_A~ S_rot (eq. 2) or the original S = S_tra.
enum class ShapeFunctions { complemented, translational };

/// The choice's name in case files, options and results.
inline const char* ToString(ShapeFunctions sf) {
  return sf == ShapeFunctions::complemented ? "complemented" : "translational";
}

/// The choice of that name, if it is one.
inline std::optional<ShapeFunctions> ParseShapeFunctions(std::string_view name) {
  for (ShapeFunctions sf : {ShapeFunctions::complemented, ShapeFunctions::translational})
    if (name == ToString(sf)) return sf;
  return std::nullopt;
}

}  // namespace rotorbeam
