#pragma once
// Options that take one of a few names (`--shape-functions complemented|translational`): the
// names only. CLI11 reads an enum as its underlying number, and its CheckedTransformer lets
// those numbers through as well, so that `--shape-functions 1` meant translational; its help
// also printed the mapping (`ENUM:value in {complemented->0,...}`). This takes the names,
// shows them as the option's value in the help, and refuses anything else (exit 2).

#include <CLI/CLI.hpp>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace rotorbeam {

template <typename E>
using Choices = std::vector<std::pair<std::string, E>>;

/// "a|b|c": the names of `choices`, as the help shows the option's value.
template <typename E>
std::string ChoiceNames(const Choices<E>& choices) {
  std::string names;
  for (const auto& [name, value] : choices) names += (names.empty() ? "" : "|") + name;
  return names;
}

/// Adds `name` taking one of the names of `choices` into `*target` (an enum, or an optional
/// of one).
template <typename E, typename Target>
CLI::Option* AddChoiceOption(CLI::App* app, const std::string& name, Target* target,
                             const Choices<E>& choices, const std::string& description) {
  const std::string names = ChoiceNames(choices);
  // The validator turns a name into the number CLI11 then reads the enum from.
  const CLI::Validator by_name(
      [choices, names](std::string& text) -> std::string {
        for (const auto& [choice, value] : choices) {
          if (text == choice) {
            text = std::to_string(static_cast<std::underlying_type_t<E>>(value));
            return {};
          }
        }
        return "expected one of " + names + ", got '" + text + "'";
      },
      "", "one of " + names);
  return app->add_option(name, *target, description)->type_name(names)->transform(by_name);
}

}  // namespace rotorbeam
