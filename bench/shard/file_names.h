#pragma once

// The shapes of the names a results folder holds, checked by hand: GCC 12's
// <regex> trips -Wmaybe-uninitialized in sanitized builds, and these
// patterns are small.

#include <cctype>
#include <string_view>

namespace herdbench::bench {

inline bool IsAlnum(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 &&
         static_cast<unsigned char>(c) < 0x80;
}

/// [0-9A-Za-z][0-9A-Za-z._-]*: a machine slug or a commit.
inline bool IsSlug(std::string_view s) {
  if (s.empty() || !IsAlnum(s[0])) return false;
  for (char c : s) {
    if (!IsAlnum(c) && c != '.' && c != '_' && c != '-') return false;
  }
  return true;
}

/// dddd-dd-dd.
inline bool IsIsoDate(std::string_view s) {
  if (s.size() != 10) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool dash = i == 4 || i == 7;
    if (dash ? s[i] != '-'
             : std::isdigit(static_cast<unsigned char>(s[i])) == 0) {
      return false;
    }
  }
  return true;
}

/// <dddd-dd-dd>-<commit [0-9A-Za-z]+>[-dirty][-quick].json, the name
/// `herdbench run` gives an unsharded results file.
inline bool IsResultsFileName(std::string_view name) {
  auto strip_suffix = [&name](std::string_view suffix) {
    if (name.size() < suffix.size() ||
        name.substr(name.size() - suffix.size()) != suffix) {
      return false;
    }
    name.remove_suffix(suffix.size());
    return true;
  };
  if (!strip_suffix(".json")) return false;
  strip_suffix("-quick");
  strip_suffix("-dirty");
  if (name.size() < 12 || !IsIsoDate(name.substr(0, 10)) || name[10] != '-') {
    return false;
  }
  for (char c : name.substr(11)) {
    if (!IsAlnum(c)) return false;
  }
  return true;
}

}  // namespace herdbench::bench
