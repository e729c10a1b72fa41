// Reading the robot sections of a scenario (docs/scenarios.md, "robot",
// "arena", "barrier", "reference.assignment").
#include "sim/robot_scenario_file.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "control/target_assignment.h"
#include "control/unicycle_mapping.h"
#include "models/dimension.h"
#include "sim/scenario_file.h"
#include "solvers/qp/dense_qp.h"

namespace herdbench {
namespace {

using Names = std::vector<std::string>;

std::string Join(const Names& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::string Format(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

/// A node with its dotted path; getters throw ScenarioError naming both.
class Cursor {
 public:
  Cursor(YAML::Node node, std::string path, const std::string& file)
      : node_(std::move(node)), path_(std::move(path)), file_(file) {}

  bool present() const { return node_.IsDefined(); }
  bool empty_section() const { return !node_.IsDefined() || node_.IsNull(); }
  Cursor At(const std::string& key) const {
    return Cursor(node_[key], path_ + "." + key, file_);
  }
  [[noreturn]] void Fail(const std::string& message) const {
    throw ScenarioError(file_, path_, message);
  }
  std::string Got() const {
    if (!node_.IsDefined() || node_.IsNull()) return "nothing";
    if (node_.IsSequence()) return "a list";
    if (node_.IsMap()) return "a map";
    if (node_.Tag() == "!") return "the quoted text \"" + node_.Scalar() + "\"";
    return "'" + node_.Scalar() + "'";
  }
  /// A map whose keys are all in `allowed`.
  void ExpectMapOf(const Names& allowed) const {
    if (!node_.IsMap())
      Fail("expected a map with fields " + Join(allowed) + ", got " + Got());
    std::set<std::string> seen;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (!it->first.IsScalar()) Fail("expected field names as keys");
      const std::string key = it->first.Scalar();
      const Cursor child(it->second, path_ + "." + key, file_);
      if (!seen.insert(key).second) child.Fail("the field is given twice");
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        child.Fail("unknown field '" + key + "' in '" + path_ +
                   "'; allowed: " + Join(allowed));
      }
    }
  }
  /// A plain (unquoted) finite number with lower <= value (strictly when
  /// `strict`), and value <= upper.
  double Number(double lower, bool strict, double upper = HUGE_VAL) const {
    const std::string expected =
        "expected a finite number " + std::string(strict ? "> " : ">= ") +
        Format(lower) + (upper < HUGE_VAL ? " and <= " + Format(upper) : "") +
        ", got ";
    const std::string& tag = node_.Tag();
    const bool plain =
        node_.IsDefined() && node_.IsScalar() &&
        (tag == "?" || tag.empty() || tag == "tag:yaml.org,2002:int" ||
         tag == "tag:yaml.org,2002:float");
    double value = 0.0;
    if (!plain || !YAML::convert<double>::decode(node_, value))
      Fail(expected + Got());
    if (!std::isfinite(value))
      Fail(expected + Got() + ", which is not a finite number");
    if ((strict ? !(value > lower) : !(value >= lower)) || value > upper) {
      Fail(expected + Got());
    }
    return value;
  }
  double Number(double fallback, double lower, bool strict,
                double upper = HUGE_VAL) const {
    return present() ? Number(lower, strict, upper) : fallback;
  }
  std::string Choice(const Names& choices, const std::string& fallback) const {
    if (!present()) return fallback;
    const std::string value = node_.IsScalar() ? node_.Scalar() : "";
    if (!node_.IsScalar() ||
        std::find(choices.begin(), choices.end(), value) == choices.end()) {
      Fail("expected one of: " + Join(choices) + "; got " + Got());
    }
    return value;
  }
  /// One of an enum's `values`, spelled as their ToString, turned into the
  /// value by `parse` (the enum's Parse); `fallback` when absent.
  template <typename Enum, std::size_t N>
  Enum Choice(const std::array<Enum, N>& values,
              std::optional<Enum> (*parse)(std::string_view), Enum fallback) const {
    if (!present()) return fallback;
    Names names;
    for (const Enum value : values) names.emplace_back(ToString(value));
    return *parse(Choice(names, ""));
  }
  bool Flag(bool fallback) const {
    if (!present()) return fallback;
    bool value = false;
    if (!node_.IsScalar() || node_.Tag() == "!" ||
        !YAML::convert<bool>::decode(node_, value)) {
      Fail("expected true or false, got " + Got());
    }
    return value;
  }

 private:
  YAML::Node node_;
  std::string path_;
  const std::string& file_;
};

constexpr double kPi = 3.14159265358979323846;

const Names& RobotFields() {
  static const Names names = {"model",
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
                              "stop_when_herded"};
  return names;
}

const Names& ArenaFields() {
  static const Names names = {"enabled", "width", "height", "margin_x",
                              "margin_y"};
  return names;
}

const Names& BarrierFields() {
  static const Names names = {
      "enabled",  "certificate",         "safety_radius",
      "gain",     "projection_distance", "magnitude_limit",
      "qp_solver"};
  return names;
}

void ReadRobot(const Cursor& c, ScenarioRobot& r) {
  if (c.empty_section()) return;
  c.ExpectMapOf(RobotFields());
  r.model = c.At("model").Choice(kRobotModels, ParseRobotModel, r.model);
  r.mapping = c.At("mapping").Choice(kSiToUnicycleMethods, ParseSiToUnicycleMethod,
                                     r.mapping);
  r.linear_gain = c.At("linear_gain").Number(r.linear_gain, 0.0, true);
  r.angular_limit = c.At("angular_limit").Number(r.angular_limit, 0.0, true);
  r.projection_distance =
      c.At("projection_distance").Number(r.projection_distance, 0.0, true);
  r.diameter = c.At("diameter").Number(r.diameter, 0.0, true);
  r.wheel_radius = c.At("wheel_radius").Number(r.wheel_radius, 0.0, true);
  r.axle_length = c.At("axle_length").Number(r.axle_length, 0.0, true);
  r.max_wheel_speed =
      c.At("max_wheel_speed").Number(r.max_wheel_speed, 0.0, true);
  r.start_heading =
      c.At("start_heading").Number(r.start_heading, -kPi, false, kPi);
  r.initialise = c.At("initialise").Flag(r.initialise);
  r.position_tolerance =
      c.At("position_tolerance").Number(r.position_tolerance, 0.0, true);
  r.heading_tolerance =
      c.At("heading_tolerance").Number(r.heading_tolerance, 0.0, true);
  r.initialisation_timeout =
      c.At("initialisation_timeout")
          .Number(r.initialisation_timeout, 0.0, true, 1e6);
  r.stop_when_herded = c.At("stop_when_herded").Flag(r.stop_when_herded);
}

void ReadArena(const Cursor& c, ScenarioArena& a) {
  if (c.empty_section()) return;
  c.ExpectMapOf(ArenaFields());
  a.enabled = c.At("enabled").Flag(true);
  a.half_width = 0.5 * c.At("width").Number(2.0 * a.half_width, 0.0, true);
  a.half_height = 0.5 * c.At("height").Number(2.0 * a.half_height, 0.0, true);
  const Cursor mx = c.At("margin_x"), my = c.At("margin_y");
  a.margin_x = mx.Number(a.margin_x, 0.0, true);
  a.margin_y = my.Number(a.margin_y, 0.0, true);
  if (a.margin_x > a.half_width) {
    mx.Fail("expected a clipping bound <= width / 2 (" + Format(a.half_width) +
            " m), got " + Format(a.margin_x));
  }
  if (a.margin_y > a.half_height) {
    my.Fail("expected a clipping bound <= height / 2 (" +
            Format(a.half_height) + " m), got " + Format(a.margin_y));
  }
}

void ReadBarrier(const Cursor& c, ScenarioBarrier& b) {
  if (c.empty_section()) return;
  c.ExpectMapOf(BarrierFields());
  b.enabled = c.At("enabled").Flag(true);
  b.certificate = c.At("certificate")
                      .Choice(kBarrierCertificates, ParseBarrierCertificates, b.certificate);
  b.safety_radius = c.At("safety_radius").Number(b.safety_radius, 0.0, true);
  b.gain = c.At("gain").Number(b.gain, 0.0, true);
  b.projection_distance =
      c.At("projection_distance").Number(b.projection_distance, 0.0, true);
  b.magnitude_limit =
      c.At("magnitude_limit").Number(b.magnitude_limit, 0.0, true);
  const Cursor qp = c.At("qp_solver");
  b.qp_solver = qp.Choice(RegisteredQpSolverNames(), b.qp_solver);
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
      throw ScenarioError(
          source, field,
          "starts at (" + Format(p[0]) + ", " + Format(p[1]) +
              "), outside the arena's box |x| <= " + Format(s.arena.margin_x) +
              ", |y| <= " + Format(s.arena.margin_y));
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
      for (int c = 0; c < kDim; ++c) p[c] = r.waypoints.front().targets[kDim * j + c];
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
  ReadRobot(Cursor(root["robot"], "robot", source), s.robot);
  ReadArena(Cursor(root["arena"], "arena", source), s.arena);
  ReadBarrier(Cursor(root["barrier"], "barrier", source), s.barrier);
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
  const Cursor field(root["reference"]["assignment"], "reference.assignment",
                     source);
  ScenarioReference& r = s.reference;
  r.assignment = field.Choice(kReferenceAssignments, ParseReferenceAssignment,
                              r.assignment);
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
