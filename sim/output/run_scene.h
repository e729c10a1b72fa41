#pragma once

// The summary.json key `scene` (docs/contracts.md): what a drawing of the run
// needs and the trajectory does not carry, so `herdbench plot` and
// `herdbench animate` draw a run folder without its scenario file.

#include <nlohmann/json.hpp>

#include <herdbench/sim/robotarium/robotarium_simulator.h>
#include <herdbench/sim/scenario/scenario.h>

namespace herdbench {

/// {success_radius_m, residual_tolerance (implicit design; null for the
/// explicit one), reference ("static", "sinusoid" or "waypoints"),
/// evader_models (each evader's plant model, in evader order),
/// robot_radius_m (half the robot diameter for a robot experiment, null for
/// point agents), arena ({x_m: [min, max], y_m: [...], clip_x_m: [...],
/// clip_y_m: [...]} when the arena is on, else null)}. `robot` may be null
/// (no robot loop).
nlohmann::ordered_json RunSceneJson(const Scenario& scenario,
                                    const RobotRunReport* robot);

}  // namespace herdbench
