#include "sim/monte_carlo_file.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "sim/atomic_file.h"
#include "sim/json_input.h"
#include "sim/metric_schema.h"

#ifndef HERDBENCH_GIT_COMMIT
#define HERDBENCH_GIT_COMMIT "unknown"
#endif

namespace herdbench {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "herdbench-montecarlo";
// The keys every shard of one experiment shares, in file order.
const char* const kIdentityKeys[] = {
    "scenario", "settings", "overrides",        "seed",
    "runs",     "perturb",  "herdbench_commit", "solver_library"};

using metrics::Metric;

/// A metric's key in the rows or the aggregate (sim/metric_schema.h).
const char* Key(Metric id) {
  return metrics::Spec(id).montecarlo_key;
}

Json Optional(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json RowJson(const MonteCarloRow& r) {
  Json j;
  j["run"] = r.run;
  j["seed"] = r.seed;
  j[Key(Metric::kSuccess)] = r.success;
  j[Key(Metric::kFinalErrorMax)] = r.final_error_max;
  j[Key(Metric::kSettlingTime)] = Optional(r.settling_time_s);
  j[Key(Metric::kKMean)] = r.k_mean;
  j[Key(Metric::kEtaMean)] = r.eta_mean;
  j[Key(Metric::kTauMean)] = r.tau_mean_s;
  j[Key(Metric::kFailures)] = r.failures;
  j["cpu_limited"] = r.cpu_limited;
  j["failure_class"] = std::string(ToString(r.failure_class));
  j[Key(Metric::kSettledAndStayed)] = r.settled_and_stayed;
  j[Key(Metric::kRootJumpP95)] = Optional(r.root_jump_p95_m);
  j[Key(Metric::kSaturatedShare)] = Optional(r.saturated_share);
  j[Key(Metric::kBranchSwitches)] =
      r.branch_switches ? Json(*r.branch_switches) : Json(nullptr);
  return j;
}

Json AggregateJson(const MonteCarloAggregate& a) {
  Json j;
  j[Key(Metric::kRuns)] = a.runs;
  j[Key(Metric::kSuccesses)] = a.successes;
  j[Key(Metric::kSuccessRate)] = a.success_rate;
  j["success_ci95"] = Json::array({a.success_ci95.low, a.success_ci95.high});
  j[Key(Metric::kStayedSuccesses)] = a.stayed_successes;
  j[Key(Metric::kStayedSuccessRate)] = a.stayed_success_rate;
  j["stayed_success_ci95"] =
      Json::array({a.stayed_success_ci95.low, a.stayed_success_ci95.high});
  Json classes = Json::object();
  for (FailureClass c : kFailureClasses) {
    classes[std::string(ToString(c))] =
        a.failure_classes[static_cast<std::size_t>(c)];
  }
  j["failure_classes"] = std::move(classes);
  j[Key(Metric::kSettledRuns)] = a.settled_runs;
  j[Key(Metric::kCpuLimitedRuns)] = a.cpu_limited_runs;
  j[Key(Metric::kMedianFinalErrorMax)] = Optional(a.median_final_error_max);
  j[Key(Metric::kMedianSettlingTime)] = Optional(a.median_settling_time_s);
  j[Key(Metric::kMedianKMean)] = Optional(a.median_k_mean);
  j[Key(Metric::kMedianEtaMean)] = Optional(a.median_eta_mean);
  j[Key(Metric::kMedianTauMean)] = Optional(a.median_tau_mean_s);
  j[Key(Metric::kMedianRootJumpP95)] = Optional(a.median_root_jump_p95_m);
  j[Key(Metric::kMedianSaturatedShare)] = Optional(a.median_saturated_share);
  j[Key(Metric::kMedianBranchSwitches)] = Optional(a.median_branch_switches);
  return j;
}

Json SettingsJson(const Scenario& s) {
  const bool implicit = s.controller.design != ControllerDesign::kExplicit;
  Json j;
  j["controller"] = std::string(ToString(s.controller.design));
  j["solver"] = implicit ? s.solver.name : "none";
  j["profile"] = implicit ? std::string(ToString(s.solver.profile)) : "none";
  j["integrator"] =
      implicit ? "none" : std::string(ToString(s.controller.integrator));
  j["jacobian"] = std::string(ToString(s.controller.jacobian));
  j["T"] = s.T;
  j["duration"] = s.duration;
  j["steps"] = s.steps();
  j["v_max"] = s.v_max;
  j["success_radius"] = s.success_radius;
  j["K_f"] = s.controller.k_f;
  if (implicit) {
    j["predictor"] = std::string(ToString(s.controller.predictor));
    j["step_limit"] = std::string(ToString(s.controller.step_limit));
    if (s.controller.step_limit == StepLimit::kReachableBox) {
      j["step_limit_factor"] = s.controller.step_limit_factor;
    }
    if (s.controller.step_limit == StepLimit::kPenalty) {
      j["penalty_weight"] = s.controller.penalty_weight;
    }
    if (s.controller.predictor == Predictor::kNearest) {
      j["multistart_starts"] = s.controller.multistart_starts;
      j["multistart_radius"] = s.controller.multistart_radius;
    }
    j["k_max"] = s.solver.k_max;
    j["residual_tolerance"] = s.solver.residual_tolerance;
    j["step_tolerance"] = s.solver.step_tolerance;
    j["time_limit"] = s.solver.time_limit;
    j["solver_options"] = Json::object();
    for (const auto& [key, value] : s.solver.SelectedOptions()) {
      j["solver_options"][key] = value;
    }
  } else {
    j["K_h"] = s.controller.k_h;
    j["mu"] = s.controller.mu;
    j["integrator_abs_tol"] = s.controller.integrator_abs_tol;
    j["integrator_rel_tol"] = s.controller.integrator_rel_tol;
  }
  return j;
}

/// The whole file from its identity keys, shard and rows.
std::string Compose(const Json& identity, const MonteCarloShard& shard,
                    const MonteCarloRunRange& range,
                    const std::vector<MonteCarloRow>& rows) {
  Json j;
  j["format"] = kFormat;
  j["format_version"] = kMonteCarloFormatVersion;
  for (const char* key : kIdentityKeys) j[key] = identity.at(key);
  j["shard"] = Json{{"index", shard.index},
                    {"count", shard.count},
                    {"first_run", range.first},
                    {"end_run", range.end}};
  j["timing_keys"] = MonteCarloTimingKeys();
  j["rows"] = Json::array();
  for (const MonteCarloRow& r : rows) j["rows"].push_back(RowJson(r));
  j["aggregate"] = AggregateJson(AggregateMonteCarlo(rows));
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

// ---- Reading ------------------------------------------------------------

[[noreturn]] void Fail(const std::string& path, const std::string& problem) {
  throw MonteCarloMergeError(path + ": " + problem);
}

std::string Excerpt(const Json& value) {
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > 80) text = text.substr(0, 77) + "...";
  return text;
}

/// The parsed file; the size, file kind and nesting depth are checked
/// first (sim/json_input.h).
Json ParseFile(const std::string& path) {
  std::string text;
  try {
    text = ReadJsonInputFile(path, "a herdbench Monte Carlo file");
  } catch (const JsonInputError& e) {
    Fail(path, "cannot read the file: " + e.problem());
  }
  try {
    CheckJsonText(text, path);
  } catch (const JsonInputError& e) {
    Fail(path, e.problem());
  }
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    Fail(path, std::string("not valid JSON: ") + e.what());
  }
}

const Json& Field(const std::string& path, const Json& object,
                  const std::string& key, const std::string& where) {
  if (!object.is_object() || !object.contains(key)) {
    Fail(path, "field '" + where + key + "' is missing");
  }
  return object.at(key);
}

long long Integer(const std::string& path, const Json& object,
                  const std::string& key, const std::string& where) {
  const Json& v = Field(path, object, key, where);
  if (!v.is_number_integer()) {
    Fail(path, "field '" + where + key + "': expected a whole number, got " +
                   Excerpt(v));
  }
  return v.get<long long>();
}

/// A whole number in [low, INT_MAX]: counts and run numbers are ints, a
/// larger value must not wrap (4294967298 would read as 2).
int Int(const std::string& path, const Json& object, const std::string& key,
        const std::string& where, int low) {
  const Json& v = Field(path, object, key, where);
  constexpr long long kHigh = std::numeric_limits<int>::max();
  long long value = 0;
  bool ok = false;
  if (v.is_number_unsigned()) {
    ok = v.get<std::uint64_t>() <= static_cast<std::uint64_t>(kHigh);
    if (ok) value = v.get<long long>();
  } else if (v.is_number_integer()) {
    value = v.get<long long>();
    ok = true;
  }
  if (!ok || value < low || value > kHigh) {
    Fail(path, "field '" + where + key + "': expected a whole number in [" +
                   std::to_string(low) + ", " + std::to_string(kHigh) +
                   "], got " + Excerpt(v));
  }
  return static_cast<int>(value);
}

/// A number, or NaN for null (how the file writes a NaN).
double Real(const std::string& path, const Json& object, const std::string& key,
            const std::string& where) {
  const Json& v = Field(path, object, key, where);
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) {
    Fail(path, "field '" + where + key + "': expected a number or null, got " +
                   Excerpt(v));
  }
  return v.get<double>();
}

/// Checks the format; returns the parsed file.
Json ReadChecked(const std::string& path, MonteCarloFileContents* out) {
  Json j = ParseFile(path);
  if (!j.is_object() || !j.contains("format") || j["format"] != kFormat) {
    Fail(path, std::string("not a Monte Carlo file (expected \"format\": \"") +
                   kFormat + "\")");
  }
  const long long version = Integer(path, j, "format_version", "");
  if (version != kMonteCarloFormatVersion) {
    Fail(path, "field 'format_version': " + std::to_string(version) +
                   ", this herdbench reads version " +
                   std::to_string(kMonteCarloFormatVersion));
  }
  for (const char* key : kIdentityKeys) Field(path, j, key, "");
  if (!j["scenario"].is_string()) {
    Fail(path, "field 'scenario': expected a string");
  }
  out->scenario = j["scenario"].get<std::string>();
  out->runs = Int(path, j, "runs", "", 1);
  const Json& seed = j["seed"];
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed >= 0)) {
    Fail(path,
         "field 'seed': expected a whole number >= 0, got " + Excerpt(seed));
  }
  out->seed = seed.get<std::uint64_t>();

  const Json& shard = Field(path, j, "shard", "");
  out->shard.index = Int(path, shard, "index", "shard.", 1);
  out->shard.count = Int(path, shard, "count", "shard.", 1);
  out->range.first = Int(path, shard, "first_run", "shard.", 0);
  out->range.end = Int(path, shard, "end_run", "shard.", 0);
  const MonteCarloShard& k = out->shard;
  if (k.index < 1 || k.index > k.count || k.count > out->runs) {
    Fail(path, "field 'shard': shard " + std::to_string(k.index) + "/" +
                   std::to_string(k.count) + " of " +
                   std::to_string(out->runs) + " runs is not a valid shard");
  }
  const MonteCarloRunRange expected = ShardRunRange(out->runs, k);
  if (out->range.first != expected.first || out->range.end != expected.end) {
    Fail(path, "field 'shard': runs " + std::to_string(out->range.first) + "-" +
                   std::to_string(out->range.end - 1) + " are not shard " +
                   std::to_string(k.index) + "/" + std::to_string(k.count) +
                   " of " + std::to_string(out->runs) + " runs (" +
                   std::to_string(expected.first) + "-" +
                   std::to_string(expected.end - 1) + ")");
  }

  const Json& rows = Field(path, j, "rows", "");
  if (!rows.is_array() ||
      rows.size() != static_cast<std::size_t>(out->range.size())) {
    Fail(path,
         "field 'rows': expected " + std::to_string(out->range.size()) +
             " rows (runs " + std::to_string(out->range.first) + "-" +
             std::to_string(out->range.end - 1) + "), got " +
             (rows.is_array() ? std::to_string(rows.size()) : Excerpt(rows)));
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Json& row = rows[i];
    const std::string where = "rows." + std::to_string(i) + ".";
    MonteCarloRow r;
    r.run = Int(path, row, "run", where, 0);
    if (r.run != out->range.first + static_cast<int>(i)) {
      Fail(path, "field '" + where + "run': expected run " +
                     std::to_string(out->range.first + static_cast<int>(i)) +
                     " (rows in run order), got " + std::to_string(r.run));
    }
    const Json& rs = Field(path, row, "seed", where);
    if (!rs.is_number_integer() ||
        rs.get<std::uint64_t>() != MonteCarloRunSeed(out->seed, r.run)) {
      Fail(path, "field '" + where + "seed': " + Excerpt(rs) +
                     " is not the seed of run " + std::to_string(r.run) +
                     " of seed " + std::to_string(out->seed));
    }
    r.seed = rs.get<std::uint64_t>();
    const Json& success = Field(path, row, Key(Metric::kSuccess), where);
    if (!success.is_boolean()) {
      Fail(path, "field '" + where + Key(Metric::kSuccess) +
                     "': expected true or false");
    }
    r.success = success.get<bool>();
    r.final_error_max = Real(path, row, Key(Metric::kFinalErrorMax), where);
    const double settle = Real(path, row, Key(Metric::kSettlingTime), where);
    if (!std::isnan(settle)) r.settling_time_s = settle;
    r.k_mean = Real(path, row, Key(Metric::kKMean), where);
    r.eta_mean = Real(path, row, Key(Metric::kEtaMean), where);
    r.tau_mean_s = Real(path, row, Key(Metric::kTauMean), where);
    r.failures = Int(path, row, Key(Metric::kFailures), where, 0);
    if (row.is_object() && row.contains("cpu_limited")) {  // absent: false
      const Json& limited = row.at("cpu_limited");
      if (!limited.is_boolean()) {
        Fail(path, "field '" + where + "cpu_limited': expected true or false");
      }
      r.cpu_limited = limited.get<bool>();
    }
    const Json& cls = Field(path, row, "failure_class", where);
    const std::optional<FailureClass> parsed =
        cls.is_string() ? ParseFailureClass(cls.get<std::string>())
                        : std::nullopt;
    if (!parsed || (*parsed == FailureClass::kCpuLimited) != r.cpu_limited ||
        (*parsed == FailureClass::kSuccess) != r.success) {
      Fail(path,
           "field '" + where +
               "failure_class': expected one of success, near_miss, "
               "stalled, lost_herd, cpu_limited (success exactly when "
               "'success', cpu_limited exactly when 'cpu_limited'), got " +
               Excerpt(cls));
    }
    r.failure_class = *parsed;
    const Json& stayed =
        Field(path, row, Key(Metric::kSettledAndStayed), where);
    if (!stayed.is_boolean() || (stayed.get<bool>() && !r.success)) {
      Fail(path, "field '" + where + Key(Metric::kSettledAndStayed) +
                     "': expected true or false (true only for a success)");
    }
    r.settled_and_stayed = stayed.get<bool>();
    // The tracking metrics: null for the explicit design (absent in files
    // written before they were recorded).
    for (const Metric id : {Metric::kRootJumpP95, Metric::kSaturatedShare}) {
      const char* key = Key(id);
      if (!row.contains(key) || row.at(key).is_null()) continue;
      const double v = Real(path, row, key, where);
      if (!(v >= 0) || (id == Metric::kSaturatedShare && v > 1)) {
        Fail(path, "field '" + where + key +
                       "': expected null or a number >= 0 (a share <= 1)");
      }
      (id == Metric::kRootJumpP95 ? r.root_jump_p95_m : r.saturated_share) = v;
    }
    const char* switches = Key(Metric::kBranchSwitches);
    if (row.contains(switches) && !row.at(switches).is_null()) {
      r.branch_switches = Int(path, row, switches, where, 0);
    }
    out->rows.push_back(r);
  }
  return j;
}

/// The dotted path of the first place where a and b differ ("" if equal).
std::string FirstDifference(const Json& a, const Json& b,
                            const std::string& path) {
  if (a == b) return "";
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      const std::string sub = path + "." + key;
      if (!b.contains(key)) return sub;
      const std::string d = FirstDifference(value, b.at(key), sub);
      if (!d.empty()) return d;
    }
    for (const auto& [key, value] : b.items()) {
      if (!a.contains(key)) return path + "." + key;
    }
  }
  return path;
}

const Json* At(const Json& j, const std::string& dotted) {
  const Json* p = &j;
  std::size_t start = 0;
  while (start <= dotted.size()) {
    const std::size_t dot = dotted.find('.', start);
    const std::string key = dotted.substr(
        start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!p->is_object() || !p->contains(key)) return nullptr;
    p = &p->at(key);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return p;
}

std::string Runs(int first, int end) {
  return end - first == 1
             ? "run " + std::to_string(first)
             : "runs " + std::to_string(first) + "-" + std::to_string(end - 1);
}

}  // namespace

const std::vector<std::string>& MonteCarloTimingKeys() {
  // The timed metrics of the schema (sim/metric_schema.h).
  static const std::vector<std::string> keys = metrics::TimedMonteCarloKeys();
  return keys;
}

std::string FormatMonteCarloJson(const Scenario& scenario,
                                 const std::vector<ScenarioOverride>& overrides,
                                 const MonteCarloSettings& settings,
                                 const MonteCarloResult& result) {
  Json identity;
  identity["scenario"] = scenario.name;
  identity["settings"] = SettingsJson(scenario);
  identity["settings"]["run_cpu_limit_s"] = settings.run_cpu_limit_s;
  identity["overrides"] = Json::array();
  for (const ScenarioOverride& o : overrides) {
    identity["overrides"].push_back(o.path + "=" + o.value);
  }
  identity["seed"] = settings.seed;
  identity["runs"] = settings.runs;
  identity["perturb"] = settings.perturb;
  identity["herdbench_commit"] = HERDBENCH_GIT_COMMIT;
  identity["solver_library"] = result.solver_library;
  return Compose(identity, settings.shard,
                 ShardRunRange(settings.runs, settings.shard), result.rows);
}

MonteCarloFileContents ReadMonteCarloFile(const std::string& path) {
  MonteCarloFileContents contents;
  ReadChecked(path, &contents);
  return contents;
}

bool IsMonteCarloFile(const std::string& path) {
  try {
    const Json j = ParseFile(path);
    return j.is_object() && j.contains("format") && j["format"] == kFormat;
  } catch (const MonteCarloMergeError&) {
    return false;
  }
}

void MergeMonteCarloFiles(const std::vector<std::string>& input_paths,
                          const std::string& output_path) {
  if (input_paths.empty()) {
    throw MonteCarloMergeError("merge: no Monte Carlo files given");
  }
  struct Input {
    std::string path;
    Json json;
    MonteCarloFileContents contents;
  };
  std::vector<Input> inputs;
  for (const std::string& path : input_paths) {
    Input in;
    in.path = path;
    in.json = ReadChecked(path, &in.contents);
    inputs.push_back(std::move(in));
  }
  const Input& first = inputs.front();
  for (std::size_t i = 1; i < inputs.size(); ++i) {
    for (const char* key : kIdentityKeys) {
      const Json& a = first.json.at(key);
      const Json& b = inputs[i].json.at(key);
      const std::string where = FirstDifference(b, a, key);
      if (where.empty()) continue;
      const Json* here = At(inputs[i].json, where);
      const Json* there = At(first.json, where);
      throw MonteCarloMergeError(
          inputs[i].path + ": field '" + where + "' is " +
          (here ? Excerpt(*here) : "absent") + ", but " +
          (there ? Excerpt(*there) : "absent") + " in " + first.path +
          ": the files are not shards of one experiment (scenario, settings, "
          "overrides, seed, runs, perturb, commit and solver library must "
          "match)");
    }
  }
  std::vector<const Input*> order;
  for (const Input& in : inputs) order.push_back(&in);
  std::stable_sort(order.begin(), order.end(),
                   [](const Input* a, const Input* b) {
                     return a->contents.range.first < b->contents.range.first;
                   });
  const int runs = first.contents.runs;
  int covered = 0;  // runs [0, covered) are held by the files so far
  const Input* previous = nullptr;
  std::vector<MonteCarloRow> rows;
  for (const Input* in : order) {
    const MonteCarloRunRange& r = in->contents.range;
    if (r.first < covered) {
      throw MonteCarloMergeError(in->path + ": overlaps " + previous->path +
                                 ": both hold " +
                                 Runs(r.first, std::min(covered, r.end)) +
                                 " of the " + std::to_string(runs) + " runs");
    }
    if (r.first > covered) {
      throw MonteCarloMergeError(
          "merge: " + Runs(covered, r.first) + " of the " +
          std::to_string(runs) + " runs are missing: no input file holds " +
          (r.first - covered == 1 ? "it" : "them") + " (" +
          std::to_string(inputs.size()) + " files given)");
    }
    rows.insert(rows.end(), in->contents.rows.begin(), in->contents.rows.end());
    covered = r.end;
    previous = in;
  }
  if (covered < runs) {
    throw MonteCarloMergeError("merge: " + Runs(covered, runs) + " of the " +
                               std::to_string(runs) +
                               " runs are missing: no input file holds " +
                               (runs - covered == 1 ? "it" : "them") + " (" +
                               std::to_string(inputs.size()) + " files given)");
  }
  const MonteCarloShard whole;
  WriteFileAtomically(output_path, Compose(first.json, whole,
                                           ShardRunRange(runs, whole), rows));
}

}  // namespace herdbench
