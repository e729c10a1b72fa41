#include <herdbench/sim/robotarium/robot_summary.h>

namespace herdbench {
namespace {

nlohmann::ordered_json Checks(const RobotariumChecks& c) {
  nlohmann::ordered_json j;
  j["outside_arena"] = c.outside_arena;
  j["too_close"] = c.too_close;
  j["wheel_limit"] = c.wheel_limit;
  return j;
}

nlohmann::ordered_json Optional(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

void AddRobotSummary(const Scenario& s, const RobotRunReport& r,
                     nlohmann::ordered_json& j) {
  j["robot_model"] = std::string(ToString(s.robot.model));
  j["platform"] = std::string(ToString(s.robot.platform));
  j["si_to_unicycle"] = s.robot.unicycle()
                            ? std::string(ToString(s.robot.mapping))
                            : std::string("none");
  j["arena"] = s.arena.enabled;
  j["barrier"] = s.barrier.enabled
                     ? std::string(ToString(s.barrier.certificate))
                     : std::string("none");
  j["robotarium_checks"] = Checks(r.checks);
  j["barrier_active_fraction"] = r.barrier_active_fraction;
  j["barrier_failures"] = r.barrier_failures;
  j["max_applied_wheel_speed"] = r.max_applied_wheel_speed;
  j["min_pair_distance"] = r.min_pair_distance;
  nlohmann::ordered_json init;
  init["time_s"] = r.initialisation_time_s;
  init["reached"] = r.initialisation_reached;
  init["checks"] = Checks(r.initialisation_checks);
  j["initialisation"] = init;
  j["initialisation_error_m"] = Optional(r.initialisation_error_m);
  j["initialisation_heading_error_rad"] =
      Optional(r.initialisation_heading_error_rad);
  j["assignment"] = std::string(ToString(s.reference.assignment));
  j["assigned"] = s.reference.assigned;
}

}  // namespace herdbench
