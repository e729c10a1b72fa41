#pragma once

// Reading YAML text into one document, with bounds: the scenario reader's
// first step for a file and for every --set value. Internal to the scenario
// reader (sim/scenario/scenario_file.h is the public API).

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

namespace herdbench::scenario_reading {

/// The most bytes a scenario file may have (docs/scenarios.md, "Limits").
inline constexpr std::size_t kMaxScenarioFileBytes = 4u << 20;

/// The one YAML document in `text` (a null node when there is none). The
/// size is checked first and documents are counted without building them,
/// so a huge text or one that would make the parser loop is refused. Throws
/// ScenarioError (file `source`, no field) for text over
/// kMaxScenarioFileBytes, invalid YAML (with line and column) and more than
/// one document. Before any parsing, a NUL byte and a carriage return not
/// followed by a line feed (CR-only line endings, which yaml-cpp 0.7.0 does
/// not take as line breaks) are refused with their line and column.
YAML::Node LoadDocument(const std::string& text, const std::string& source);

}  // namespace herdbench::scenario_reading
