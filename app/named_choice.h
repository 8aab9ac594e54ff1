#pragma once
// Options that take one of a few names (`--shape-functions complemented|translational`): the
// names only. CLI11 reads an enum as its underlying number, and its CheckedTransformer lets
// those numbers through as well, so that `--shape-functions 1` meant translational; its help
// also printed the mapping (`ENUM:value in {complemented->0,...}`). This takes the names,
// shows them as the option's value in the help, and refuses anything else (exit 2).

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <type_traits>

#include "rotorbeam/math/enum_names.h"

namespace rotorbeam {

/// "a|b|c": the names of E (its NameTable), as the help shows the option's value.
template <typename E>
std::string ChoiceNames() {
  std::string names;
  for (const EnumName<E>& n : NameTable<E>::names) {
    names += (names.empty() ? "" : "|") + std::string(n.name);
  }
  return names;
}

/// Adds `name` taking one of the names of E into `*target` (an E, or an optional of one).
template <typename E, typename Target>
CLI::Option* AddChoiceOption(CLI::App* app, const std::string& name, Target* target,
                             const std::string& description) {
  const std::string names = ChoiceNames<E>();
  // The validator turns a name into the number CLI11 then reads the enum from.
  const CLI::Validator by_name(
      [names](std::string& text) -> std::string {
        if (const std::optional<E> value = ParseName<E>(text)) {
          text = std::to_string(static_cast<std::underlying_type_t<E>>(*value));
          return {};
        }
        return "expected one of " + names + ", got '" + text + "'";
      },
      "", "one of " + names);
  return app->add_option(name, *target, description)->type_name(names)->transform(by_name);
}

}  // namespace rotorbeam
