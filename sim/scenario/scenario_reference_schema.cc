// The `reference` section of the scenario schema
// (sim/scenario/scenario_schema.h): static targets, sinusoid tracks or
// waypoints, one entry per evader.
#include <cstddef>
#include <string>
#include <vector>

#include <herdbench/sim/scenario/scenario_field.h>
#include <herdbench/sim/scenario/scenario_schema.h>

namespace herdbench::scenario_reading {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxWaypoints = 100000;  // docs/scenarios.md, "Limits"

std::vector<double> ReadTargets(const Field& field, std::size_t m) {
  const std::size_t count = field.ExpectList("a list of " + PointSyntax() +
                                             " targets, one per evader");
  if (count != m) {
    field.Fail("expected one target per evader (m = " + std::to_string(m) +
               "), got " + std::to_string(count));
  }
  std::vector<double> targets;
  targets.reserve(kDim * m);
  for (std::size_t j = 0; j < m; ++j) {
    const auto point = field.Element(j).Point();
    targets.insert(targets.end(), point.begin(), point.end());
  }
  return targets;
}

SinusoidReference::Track ReadTrack(const Field& field, std::size_t j) {
  static const Names names = {"start",     "speed", "frequency",
                              "amplitude", "phase", "hold"};
  field.ExpectMap(
      "a track: a map with 'start' and optional speed, frequency, amplitude, "
      "phase");
  field.AllowOnly(names);
  static_assert(kDim == 2,
                "SinusoidReference::Track::start holds two coordinates");
  SinusoidReference::Track track;
  const auto start = Required(field, "start", PointSyntax()).Point();
  track.start[0] = start[0];
  track.start[1] = start[1];
  track.speed = OptionalNumber(field, "speed", Bound::kFinite, 0.0);
  track.frequency =
      OptionalNumber(field, "frequency", Bound::kNonNegative, 0.0);
  track.amplitude =
      OptionalNumber(field, "amplitude", Bound::kNonNegative, 0.5);
  track.phase = OptionalNumber(field, "phase", Bound::kFinite,
                               2.0 * kPi / static_cast<double>(j + 1));
  track.hold = OptionalNumber(field, "hold", Bound::kNonNegative, 0.0);
  return track;
}

void ReadTracks(const Field& reference, std::size_t m, ScenarioReference& out) {
  const Field list =
      Required(reference, "tracks", "a list of tracks, one per evader");
  const std::size_t count = list.ExpectList("a list of tracks, one per evader");
  if (count != m) {
    list.Fail("expected one track per evader (m = " + std::to_string(m) +
              "), got " + std::to_string(count));
  }
  for (std::size_t j = 0; j < m; ++j)
    out.tracks.push_back(ReadTrack(list.Element(j), j));
}

void ReadWaypoints(const Field& reference, std::size_t m,
                   ScenarioReference& out) {
  static const Names names = {"time", "targets"};
  const std::string what =
      "a list of waypoints, each {time: SECONDS, targets: [...]}";
  const Field list = Required(reference, "waypoints", what);
  const std::size_t count = list.ExpectList(what);
  if (count == 0)
    list.Fail("expected at least one waypoint, got an empty list");
  if (count > kMaxWaypoints) {
    list.Fail("expected at most " + std::to_string(kMaxWaypoints) +
              " waypoints, got " + std::to_string(count));
  }
  for (std::size_t k = 0; k < count; ++k) {
    const Field entry = list.Element(k);
    entry.ExpectMap("a waypoint: {time: SECONDS, targets: [[x, y], ...]}");
    entry.AllowOnly(names);
    WaypointReference::Waypoint waypoint;
    const Field time =
        Required(entry, "time", "the time in seconds, a finite number >= 0");
    waypoint.time = time.Number(Bound::kNonNegative);
    if (k == 0 && waypoint.time != 0.0) {
      time.Fail(
          "the first waypoint must be at time 0 (it holds from the start), "
          "got " +
          FormatNumber(waypoint.time));
    }
    if (k > 0 && waypoint.time <= out.waypoints.back().time) {
      time.Fail("waypoint times must be strictly increasing; got " +
                FormatNumber(waypoint.time) + " after " +
                FormatNumber(out.waypoints.back().time));
    }
    waypoint.targets =
        ReadTargets(Required(entry, "targets", "one target per evader"), m);
    out.waypoints.push_back(std::move(waypoint));
  }
}

}  // namespace

void ReadReference(const Field& top, Scenario& s) {
  const std::string what =
      "a map with 'type' (static, sinusoid or waypoints) and its fields";
  const Field reference = Required(top, "reference", what);
  reference.ExpectMap(what);
  const ReferenceKind type =
      Required(reference, "type", "one of: static, sinusoid, waypoints")
          .Choice(kReferenceKinds, ParseReferenceKind);
  s.reference.type = type;
  const std::size_t m = s.evaders.size();
  const std::string for_type =
      "for reference type '" + std::string(ToString(type)) + "'";
  switch (type) {
    case ReferenceKind::kStatic:
      reference.AllowOnly({"type", "targets", "assignment"}, for_type);
      s.reference.targets =
          ReadTargets(Required(reference, "targets",
                               "one " + PointSyntax() + " per evader"),
                      m);
      break;
    case ReferenceKind::kSinusoid:
      reference.AllowOnly({"type", "tracks", "assignment"}, for_type);
      ReadTracks(reference, m, s.reference);
      break;
    case ReferenceKind::kWaypoints:
      reference.AllowOnly({"type", "waypoints", "assignment"}, for_type);
      ReadWaypoints(reference, m, s.reference);
      break;
  }
}

}  // namespace herdbench::scenario_reading
