#include <herdbench/sim/output/run_scene.h>

#include <string>

namespace herdbench {
namespace {

nlohmann::ordered_json Interval(double half) {
  return nlohmann::ordered_json::array({-half, half});
}

}  // namespace

nlohmann::ordered_json RunSceneJson(const Scenario& s,
                                    const RobotRunReport* robot) {
  nlohmann::ordered_json j;
  j["success_radius_m"] = s.success_radius;
  j["residual_tolerance"] =
      s.controller.design == ControllerDesign::kImplicit
          ? nlohmann::ordered_json(s.solver.residual_tolerance)
          : nlohmann::ordered_json(nullptr);
  j["reference"] = std::string(ToString(s.reference.type));
  nlohmann::ordered_json models = nlohmann::ordered_json::array();
  for (const ScenarioEvader& e : s.evaders) {
    models.push_back(std::string(ToString(e.plant.kind)));
  }
  j["evader_models"] = models;
  const bool robots = robot != nullptr && robot->used;
  j["robot_radius_m"] = robots ? nlohmann::ordered_json(s.robot.diameter / 2)
                               : nlohmann::ordered_json(nullptr);
  if (s.arena.enabled) {
    nlohmann::ordered_json arena;
    arena["x_m"] = Interval(s.arena.half_width);
    arena["y_m"] = Interval(s.arena.half_height);
    arena["clip_x_m"] = Interval(s.arena.margin_x);
    arena["clip_y_m"] = Interval(s.arena.margin_y);
    j["arena"] = arena;
  } else {
    j["arena"] = nullptr;
  }
  return j;
}

}  // namespace herdbench
