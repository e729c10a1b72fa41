#pragma once

// Applying `--set path=value` overrides (ScenarioOverride, ParseOverride in
// sim/scenario/scenario_override.h) to a scenario's YAML tree. Internal to the scenario
// reader.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include <herdbench/sim/scenario/scenario_error.h>
#include <herdbench/sim/scenario/scenario_override.h>

namespace herdbench::scenario_reading {

/// Writes each override into `root` in order (a later one wins). An empty
/// document becomes a map first; a root that is not a map is left alone
/// (the schema then reports it). List indices must exist; missing map keys
/// are created, and the schema then rejects names the format lacks. The
/// value is parsed as YAML. The maps and lists on the override's path are
/// rebuilt as new nodes, never written to, so a node a YAML alias shares
/// (`[&h0 [1, 2], *h0]`) keeps its value everywhere else: an override
/// changes exactly the element it names. Throws ScenarioError (file `source`,
/// the override's path) for a value that is too large or not YAML, an index out
/// of range or a path through a single value.
void ApplyOverrides(YAML::Node& root,
                    const std::vector<ScenarioOverride>& overrides,
                    const std::string& source);

/// Throws `error` again, with " (from --set PATH=VALUE)" appended to its
/// message when the last override whose path is the error's field or a
/// parent of it exists; unchanged otherwise.
[[noreturn]] void RethrowNamingOverride(
    const ScenarioError& error, const std::vector<ScenarioOverride>& overrides);

}  // namespace herdbench::scenario_reading
