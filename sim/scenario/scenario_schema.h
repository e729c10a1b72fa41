#pragma once

// The scenario format's fields and their validation (docs/scenarios.md).
// Internal to the scenario reader (sim/scenario/scenario_file.h is the public API).

#include <yaml-cpp/yaml.h>

#include <string>

#include <herdbench/sim/scenario/scenario.h>

namespace herdbench::scenario_reading {

/// Reads and validates the whole tree `root` (overrides already applied)
/// into a Scenario: unknown and missing fields, wrong types, values out of
/// range, closed sets of words (parsed into their enums here, once) and the
/// checks that span sections (n >= m, herders not on evaders, the solver
/// fits the herd, robot sections, the reference assignment). Every problem
/// is a ScenarioError naming `source` and the dotted field.
Scenario BuildScenario(const YAML::Node& root, const std::string& source);

class Field;

/// The `reference` section (sim/scenario/scenario_reference_schema.cc): reads
/// `top.reference` for the evaders already in `s` into s.reference
/// (`assignment` is read later, by ReadAndApplyAssignment).
void ReadReference(const Field& top, Scenario& s);

}  // namespace herdbench::scenario_reading
