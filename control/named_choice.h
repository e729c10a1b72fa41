#pragma once

// Parsing an enum by its ToString spelling, so each enum's Parse is the
// exact inverse of its ToString (control/controller_choices.h,
// sim/scenario/scenario_choices.h).

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace herdbench {

/// The value of `all` whose ToString (found by argument-dependent lookup)
/// is `name`; nullopt when none is.
template <typename Enum, std::size_t N>
std::optional<Enum> ParseByName(const std::array<Enum, N>& all,
                                std::string_view name) {
  for (const Enum value : all) {
    if (ToString(value) == name) return value;
  }
  return std::nullopt;
}

}  // namespace herdbench
