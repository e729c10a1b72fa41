#pragma once

// Where named scenarios live, on its own so that the schema (which derives a
// scenario's default name from its path) needs no public reader API.

#include <string>

namespace herdbench {

/// The scenarios folder: $HERDBENCH_SCENARIOS if set, else the source tree's.
std::string ScenariosDirectory();

}  // namespace herdbench
