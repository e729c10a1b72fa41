#pragma once

// The --seed flag of `herdbench montecarlo` and `herdbench testset`: a
// whole number 0 <= S < 2^64 spelled with digits only. CLI11 alone would
// read "-1" as 2^64 - 1.

#include <cstdint>
#include <optional>
#include <string>

namespace herdbench::cli {

/// The seed `text` spells, or nothing when it is not digits only (a sign, a
/// point, empty) or is 2^64 or more.
std::optional<std::uint64_t> ParseSeedText(const std::string& text);

/// "--seed: expected a whole number from 0 to 18446744073709551615, got
/// 'TEXT'" (TEXT cut and escaped).
std::string SeedErrorMessage(const std::string& text);

}  // namespace herdbench::cli
