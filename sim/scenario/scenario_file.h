#pragma once

#include <string>
#include <vector>

#include <herdbench/sim/scenario/scenario.h>
#include <herdbench/sim/scenario/scenario_error.h>
#include <herdbench/sim/scenario/scenario_override.h>
#include <herdbench/sim/scenario/scenarios_directory.h>

namespace herdbench {

/// Resolves a scenario argument: an existing file path, or a name relative to
/// the scenarios folder (with or without ".yaml"), e.g.
/// "paper/table1-inverse". Throws ScenarioError naming the argument when
/// nothing matches, and naming the path and what it is when something that
/// is not a regular file is there (a folder, a FIFO, a device, a socket, a
/// symbolic link that loops or points nowhere).
std::string ResolveScenarioPath(const std::string& argument);

/// Reads, applies the overrides to, and validates a scenario file. Every
/// problem is a ScenarioError naming the file and field. Only a regular
/// file is opened (a FIFO would wait for a writer); anything else is
/// refused as ResolveScenarioPath describes it.
Scenario LoadScenario(const std::string& path,
                      const std::vector<ScenarioOverride>& overrides = {});

/// Same, from YAML text; `source` is used as the file name in messages.
Scenario ParseScenario(const std::string& yaml_text, const std::string& source,
                       const std::vector<ScenarioOverride>& overrides = {});

}  // namespace herdbench
