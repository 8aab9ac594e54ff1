#pragma once
// The names of an enum's values as case files, options and results spell them: one table per
// enum (a specialization of NameTable), which the reader parses with and the writers print
// from.

#include <optional>
#include <string_view>

namespace rotorbeam {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

/// Specialized for each named enum: `static constexpr std::array<EnumName<E>, N> names`.
template <typename E>
struct NameTable;

/// The value's name ("?" for a value without one, which no input or output spells).
template <typename E>
constexpr std::string_view NameOf(E value) {
  for (const EnumName<E>& n : NameTable<E>::names)
    if (n.value == value) return n.name;
  return "?";
}

/// The value of that name, if there is one.
template <typename E>
constexpr std::optional<E> ParseName(std::string_view name) {
  for (const EnumName<E>& n : NameTable<E>::names)
    if (n.name == name) return n.value;
  return std::nullopt;
}

}  // namespace rotorbeam
