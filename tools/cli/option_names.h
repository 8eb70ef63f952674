#pragma once
//! \file option_names.h
//! \brief Flags bound to an Options member that is not a plain number: an enum chosen by a word
//! (the words and the enumerators in one map, used by the parser, by --help for the struct's
//! default and by the sidecar for the value used), and a flag that turns a default-on member off.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace lq::cli {

//! \brief The word of `names` that stands for `value`.
//! \throw std::logic_error if the map has none (a programming error: every enumerator a tool
//!   accepts has a word).
template <class Enum>
std::string name_of(const std::map<std::string, Enum>& names, Enum value) {
  for (const auto& [name, v] : names)
    if (v == value) return name;
  throw std::logic_error("an enumerator without a flag word");
}

//! \brief `flag WORD` sets `member` to names.at(WORD); only the words are accepted, and --help
//! shows the word of the member's value as the default.
template <class Enum>
CLI::Option* add_enum_option(CLI::App& app, const std::string& flag, Enum& member,
                             const std::map<std::string, Enum>& names, const std::string& help) {
  std::vector<std::string> words;
  for (const auto& entry : names) words.push_back(entry.first);
  return app
      .add_option_function<std::string>(
          flag, [&member, names](const std::string& word) { member = names.at(word); }, help)
      ->check(CLI::IsMember(words))
      ->default_str(name_of(names, member));
}

//! \brief A flag that sets a default-on member to false (e.g. --keep-orientation clears
//! ReadOptions::reorient).
inline CLI::Option* add_clearing_flag(CLI::App& app, const std::string& flag, bool& member,
                                      const std::string& help) {
  return app.add_flag_callback(flag, [&member] { member = false; }, help);
}

}  // namespace lq::cli
