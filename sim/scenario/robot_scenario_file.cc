// Reading the robot sections of a scenario (docs/scenarios.md, "robot",
// "arena", "barrier", "reference.assignment").
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>

#include <herdbench/control/target_assignment.h>
#include <herdbench/control/unicycle_mapping.h>
#include <herdbench/models/dimension.h>
#include <herdbench/sim/scenario/robot_platform.h>
#include <herdbench/sim/scenario/robot_scenario_file.h>
#include <herdbench/sim/scenario/scenario_error.h>
#include <herdbench/sim/scenario/scenario_field.h>
#include <herdbench/solvers/qp/dense_qp.h>

namespace herdbench {
namespace {

using scenario_reading::Field;
using scenario_reading::FormatNumber;
using scenario_reading::JoinNames;
using scenario_reading::Names;

/// `map`'s number `key` (see Field::Number), or `fallback` when absent.
double Number(const Field& map, const std::string& key, double fallback,
              double lower, bool strict, double upper = HUGE_VAL) {
  const Field field = map.At(key);
  return field.present() ? field.Number(lower, strict, upper) : fallback;
}

bool Flag(const Field& map, const std::string& key, bool fallback) {
  const Field field = map.At(key);
  return field.present() ? field.Flag() : fallback;
}

/// Opens an optional section; false when absent or empty.
bool Open(const Field& section, const Names& allowed) {
  return scenario_reading::OpenSection(
      section, allowed, "a map with fields " + JoinNames(allowed));
}

constexpr double kPi = 3.14159265358979323846;

const Names& RobotFields() {
  static const Names names = {"model",
                              "platform",
                              "collision_distance",
                              "collision_offset",
                              "count_collisions",
                              "count_outside",
                              "noise",
                              "mapping",
                              "linear_gain",
                              "angular_limit",
                              "projection_distance",
                              "diameter",
                              "wheel_radius",
                              "axle_length",
                              "max_wheel_speed",
                              "start_heading",
                              "initialise",
                              "position_tolerance",
                              "heading_tolerance",
                              "initialisation_timeout",
                              "stop_when_herded"};  // moved; refused below
  return names;
}

const Names& NoiseFields() {
  static const Names names = {"position_sd", "heading_sd", "wheel_sd"};
  return names;
}

void ReadNoise(const Field& c, RobotNoise& n) {
  if (!Open(c, NoiseFields())) return;
  n.position_sd = Number(c, "position_sd", n.position_sd, 0.0, false, 1.0);
  n.heading_sd = Number(c, "heading_sd", n.heading_sd, 0.0, false, kPi);
  n.wheel_sd = Number(c, "wheel_sd", n.wheel_sd, 0.0, false, 100.0);
}

const Names& ArenaFields() {
  static const Names names = {"enabled", "width", "height", "margin_x",
                              "margin_y"};
  return names;
}

const Names& BarrierFields() {
  static const Names names = {
      "enabled",   "certificate",         "safety_radius",
      "gain",      "projection_distance", "magnitude_limit",
      "qp_solver", "speed_limit",         "unicycle_speed_limit"};
  return names;
}

void ReadRobot(const Field& c, ScenarioRobot& r) {
  if (!Open(c, RobotFields())) return;
  const Field moved = c.At("stop_when_herded");
  if (moved.present()) {
    moved.Fail(
        "moved to the top level as stop_at_success (it applies to every "
        "scenario now): write stop_at_success: true beside success_radius, "
        "or --set stop_at_success=true");
  }
  r.model = scenario_reading::OptionalChoice(c, "model", kRobotModels,
                                             ParseRobotModel, r.model);
  r.mapping = scenario_reading::OptionalChoice(
      c, "mapping", kSiToUnicycleMethods, ParseSiToUnicycleMethod, r.mapping);
  r.linear_gain = Number(c, "linear_gain", r.linear_gain, 0.0, true);
  r.angular_limit = Number(c, "angular_limit", r.angular_limit, 0.0, true);
  r.projection_distance =
      Number(c, "projection_distance", r.projection_distance, 0.0, true);
  r.diameter = Number(c, "diameter", r.diameter, 0.0, true);
  r.wheel_radius = Number(c, "wheel_radius", r.wheel_radius, 0.0, true);
  r.axle_length = Number(c, "axle_length", r.axle_length, 0.0, true);
  r.max_wheel_speed =
      Number(c, "max_wheel_speed", r.max_wheel_speed, 0.0, true);
  r.collision_distance =
      Number(c, "collision_distance", r.collision_distance, 0.0, true);
  r.collision_offset =
      Number(c, "collision_offset", r.collision_offset, 0.0, false);
  r.count_collisions =
      scenario_reading::OptionalChoice(c, "count_collisions", kCheckCountings,
                                       ParseCheckCounting, r.count_collisions);
  r.count_outside = scenario_reading::OptionalChoice(
      c, "count_outside", kCheckCountings, ParseCheckCounting, r.count_outside);
  ReadNoise(c.At("noise"), r.noise);
  r.start_heading =
      Number(c, "start_heading", r.start_heading, -kPi, false, kPi);
  r.initialise = Flag(c, "initialise", r.initialise);
  r.position_tolerance =
      Number(c, "position_tolerance", r.position_tolerance, 0.0, true);
  r.heading_tolerance =
      Number(c, "heading_tolerance", r.heading_tolerance, 0.0, true);
  r.initialisation_timeout = Number(c, "initialisation_timeout",
                                    r.initialisation_timeout, 0.0, true, 1e6);
}

void ReadArena(const Field& c, ScenarioArena& a) {
  if (!Open(c, ArenaFields())) return;
  a.enabled = Flag(c, "enabled", true);
  a.half_width = 0.5 * Number(c, "width", 2.0 * a.half_width, 0.0, true);
  a.half_height = 0.5 * Number(c, "height", 2.0 * a.half_height, 0.0, true);
  a.margin_x = Number(c, "margin_x", a.margin_x, 0.0, true);
  a.margin_y = Number(c, "margin_y", a.margin_y, 0.0, true);
  if (a.margin_x > a.half_width) {
    c.At("margin_x")
        .Fail("expected a clipping bound <= width / 2 (" +
              FormatNumber(a.half_width) + " m), got " +
              FormatNumber(a.margin_x));
  }
  if (a.margin_y > a.half_height) {
    c.At("margin_y")
        .Fail("expected a clipping bound <= height / 2 (" +
              FormatNumber(a.half_height) + " m), got " +
              FormatNumber(a.margin_y));
  }
}

void ReadBarrier(const Field& c, ScenarioBarrier& b) {
  if (!Open(c, BarrierFields())) return;
  b.enabled = Flag(c, "enabled", true);
  b.certificate =
      scenario_reading::OptionalChoice(c, "certificate", kBarrierCertificates,
                                       ParseBarrierCertificates, b.certificate);
  b.safety_radius = Number(c, "safety_radius", b.safety_radius, 0.0, true);
  b.gain = Number(c, "gain", b.gain, 0.0, true);
  b.projection_distance =
      Number(c, "projection_distance", b.projection_distance, 0.0, true);
  b.magnitude_limit =
      Number(c, "magnitude_limit", b.magnitude_limit, 0.0, true);
  b.speed_limit =
      scenario_reading::OptionalChoice(c, "speed_limit", kBarrierSpeedLimits,
                                       ParseBarrierSpeedLimit, b.speed_limit);
  b.unicycle_speed_limit = scenario_reading::OptionalChoice(
      c, "unicycle_speed_limit", kBarrierSpeedLimits, ParseBarrierSpeedLimit,
      b.unicycle_speed_limit);
  if (b.unicycle_speed_limit == BarrierSpeedLimit::kNone) {
    c.At("unicycle_speed_limit")
        .Fail(
            "expected scale or octagon: the unicycle certificate always "
            "limits the projected velocities, got none");
  }
  const Field qp = c.At("qp_solver");
  if (qp.present()) b.qp_solver = qp.Choice(RegisteredQpSolverNames());
  const auto solver = MakeQpSolver(b.qp_solver);
  if (b.enabled && (!solver || !solver->available())) {
    qp.Fail("the QP backend '" + b.qp_solver +
            "' is not built into this binary");
  }
}

/// Start positions must lie inside the arena's clipping box: the clipping
/// keeps robots inside it, it cannot bring one back in.
void CheckStartsInArena(const std::string& source, const Scenario& s) {
  if (!s.arena.enabled) return;
  auto check = [&](const std::array<double, kDim>& p,
                   const std::string& field) {
    if (std::abs(p[0]) > s.arena.margin_x ||
        std::abs(p[1]) > s.arena.margin_y) {
      throw ScenarioError(source, field,
                          "starts at (" + FormatNumber(p[0]) + ", " +
                              FormatNumber(p[1]) +
                              "), outside the arena's box |x| <= " +
                              FormatNumber(s.arena.margin_x) +
                              ", |y| <= " + FormatNumber(s.arena.margin_y));
    }
  };
  for (int j = 0; j < s.num_evaders(); ++j) {
    check(s.evaders[j].position, "evaders." + std::to_string(j) + ".position");
  }
  for (int i = 0; i < s.num_herders(); ++i)
    check(s.herders[i], "herders." + std::to_string(i));
}

/// The reference's position of evader j at t = 0 in the file's order.
std::array<double, kDim> InitialTarget(const ScenarioReference& r, int j) {
  std::array<double, kDim> p{};
  switch (r.type) {
    case ReferenceKind::kStatic:
      for (int c = 0; c < kDim; ++c) p[c] = r.targets[kDim * j + c];
      break;
    case ReferenceKind::kWaypoints:
      for (int c = 0; c < kDim; ++c)
        p[c] = r.waypoints.front().targets[kDim * j + c];
      break;
    case ReferenceKind::kSinusoid:
      p[0] = r.tracks[j].start[0];
      p[1] = r.tracks[j].start[1];
      break;
  }
  return p;
}

template <typename T>
std::vector<T> PermuteBlocks(const std::vector<T>& in,
                             const std::vector<int>& order, int block) {
  std::vector<T> out(in.size());
  for (std::size_t j = 0; j < order.size(); ++j) {
    for (int c = 0; c < block; ++c)
      out[block * j + c] = in[block * order[j] + c];
  }
  return out;
}

}  // namespace

const std::vector<std::string>& RobotSectionNames() {
  static const Names names = {"robot", "arena", "barrier"};
  return names;
}

void ReadRobotSections(const YAML::Node& root, const std::string& source,
                       Scenario& s) {
  // The platform first: its values are the defaults the fields override.
  const Field robot(root["robot"], "robot", source);
  if (robot.present() && !robot.empty_section()) {
    robot.ExpectMap("a map with fields " + JoinNames(RobotFields()));
    const Field platform = robot.At("platform");
    if (platform.present()) {
      ApplyRobotPlatform(platform.Choice(kRobotPlatforms, ParseRobotPlatform),
                         s.robot, s.barrier);
    }
  }
  ReadRobot(robot, s.robot);
  ReadArena(Field(root["arena"], "arena", source), s.arena);
  ReadBarrier(Field(root["barrier"], "barrier", source), s.barrier);
  if (s.barrier.enabled &&
      s.barrier.certificate != BarrierCertificates::kSingleIntegrator &&
      !s.robot.unicycle()) {
    throw ScenarioError(
        source, "barrier.certificate",
        "the '" + std::string(ToString(s.barrier.certificate)) +
            "' certificate acts on unicycle commands, but robot.model is '" +
            std::string(ToString(s.robot.model)) +
            "'; use single-integrator or set robot.model: unicycle");
  }
  CheckStartsInArena(source, s);
}

void ReadAndApplyAssignment(const YAML::Node& root, const std::string& source,
                            Scenario& s) {
  const Field field(root["reference"]["assignment"], "reference.assignment",
                    source);
  ScenarioReference& r = s.reference;
  if (field.present()) {
    r.assignment =
        field.Choice(kReferenceAssignments, ParseReferenceAssignment);
  }
  const int m = s.num_evaders();
  r.assigned.resize(m);
  for (int j = 0; j < m; ++j) r.assigned[j] = j;
  if (r.assignment != ReferenceAssignment::kHungarian) return;
  if (!TargetAssignmentAvailable()) {
    field.Fail(
        "hungarian assignment is not built into this binary (it needs dlib); "
        "reconfigure "
        "with -DHERDBENCH_WITH_DLIB=ON, or use 'given'");
  }
  Eigen::VectorXd starts(kDim * m), targets(kDim * m);
  for (int j = 0; j < m; ++j) {
    const auto target = InitialTarget(r, j);
    for (int c = 0; c < kDim; ++c) {
      starts[kDim * j + c] = s.evaders[j].position[c];
      targets[kDim * j + c] = target[c];
    }
  }
  try {
    r.assigned = AssignTargets(starts, targets);
  } catch (const std::exception& error) {
    field.Fail(error.what());
  }
  if (r.type == ReferenceKind::kStatic)
    r.targets = PermuteBlocks(r.targets, r.assigned, kDim);
  if (r.type == ReferenceKind::kSinusoid)
    r.tracks = PermuteBlocks(r.tracks, r.assigned, 1);
  for (auto& w : r.waypoints)
    w.targets = PermuteBlocks(w.targets, r.assigned, kDim);
}

}  // namespace herdbench
