#pragma once

// The scenario sections of robot experiments (`robot`, `arena`, `barrier`)
// and `reference.assignment`, read for sim/scenario/scenario_schema.cc through the
// scenario cursor (sim/scenario/scenario_field.h). Every problem
// is a ScenarioError naming the file and the dotted field; unknown fields
// are errors listing the allowed names. Fields in docs/scenarios.md.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include <herdbench/sim/scenario/scenario.h>

namespace herdbench {

/// The top-level section names this file reads.
const std::vector<std::string>& RobotSectionNames();

/// Reads `robot`, `arena` and `barrier` from the top-level map `root`
/// (each optional; absent keeps its defaults) into `s`, and checks what
/// depends on the rest of the scenario (the unicycle certificate needs
/// unicycle robots; start positions inside the arena).
void ReadRobotSections(const YAML::Node& root, const std::string& source,
                       Scenario& s);

/// Reads `reference.assignment` (given | hungarian) when present and, for
/// hungarian, reorders the reference's per-evader entries so that evader j
/// gets the target assigned to it (minimum total squared distance between
/// the evaders' start positions and the reference at t = 0). Throws
/// ScenarioError (field `reference.assignment`) when hungarian is asked for
/// in a binary built without an assignment solver.
void ReadAndApplyAssignment(const YAML::Node& root, const std::string& source,
                            Scenario& s);

}  // namespace herdbench
