#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "rotorbeam/math/enum_names.h"

namespace rotorbeam {

/// Which S projects the inertial loads Q_v^f (paper eq. 15, Tables 2/3): the complemented
/// S = S_tra - u_A~ S_rot (eq. 2) or the original S = S_tra.
enum class ShapeFunctions { complemented, translational };

template <>
struct NameTable<ShapeFunctions> {
  static constexpr std::array<EnumName<ShapeFunctions>, 2> names = {
      {{ShapeFunctions::complemented, "complemented"},
       {ShapeFunctions::translational, "translational"}}};
};

/// The choice's name in case files, options and results.
inline const char* ToString(ShapeFunctions sf) { return NameOf(sf).data(); }

/// The choice of that name, if it is one.
inline std::optional<ShapeFunctions> ParseShapeFunctions(std::string_view name) {
  return ParseName<ShapeFunctions>(name);
}

}  // namespace rotorbeam
