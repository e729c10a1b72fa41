// Scenario files: YAML text -> overrides (--set) -> validated Scenario.
//
// Shape: a small Field cursor (node + dotted path + file name) with typed
// getters that throw ScenarioError naming the file and the field, and one
// short Read* function per section of the format (docs/scenarios.md).
#include "sim/scenario_file.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "sim/text_safety.h"
#include "solvers/solver_registry.h"

#ifndef HERDBENCH_SCENARIOS_DIR
#define HERDBENCH_SCENARIOS_DIR "scenarios"
#endif

namespace herdbench {
namespace {

namespace fs = std::filesystem;
using Names = std::vector<std::string>;

constexpr double kMinHerderEvaderDistance = 1e-6;  // metres
constexpr double kPi = 3.14159265358979323846;

// Size limits (docs/scenarios.md, "Limits"): refused at validation rather
// than found out by running out of memory or time.
constexpr std::size_t kMaxFileBytes = 4u << 20;     // a scenario file
constexpr std::size_t kMaxOverrideBytes = 64u << 10;  // one --set value
constexpr double kMaxSamples = 1e8;                 // duration / T
constexpr std::size_t kMaxAgents = 256;             // evaders, herders
constexpr std::size_t kMaxWaypoints = 100000;
constexpr double kMaxDuration = 1e9;                // seconds
constexpr double kMinRelativeTolerance = 1e-14;     // adaptive integrator
// Quoted input is cut to this many bytes in messages.
constexpr std::size_t kQuoteBytes = 60;

std::string ComposeWhat(const std::string& file, const std::string& field,
                        const std::string& message) {
  const std::string where = Excerpt(file, 200);
  if (field.empty()) return where + ": " + message;
  return where + ": field '" + Excerpt(field, 120) + "': " + message;
}

std::string Quote(const std::string& text) { return Excerpt(text, kQuoteBytes); }

std::string JoinNames(const Names& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::string JoinPath(const std::string& parent, const std::string& child) {
  return parent.empty() ? child : parent + "." + child;
}

std::string FormatNumber(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

// Case-insensitive edit distance, for "did you mean" hints.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string Suggestion(const std::string& given, const Names& allowed) {
  if (given.size() > 64) return "";
  std::string best;
  std::size_t best_distance = 3;  // suggest only close matches (<= 2 edits)
  for (const auto& name : allowed) {
    const std::size_t d = EditDistance(given, name);
    if (d < best_distance && d < given.size()) {
      best = name;
      best_distance = d;
    }
  }
  return best.empty() ? "" : "; did you mean '" + best + "'?";
}

// ---- Scalars -----------------------------------------------------------

enum class NumberParse { kOk, kNotANumber, kNonFinite, kOutOfRange };

// Locale-independent; accepts YAML's .inf/.nan spellings (reported as
// non-finite) and a leading '+'.
NumberParse ParseDouble(std::string text, double* value) {
  std::string lower = text;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == ".inf" || lower == "+.inf" || lower == "-.inf" || lower == ".nan") {
    return NumberParse::kNonFinite;
  }
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.erase(0, 1);
  const char* begin = text.data();
  const char* end = begin + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, *value);
  if (ec == std::errc::result_out_of_range && ptr == end) return NumberParse::kOutOfRange;
  if (ec != std::errc() || ptr != end || text.empty()) return NumberParse::kNotANumber;
  return std::isfinite(*value) ? NumberParse::kOk : NumberParse::kNonFinite;
}

// A plain scalar has the non-specific tag "?"; "!!int" and "!!float" say
// the same as no tag for a number.
bool IsUntagged(const YAML::Node& node) {
  const std::string& tag = node.Tag();
  return tag == "?" || tag.empty() || tag == "tag:yaml.org,2002:int" ||
         tag == "tag:yaml.org,2002:float";
}

/// A number-like scalar: not quoted and not tagged as something else
/// (`!!str 0.01` is text).
bool IsPlainScalar(const YAML::Node& node) {
  return node.IsDefined() && node.IsScalar() && IsUntagged(node);
}

// "got ..." part of a wrong-type message.
std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (an empty value)";
    case YAML::NodeType::Scalar:
      if (node.Tag() == "!") return "the quoted text \"" + Quote(node.Scalar()) + "\"";
      if (!IsUntagged(node)) return "'" + Quote(node.Scalar()) + "' tagged " + Quote(node.Tag());
      return "'" + Quote(node.Scalar()) + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

enum class Bound { kFinite, kPositive, kNonNegative, kOpenUnit };

std::string Expected(Bound bound) {
  switch (bound) {
    case Bound::kFinite:
      return "a finite number";
    case Bound::kPositive:
      return "a finite number > 0";
    case Bound::kNonNegative:
      return "a finite number >= 0";
    case Bound::kOpenUnit:
      return "a number with 0 < value < 1";
  }
  return "a number";
}

bool InBounds(double value, Bound bound) {
  switch (bound) {
    case Bound::kFinite:
      return true;
    case Bound::kPositive:
      return value > 0.0;
    case Bound::kNonNegative:
      return value >= 0.0;
    case Bound::kOpenUnit:
      return value > 0.0 && value < 1.0;
  }
  return false;
}

std::string PointSyntax() { return kDim == 2 ? "[x, y]" : "[x, y, z]"; }

// ---- The cursor ----------------------------------------------------------

/// A node of the scenario tree with its dotted path and the file it came
/// from; every getter throws ScenarioError naming both.
class Field {
 public:
  Field(YAML::Node node, std::string path, const std::string& file)
      : node_(std::move(node)), path_(std::move(path)), file_(&file) {}

  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  bool present() const { return node_.IsDefined(); }
  /// Absent or written with no value (`controller:`): an optional section
  /// that keeps all its defaults.
  bool empty_section() const { return !node_.IsDefined() || node_.IsNull(); }

  /// A child of a map (call ExpectMap first); may be absent.
  Field At(const std::string& key) const {
    return Field(node_[key], JoinPath(path_, key), *file_);
  }
  /// An element of a list (call ExpectList first).
  Field Element(std::size_t index) const {
    return Field(node_[index], JoinPath(path_, std::to_string(index)), *file_);
  }

  [[noreturn]] void Fail(const std::string& message) const {
    throw ScenarioError(*file_, path_, message);
  }

  void ExpectMap(const std::string& what) const {
    if (!present() || !node_.IsMap()) Fail("expected " + what + ", got " + Describe(node_));
  }

  std::size_t ExpectList(const std::string& what) const {
    if (!present() || !node_.IsSequence()) Fail("expected " + what + ", got " + Describe(node_));
    return node_.size();
  }

  /// Calls visit(key, child) for every entry of a map, rejecting keys that
  /// are not plain names and keys given twice.
  template <typename Visit>
  void ForEachEntry(Visit visit) const {
    std::set<std::string> seen;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (!it->first.IsScalar()) {
        Fail("expected field names, got " + Describe(it->first) + " as a key");
      }
      const std::string key = it->first.Scalar();
      Field child(it->second, JoinPath(path_, key), *file_);
      if (!seen.insert(key).second) child.Fail("the field is given twice");
      visit(key, child);
    }
  }

  /// Rejects any key not in `allowed`, listing the allowed ones.
  void AllowOnly(const Names& allowed, const std::string& where = "") const {
    const std::string place =
        !where.empty() ? where : path_.empty() ? "at the top level" : "in '" + path_ + "'";
    ForEachEntry([&](const std::string& key, const Field& child) {
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) return;
      child.Fail("unknown field '" + Quote(key) + "' " + place + "; allowed: " +
                 JoinNames(allowed) + Suggestion(key, allowed));
    });
  }

  double Number(Bound bound) const {
    const std::string expected = "expected " + Expected(bound) + ", got ";
    if (!IsPlainScalar(node_)) Fail(expected + Describe(node_));
    const std::string& text = node_.Scalar();
    double value = 0.0;
    switch (ParseDouble(text, &value)) {
      case NumberParse::kOk:
        break;
      case NumberParse::kNotANumber:
        Fail(expected + Describe(node_));
      case NumberParse::kNonFinite:
        Fail(expected + "'" + Quote(text) + "', which is not a finite number");
      case NumberParse::kOutOfRange:
        Fail(expected + "'" + Quote(text) + "', which is outside the range of a double");
    }
    if (!InBounds(value, bound)) Fail(expected + Quote(text));
    return value;
  }

  /// A whole number in [min, max]; integral floats such as 1e4 are accepted.
  std::uint64_t WholeNumber(std::uint64_t min, std::uint64_t max) const {
    const std::string expected = "expected a whole number >= " + std::to_string(min) +
                                 (max == UINT64_MAX ? "" : " and <= " + std::to_string(max)) +
                                 ", got ";
    if (!IsPlainScalar(node_)) Fail(expected + Describe(node_));
    std::string text = node_.Scalar();
    if (text.size() > 1 && text[0] == '+') text.erase(0, 1);
    std::uint64_t value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size()) {
      double real = 0.0;
      constexpr double kExactLimit = 9007199254740992.0;  // 2^53
      if (ParseDouble(node_.Scalar(), &real) != NumberParse::kOk || real != std::floor(real) ||
          real < 0.0 || real > kExactLimit) {
        Fail(expected + Describe(node_));
      }
      value = static_cast<std::uint64_t>(real);
    }
    if (value < min || value > max) Fail(expected + Quote(node_.Scalar()));
    return value;
  }

  /// Any scalar, as text: valid UTF-8 without control characters (it
  /// reaches outputs, folder names and the terminal).
  std::string Text(const std::string& what) const {
    if (!present() || !node_.IsScalar()) Fail("expected " + what + ", got " + Describe(node_));
    const std::string& text = node_.Scalar();
    if (!IsValidUtf8(text)) {
      Fail("expected " + what + " in valid UTF-8, got '" + Quote(text) +
           "', which is not valid UTF-8");
    }
    if (HasUnsafeCharacters(text)) {
      Fail("expected " + what + " without control characters (line breaks, tabs, escapes), got '" +
           Quote(text) + "'");
    }
    return text;
  }

  std::string Choice(const Names& choices) const {
    const std::string value = Text("one of: " + JoinNames(choices));
    if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
      Fail("expected one of: " + JoinNames(choices) + "; got '" + Quote(value) + "'" +
           Suggestion(value, choices));
    }
    return value;
  }

  std::array<double, kDim> Point() const {
    const std::size_t size = ExpectList(PointSyntax() + ", a list of " + std::to_string(kDim) +
                                        " numbers");
    if (size != static_cast<std::size_t>(kDim)) {
      Fail("expected " + PointSyntax() + " (" + std::to_string(kDim) + " numbers), got a list of " +
           std::to_string(size));
    }
    std::array<double, kDim> point{};
    for (int d = 0; d < kDim; ++d) point[d] = Element(d).Number(Bound::kFinite);
    return point;
  }

 private:
  YAML::Node node_;
  std::string path_;
  const std::string* file_;
};

Field Required(const Field& map, const std::string& key, const std::string& expected) {
  Field field = map.At(key);
  if (!field.present()) field.Fail("missing required field; expected " + expected);
  return field;
}

double OptionalNumber(const Field& map, const std::string& key, Bound bound, double fallback) {
  const Field field = map.At(key);
  return field.present() ? field.Number(bound) : fallback;
}

std::string OptionalChoice(const Field& map, const std::string& key, const Names& choices,
                           const std::string& fallback) {
  const Field field = map.At(key);
  return field.present() ? field.Choice(choices) : fallback;
}

/// Opens an optional map section; false when it is absent or empty.
bool OpenSection(const Field& section, const Names& allowed, const std::string& what) {
  if (section.empty_section()) return false;
  section.ExpectMap(what);
  section.AllowOnly(allowed);
  return true;
}

// ---- Sections ------------------------------------------------------------

const Names& TopLevelNames() {
  static const Names names = {"name",     "description", "T",         "duration",
                              "v_max",    "success_radius", "seed",   "defaults",
                              "evaders",  "herders",     "reference", "controller",
                              "solver"};
  return names;
}

const Names& ModelNames() {
  static const Names names = {"model", "gamma", "alpha", "beta", "sigma", "scare_radius"};
  return names;
}

const Names& EvaderNames() {
  static const Names names = [] {
    Names out = {"position"};
    out.insert(out.end(), ModelNames().begin(), ModelNames().end());
    out.push_back("estimate");
    return out;
  }();
  return names;
}

const Names& ControllerNames() {
  static const Names names = {"design",  "K_f",     "K_h",      "mu",        "integrator",
                              "abs_tol", "rel_tol", "jacobian", "warm_start"};
  return names;
}

const Names& SolverNames() {
  static const Names names = {"name",       "k_max",   "step_tolerance", "residual_tolerance",
                              "time_limit", "profile", "options"};
  return names;
}

std::string DefaultName(const std::string& source) {
  const fs::path file(source);
  std::error_code ec_dir, ec_file;
  const fs::path dir = fs::weakly_canonical(ScenariosDirectory(), ec_dir);
  const fs::path full = fs::weakly_canonical(file, ec_file);
  if (!ec_dir && !ec_file) {
    fs::path relative = full.lexically_relative(dir);
    if (!relative.empty() && *relative.begin() != ".." && *relative.begin() != ".") {
      if (relative.extension() == ".yaml" || relative.extension() == ".yml") {
        relative.replace_extension();
      }
      return relative.generic_string();
    }
  }
  return file.stem().string();
}

void ReadHeader(const Field& top, Scenario& s) {
  const Field name = top.At("name");
  s.name = name.present() ? name.Text("a name such as 'paper/table1-inverse'")
                          : DefaultName(s.source_file);
  const Field description = top.At("description");
  if (description.present()) s.description = description.Text("a line of text");

  s.T = Required(top, "T", "the sample time in seconds, a finite number > 0")
            .Number(Bound::kPositive);
  const Field duration =
      Required(top, "duration", "the simulated time in seconds, a finite number >= T");
  s.duration = duration.Number(Bound::kPositive);
  if (s.duration < s.T) {
    duration.Fail("expected a duration >= T (" + FormatNumber(s.T) + " s), got " +
                  FormatNumber(s.duration));
  }
  if (s.duration > kMaxDuration) {
    duration.Fail("expected a duration of at most " + FormatNumber(kMaxDuration) + " s, got " +
                  FormatNumber(s.duration));
  }
  if (std::round(s.duration / s.T) > kMaxSamples) {
    duration.Fail("duration / T = " + FormatNumber(s.duration / s.T) +
                  " samples, more than a run may have (at most " + FormatNumber(kMaxSamples) +
                  "); raise T or shorten the duration");
  }
  s.v_max = OptionalNumber(top, "v_max", Bound::kPositive, s.v_max);
  s.success_radius = OptionalNumber(top, "success_radius", Bound::kPositive, s.success_radius);
  const Field seed = top.At("seed");
  if (seed.present()) s.seed = seed.WholeNumber(0, UINT64_MAX);
}

/// Reads the model fields present in `map` over `base`.
EvaderParameters ReadModelFields(const Field& map, EvaderParameters p) {
  const Field model = map.At("model");
  if (model.present()) {
    p.kind = *ParseEvaderModelKind(model.Choice(
        {std::string(ToString(EvaderModelKind::kInverse)),
         std::string(ToString(EvaderModelKind::kExponential))}));
  }
  p.gamma = OptionalNumber(map, "gamma", Bound::kPositive, p.gamma);
  p.alpha = OptionalNumber(map, "alpha", Bound::kPositive, p.alpha);
  p.beta = OptionalNumber(map, "beta", Bound::kOpenUnit, p.beta);
  p.sigma = OptionalNumber(map, "sigma", Bound::kPositive, p.sigma);
  p.scare_radius = OptionalNumber(map, "scare_radius", Bound::kPositive, p.scare_radius);
  return p;
}

const char kModelSectionWhat[] =
    "a map of evader model fields (model, gamma, alpha, beta, sigma, scare_radius)";

void ReadEvaders(const Field& top, Scenario& s) {
  EvaderParameters defaults;
  const Field defaults_field = top.At("defaults");
  if (OpenSection(defaults_field, ModelNames(), kModelSectionWhat)) {
    defaults = ReadModelFields(defaults_field, defaults);
  }
  const Field list = Required(top, "evaders", "a list of evaders, each a map with a 'position'");
  const std::size_t m = list.ExpectList("a list of evaders, each a map with a 'position'");
  if (m == 0) list.Fail("at least one evader is needed (m >= 1), got an empty list");
  if (m > kMaxAgents) {
    list.Fail("at most " + std::to_string(kMaxAgents) + " evaders are supported (each sample "
              "solves a dense system of 2n unknowns), got " + std::to_string(m));
  }
  for (std::size_t j = 0; j < m; ++j) {
    const Field entry = list.Element(j);
    entry.ExpectMap("an evader: a map with 'position' and optional model fields");
    entry.AllowOnly(EvaderNames());
    ScenarioEvader evader;
    evader.position = Required(entry, "position", PointSyntax()).Point();
    evader.plant = ReadModelFields(entry, defaults);
    evader.model = evader.plant;
    const Field estimate = entry.At("estimate");
    if (OpenSection(estimate, ModelNames(), kModelSectionWhat)) {
      evader.model = ReadModelFields(estimate, evader.plant);
    }
    s.evaders.push_back(evader);
  }
}

void ReadHerders(const Field& top, Scenario& s) {
  const std::string what = "a list of herder start positions, each " + PointSyntax();
  const Field list = Required(top, "herders", what);
  const std::size_t n = list.ExpectList(what);
  if (n == 0) list.Fail("at least one herder is needed (n >= 1), got an empty list");
  if (n > kMaxAgents) {
    list.Fail("at most " + std::to_string(kMaxAgents) + " herders are supported (each sample "
              "solves a dense system of 2n unknowns), got " + std::to_string(n));
  }
  for (std::size_t i = 0; i < n; ++i) s.herders.push_back(list.Element(i).Point());
}

std::vector<double> ReadTargets(const Field& field, std::size_t m) {
  const std::size_t count = field.ExpectList("a list of " + PointSyntax() + " targets, one per evader");
  if (count != m) {
    field.Fail("expected one target per evader (m = " + std::to_string(m) + "), got " +
               std::to_string(count));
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
  static const Names names = {"start", "speed", "frequency", "amplitude", "phase"};
  field.ExpectMap("a track: a map with 'start' and optional speed, frequency, amplitude, phase");
  field.AllowOnly(names);
  static_assert(kDim == 2, "SinusoidReference::Track::start holds two coordinates");
  SinusoidReference::Track track;
  const auto start = Required(field, "start", PointSyntax()).Point();
  track.start[0] = start[0];
  track.start[1] = start[1];
  track.speed = OptionalNumber(field, "speed", Bound::kFinite, 0.0);
  track.frequency = OptionalNumber(field, "frequency", Bound::kNonNegative, 0.0);
  track.amplitude = OptionalNumber(field, "amplitude", Bound::kNonNegative, 0.5);
  track.phase = OptionalNumber(field, "phase", Bound::kFinite,
                               2.0 * kPi / static_cast<double>(j + 1));
  return track;
}

void ReadTracks(const Field& reference, std::size_t m, ScenarioReference& out) {
  const Field list = Required(reference, "tracks", "a list of tracks, one per evader");
  const std::size_t count = list.ExpectList("a list of tracks, one per evader");
  if (count != m) {
    list.Fail("expected one track per evader (m = " + std::to_string(m) + "), got " +
              std::to_string(count));
  }
  for (std::size_t j = 0; j < m; ++j) out.tracks.push_back(ReadTrack(list.Element(j), j));
}

void ReadWaypoints(const Field& reference, std::size_t m, ScenarioReference& out) {
  static const Names names = {"time", "targets"};
  const std::string what = "a list of waypoints, each {time: SECONDS, targets: [...]}";
  const Field list = Required(reference, "waypoints", what);
  const std::size_t count = list.ExpectList(what);
  if (count == 0) list.Fail("expected at least one waypoint, got an empty list");
  if (count > kMaxWaypoints) {
    list.Fail("expected at most " + std::to_string(kMaxWaypoints) + " waypoints, got " +
              std::to_string(count));
  }
  for (std::size_t k = 0; k < count; ++k) {
    const Field entry = list.Element(k);
    entry.ExpectMap("a waypoint: {time: SECONDS, targets: [[x, y], ...]}");
    entry.AllowOnly(names);
    WaypointReference::Waypoint waypoint;
    const Field time = Required(entry, "time", "the time in seconds, a finite number >= 0");
    waypoint.time = time.Number(Bound::kNonNegative);
    if (k == 0 && waypoint.time != 0.0) {
      time.Fail("the first waypoint must be at time 0 (it holds from the start), got " +
                FormatNumber(waypoint.time));
    }
    if (k > 0 && waypoint.time <= out.waypoints.back().time) {
      time.Fail("waypoint times must be strictly increasing; got " + FormatNumber(waypoint.time) +
                " after " + FormatNumber(out.waypoints.back().time));
    }
    waypoint.targets = ReadTargets(Required(entry, "targets", "one target per evader"), m);
    out.waypoints.push_back(std::move(waypoint));
  }
}

void ReadReference(const Field& top, Scenario& s) {
  const std::string what = "a map with 'type' (static, sinusoid or waypoints) and its fields";
  const Field reference = Required(top, "reference", what);
  reference.ExpectMap(what);
  const std::string type =
      Required(reference, "type", "one of: static, sinusoid, waypoints")
          .Choice({"static", "sinusoid", "waypoints"});
  const std::string data = type == "static" ? "targets" : type == "sinusoid" ? "tracks" : "waypoints";
  reference.AllowOnly({"type", data}, "for reference type '" + type + "'");
  s.reference.type = type;
  const std::size_t m = s.evaders.size();
  if (type == "static") {
    s.reference.targets =
        ReadTargets(Required(reference, "targets", "one " + PointSyntax() + " per evader"), m);
  } else if (type == "sinusoid") {
    ReadTracks(reference, m, s.reference);
  } else {
    ReadWaypoints(reference, m, s.reference);
  }
}

JacobianMethod ReadJacobian(const Field& field) {
  const Names names = {std::string(ToString(JacobianMethod::kAnalytic)),
                       std::string(ToString(JacobianMethod::kCentralDifference)),
                       std::string(ToString(JacobianMethod::kAutoDiff))};
  const std::string text = field.Choice(names);
  const JacobianMethod method = *ParseJacobianMethod(text);
  if (!IsJacobianMethodAvailable(method)) {
    field.Fail("jacobian '" + text +
               "' is not built into this binary (it needs Ceres); reconfigure with "
               "-DHERDBENCH_WITH_CERES=ON, or use 'analytic' or 'numeric'");
  }
  return method;
}

void ReadController(const Field& top, ScenarioController& c) {
  const Field section = top.At("controller");
  if (!OpenSection(section, ControllerNames(), "a map of controller settings")) return;
  c.design = OptionalChoice(section, "design", {"implicit", "explicit"}, c.design);
  c.k_f = OptionalNumber(section, "K_f", Bound::kPositive, c.k_f);
  c.k_h = OptionalNumber(section, "K_h", Bound::kPositive, c.k_h);
  c.mu = OptionalNumber(section, "mu", Bound::kNonNegative, c.mu);
  c.integrator =
      OptionalChoice(section, "integrator", {"euler", "rk4", "adaptive"}, c.integrator);
  c.integrator_abs_tol = OptionalNumber(section, "abs_tol", Bound::kPositive, c.integrator_abs_tol);
  c.integrator_rel_tol = OptionalNumber(section, "rel_tol", Bound::kPositive, c.integrator_rel_tol);
  if (c.integrator_rel_tol < kMinRelativeTolerance) {
    section.At("rel_tol").Fail(
        "expected a relative tolerance >= " + FormatNumber(kMinRelativeTolerance) +
        " (doubles resolve about 1e-16; a smaller one cannot be met), got " +
        FormatNumber(c.integrator_rel_tol));
  }
  const Field jacobian = section.At("jacobian");
  if (jacobian.present()) c.jacobian = ReadJacobian(jacobian);
  c.warm_start = OptionalChoice(section, "warm_start", {"herders", "previous"}, c.warm_start);
}

Names BuiltInSolvers() {
  Names built;
  for (const auto& name : RegisteredSolverNames()) {
    const auto solver = MakeRootSolver(name);
    if (solver && solver->available()) built.push_back(name);
  }
  return built;
}

std::string ReadSolverName(const Field& field) {
  const Names& registered = RegisteredSolverNames();
  const std::string name = field.Text("a solver name, one of: " + JoinNames(registered));
  if (!MakeRootSolver(name)) {
    field.Fail("unknown solver '" + name + "'; expected one of: " + JoinNames(registered) +
               Suggestion(name, registered));
  }
  return name;
}

/// The implicit design runs the root solver: it must be built in and accept
/// the herd's system (wide when n > m).
void CheckSolverFitsHerd(const Field& top, const Scenario& s) {
  if (s.controller.design != "implicit") return;
  const Field field(YAML::Node(), "solver.name", top.file());
  const auto solver = MakeRootSolver(s.solver.name);
  const std::string reason =
      solver->CannotSolve({kDim * s.num_herders(), kDim * s.num_evaders()});
  if (reason.empty()) return;
  if (!solver->available()) {
    field.Fail(reason + "; built-in solvers: " + JoinNames(BuiltInSolvers()));
  }
  field.Fail(reason + ": the herd has " + std::to_string(s.num_herders()) + " herders for " +
             std::to_string(s.num_evaders()) + " evaders; or use the explicit design");
}

void ReadBackendOptions(const Field& field, std::map<std::string, std::string>& options) {
  if (field.empty_section()) return;
  field.ExpectMap("a map of option names to values, e.g. {lambda: 0.1}");
  field.ForEachEntry([&](const std::string& key, const Field& value) {
    options[key] = value.Text("a single value (a number, a word or true/false)");
  });
}

/// solver.options: backend name -> that backend's options.
void ReadSolverOptions(const Field& field,
                       std::map<std::string, std::map<std::string, std::string>>& options) {
  if (field.empty_section()) return;
  field.ExpectMap("a map from backend names to their options, e.g. {lm: {lambda: 0.1}}");
  const Names& registered = RegisteredSolverNames();
  field.ForEachEntry([&](const std::string& backend, const Field& value) {
    if (std::find(registered.begin(), registered.end(), backend) == registered.end()) {
      value.Fail("unknown solver '" + backend + "' (options are grouped by backend name; known: " +
                 JoinNames(registered) + ")");
    }
    ReadBackendOptions(value, options[backend]);
  });
}

void ReadSolver(const Field& top, ScenarioSolver& s) {
  const Field section = top.At("solver");
  if (!OpenSection(section, SolverNames(), "a map of solver settings")) return;
  const Field name = section.At("name");
  if (name.present()) s.name = ReadSolverName(name);
  const Field k_max = section.At("k_max");
  if (k_max.present()) s.k_max = static_cast<int>(k_max.WholeNumber(1, INT_MAX));
  s.step_tolerance = OptionalNumber(section, "step_tolerance", Bound::kNonNegative, s.step_tolerance);
  s.residual_tolerance =
      OptionalNumber(section, "residual_tolerance", Bound::kPositive, s.residual_tolerance);
  s.time_limit = OptionalNumber(section, "time_limit", Bound::kNonNegative, s.time_limit);
  const Field profile = section.At("profile");
  if (profile.present()) {
    const char* expected = "a settings profile: library-defaults or warm-start";
    const std::string text = profile.Text(expected);
    if (!ParseSettingsProfile(text, &s.profile)) {
      profile.Fail(std::string("expected ") + expected + ", got '" + text + "'");
    }
  }
  ReadSolverOptions(section.At("options"), s.options);
}

std::string FormatPoint(const std::array<double, kDim>& p) {
  std::string out = "(";
  for (int d = 0; d < kDim; ++d) out += (d ? ", " : "") + FormatNumber(p[d]);
  return out + ")";
}

void CheckHerd(const Field& top, const Scenario& s) {
  const int m = s.num_evaders();
  const int n = s.num_herders();
  const Field herders = top.At("herders");
  if (n < m) {
    herders.Fail("fewer herders (n = " + std::to_string(n) + ") than evaders (m = " +
                 std::to_string(m) + "): the controller needs n >= m");
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      double squared = 0.0;
      for (int d = 0; d < kDim; ++d) {
        const double diff = s.herders[i][d] - s.evaders[j].position[d];
        squared += diff * diff;
      }
      const double distance = std::sqrt(squared);
      if (distance <= kMinHerderEvaderDistance) {
        herders.Element(i).Fail(
            "herder " + std::to_string(i) + " starts on top of evader " + std::to_string(j) +
            " (evaders." + std::to_string(j) + ".position " + FormatPoint(s.evaders[j].position) +
            "), " + FormatNumber(distance) +
            " m apart; expected more than 1e-06 m (the models are singular there)");
      }
    }
  }
}

Scenario BuildScenario(const YAML::Node& root, const std::string& source) {
  const Field top(root, "", source);
  if (!root.IsDefined() || root.IsNull()) {
    top.Fail("the file is empty; a scenario needs at least T, duration, evaders, herders and "
             "reference");
  }
  top.ExpectMap("a map of scenario fields at the top level");
  top.AllowOnly(TopLevelNames());
  Scenario s;
  s.source_file = source;
  ReadHeader(top, s);
  ReadEvaders(top, s);
  ReadHerders(top, s);
  CheckHerd(top, s);
  ReadReference(top, s);
  ReadController(top, s.controller);
  ReadSolver(top, s.solver);
  CheckSolverFitsHerd(top, s);
  return s;
}

// ---- Text and overrides -------------------------------------------------

[[noreturn]] void ThrowYamlError(const YAML::Exception& e, const std::string& source) {
  std::string where;
  if (!e.mark.is_null()) {
    where = "line " + std::to_string(e.mark.line + 1) + ", column " +
            std::to_string(e.mark.column + 1) + ": ";
  }
  throw ScenarioError(source, "", where + "invalid YAML: " + Quote(e.msg));
}

/// Counts documents through the event parser, at most two, and notices a
/// document that consumed nothing: yaml-cpp 0.7.0 hands out empty documents
/// forever (without reading further) when a document starts with a token
/// it cannot place, such as a ',' at the top level.
class DocumentCounter : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { Event(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Event(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Event(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    Event(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Event(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Event(mark);
  }
  void OnMapEnd() override {}

  /// Starts a document; the previous one's last event is kept to compare.
  void NextDocument() {
    previous_ = last_;
    last_ = YAML::Mark::null_mark();
  }
  /// True when the document just read produced only events at the place the
  /// previous one ended.
  bool Stuck() const {
    return !previous_.is_null() && !last_.is_null() && last_.pos == previous_.pos;
  }
  YAML::Mark last() const { return last_; }

 private:
  void Event(const YAML::Mark& mark) { last_ = mark; }
  YAML::Mark previous_ = YAML::Mark::null_mark();
  YAML::Mark last_ = YAML::Mark::null_mark();
};

/// One YAML document, bounded: the text size is checked first, documents
/// are counted without building them, and only the first is loaded.
YAML::Node LoadDocument(const std::string& text, const std::string& source) {
  if (text.size() > kMaxFileBytes) {
    throw ScenarioError(source, "",
                        "the file is larger than " + std::to_string(kMaxFileBytes) +
                            " bytes, the most a scenario file may have");
  }
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    int documents = 0;
    while (documents < 2) {
      counter.NextDocument();
      if (!parser.HandleNextDocument(counter)) break;
      if (counter.Stuck()) {
        const YAML::Mark at = counter.last();
        throw ScenarioError(source, "",
                            "line " + std::to_string(at.line + 1) + ", column " +
                                std::to_string(at.column + 1) +
                                ": invalid YAML: unexpected text at the top level (such as a "
                                "stray ','); expected a map of scenario fields");
      }
      ++documents;
    }
    if (documents > 1) {
      throw ScenarioError(source, "",
                          "the file holds more than one YAML document (separated by '---'); "
                          "a scenario file holds one");
    }
    return documents == 0 ? YAML::Node() : YAML::Load(text);
  } catch (const YAML::Exception& e) {
    ThrowYamlError(e, source);
  }
}

std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = path.find('.', begin);
    parts.push_back(path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin));
    if (dot == std::string::npos) return parts;
    begin = dot + 1;
  }
}

std::optional<std::size_t> ParseIndex(const std::string& text) {
  std::size_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

std::string SetText(const ScenarioOverride& o) {
  return "--set " + Excerpt(o.path, 80) + "=" + Quote(o.value);
}

YAML::Node LoadOverrideValue(const ScenarioOverride& o) {
  if (o.value.size() > kMaxOverrideBytes) {
    throw ScenarioError("--set", o.path,
                        "the value has " + std::to_string(o.value.size()) +
                            " bytes; a --set value may have at most " +
                            std::to_string(kMaxOverrideBytes));
  }
  try {
    // The same guard as for files: one document, no parser loop.
    return LoadDocument(o.value, "--set");
  } catch (const ScenarioError& e) {
    throw ScenarioError("--set", o.path,
                        "the value '" + Quote(o.value) + "' is not valid YAML: " + e.message());
  }
}

/// Writes one override into the tree. List indices must exist; missing map
/// keys are created (validation then rejects names the format lacks).
void ApplyOverride(YAML::Node& root, const ScenarioOverride& o, const std::string& source) {
  const YAML::Node value = LoadOverrideValue(o);
  const std::vector<std::string> parts = SplitPath(o.path);
  YAML::Node current = root;
  std::string here;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    const std::string parent = here.empty() ? "the top level" : "'" + here + "'";
    const std::string next = JoinPath(here, part);
    const bool last = k + 1 == parts.size();
    if (current.IsSequence()) {
      const std::optional<std::size_t> index = ParseIndex(part);
      const std::size_t size = current.size();
      if (!index) {
        throw ScenarioError(source, next,
                            SetText(o) + ": " + parent + " is a list of " + std::to_string(size) +
                                " element(s); index it with a number, e.g. " + JoinPath(here, "0"));
      }
      if (*index >= size) {
        throw ScenarioError(source, next,
                            SetText(o) + ": index " + part + " is out of range: " + parent +
                                " has " + std::to_string(size) + " element(s)" +
                                (size ? " (0 to " + std::to_string(size - 1) + ")" : ""));
      }
      if (last) {
        current[*index] = value;
        return;
      }
      YAML::Node child = current[*index];
      current.reset(child);
    } else if (current.IsMap()) {
      if (last) {
        current[part] = value;
        return;
      }
      const YAML::Node& lookup = current;
      const YAML::Node existing = lookup[part];
      if (!existing.IsDefined() || existing.IsNull()) current[part] = YAML::Node(YAML::NodeType::Map);
      YAML::Node child = current[part];
      current.reset(child);
    } else {
      throw ScenarioError(source, here,
                          SetText(o) + ": " + parent + " holds a single value, not fields or a list, " +
                              "so it has no '" + part + "'");
    }
    here = next;
  }
}

bool IsPathPrefix(const std::string& prefix, const std::string& path) {
  if (prefix.empty() || path.compare(0, prefix.size(), prefix) != 0) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '.';
}

}  // namespace

// ---- Public API ----------------------------------------------------------

ScenarioError::ScenarioError(std::string file, std::string field, std::string message)
    : std::runtime_error(ComposeWhat(file, field, message)),
      file_(std::move(file)),
      field_(std::move(field)),
      message_(std::move(message)) {}

ScenarioOverride ParseOverride(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) {
    throw ScenarioError("--set", "",
                        "expected PATH=VALUE (e.g. --set solver.k_max=10), got '" +
                            Quote(text) + "' without '='");
  }
  std::string path = text.substr(0, equals);
  const auto not_space = [](unsigned char c) { return !std::isspace(c); };
  path.erase(path.begin(), std::find_if(path.begin(), path.end(), not_space));
  path.erase(std::find_if(path.rbegin(), path.rend(), not_space).base(), path.end());
  if (path.empty()) {
    throw ScenarioError("--set", "",
                        "expected PATH=VALUE with a dotted field path before '=' (e.g. "
                        "solver.k_max=10), got '" + Quote(text) + "'");
  }
  for (const auto& part : SplitPath(path)) {
    if (part.empty()) {
      throw ScenarioError("--set", path,
                          "the path has an empty part; separate names with single dots, e.g. "
                          "solver.k_max or evaders.0.gamma");
    }
  }
  return {path, text.substr(equals + 1)};
}

std::string ScenariosDirectory() {
  const char* env = std::getenv("HERDBENCH_SCENARIOS");
  if (env && *env) return env;
  return HERDBENCH_SCENARIOS_DIR;
}

std::string ResolveScenarioPath(const std::string& argument) {
  if (argument.empty()) {
    throw ScenarioError("(empty scenario argument)", "",
                        "expected a scenario file or name; run `herdbench list` to see the "
                        "scenarios");
  }
  std::error_code ec;
  if (fs::is_regular_file(argument, ec)) return argument;
  const fs::path dir = ScenariosDirectory();
  const fs::path by_name = dir / argument;
  const fs::path with_extension = dir / (argument + ".yaml");
  for (const fs::path& candidate : {by_name, with_extension}) {
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  }
  std::string message = fs::is_directory(argument, ec) ? "is a folder, not a scenario file"
                                                       : "no such scenario file";
  message += " (looked for '" + argument + "', '" + by_name.string() + "' and '" +
             with_extension.string() + "'); run `herdbench list` to see the scenarios";
  throw ScenarioError(argument, "", message);
}

Scenario LoadScenario(const std::string& path, const std::vector<ScenarioOverride>& overrides) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw ScenarioError(path, "", "no such file");
  if (fs::is_directory(status)) throw ScenarioError(path, "", "is a folder, not a scenario file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, "", "cannot open the file for reading");
  // Read at most one byte more than a scenario may have (LoadDocument
  // reports the size), so a huge file or device is not read whole.
  std::string text(kMaxFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ScenarioError(path, "", "could not read the file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  return ParseScenario(text, path, overrides);
}

Scenario ParseScenario(const std::string& yaml_text, const std::string& source,
                       const std::vector<ScenarioOverride>& overrides) {
  YAML::Node root = LoadDocument(yaml_text, source);
  if (!overrides.empty() && root.IsNull()) root.reset(YAML::Node(YAML::NodeType::Map));
  if (root.IsMap()) {
    for (const auto& o : overrides) ApplyOverride(root, o, source);
  }
  try {
    return BuildScenario(root, source);
  } catch (const ScenarioError& e) {
    for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
      if (IsPathPrefix(it->path, e.field())) {
        throw ScenarioError(e.file(), e.field(), e.message() + " (from " + SetText(*it) + ")");
      }
    }
    throw;
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, "", "could not read the YAML: " + Quote(e.msg));
  }
}

}  // namespace herdbench
