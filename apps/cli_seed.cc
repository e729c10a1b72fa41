// The --seed flag (apps/cli_seed.h).
#include "apps/cli_seed.h"

#include <cerrno>
#include <cstdlib>

#include <herdbench/sim/text/text_safety.h>

namespace herdbench::cli {

std::optional<std::uint64_t> ParseSeedText(const std::string& text) {
  const bool digits = !text.empty() && text.size() <= 20 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) return std::nullopt;
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) return std::nullopt;
  return static_cast<std::uint64_t>(value);
}

std::string SeedErrorMessage(const std::string& text) {
  return "--seed: expected a whole number from 0 to 18446744073709551615, "
         "got '" +
         Excerpt(text, 40) + "'";
}

}  // namespace herdbench::cli
