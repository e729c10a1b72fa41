// Reading montecarlo.json back and merging the files of one experiment's
// shards (sim/montecarlo/monte_carlo_file.h).
#include <herdbench/sim/montecarlo/monte_carlo_file.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include <herdbench/sim/montecarlo/monte_carlo_json.h>
#include <herdbench/sim/output/atomic_file.h>
#include <herdbench/sim/text/json_input.h>

namespace herdbench {
namespace {

using metrics::Metric;
using monte_carlo_json::Compose;
using monte_carlo_json::Json;
using monte_carlo_json::Key;
using monte_carlo_json::kFormat;
using monte_carlo_json::kIdentityKeys;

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
/// first (sim/text/json_input.h).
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
    // Absent in files written before the stopping rule was recorded.
    const char* stopped = Key(Metric::kStoppedAtSuccess);
    if (row.contains(stopped) && !row.at(stopped).is_null()) {
      const double v = Real(path, row, stopped, where);
      if (!(v > 0)) {
        Fail(path, "field '" + where + stopped +
                       "': expected null or a time > 0 s");
      }
      r.stopped_at_success_s = v;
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
