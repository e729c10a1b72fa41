#pragma once

// The summary.json keys of a robot experiment (docs/contracts.md).

#include <nlohmann/json.hpp>

#include <herdbench/sim/robotarium/robotarium_simulator.h>
#include <herdbench/sim/scenario/scenario.h>

namespace herdbench {

/// Adds robot_model, robotarium_checks {outside_arena, too_close,
/// wheel_limit} (samples of the experiment), barrier_active_fraction,
/// barrier_failures, max_applied_wheel_speed, min_pair_distance and
/// initialisation {time_s, reached, checks} to `summary`.
void AddRobotSummary(const Scenario& scenario, const RobotRunReport& report,
                     nlohmann::ordered_json& summary);

}  // namespace herdbench
