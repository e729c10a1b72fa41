#include "bench/results/benchmark_entry_reader.h"

#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "bench/results/google_benchmark_json.h"
#include <herdbench/sim/text/text_safety.h>

namespace herdbench::results {

using Json = nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

// ---- Typed field access -----------------------------------------------------

/// Short description of a value for messages: "a string (\"abc\")".
std::string Describe(const Json& v) {
  if (v.is_number_float() && !std::isfinite(v.get<double>())) {
    const double d = v.get<double>();
    return std::string("a number (") +
           (std::isnan(d) ? "NaN"
            : d > 0       ? "Infinity"
                          : "-Infinity") +
           ")";
  }
  std::string text = v.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > 40) text = Excerpt(text, 40);
  const std::string type = v.type_name();
  const bool vowel = type == "object" || type == "array";
  return std::string(vowel ? "an " : "a ") + type + " (" + text + ")";
}

/// Context values as text: strings as they are, non-finite numbers by
/// their token, everything else as compact JSON.
std::string ContextText(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float() && !std::isfinite(v.get<double>())) {
    const double d = v.get<double>();
    return std::isnan(d) ? "NaN" : d > 0 ? "Infinity" : "-Infinity";
  }
  return v.dump();
}

namespace {

class EntryReader {
 public:
  EntryReader(const Json& entry, std::string path, const std::string& source)
      : entry_(entry), path_(std::move(path)), source_(source) {}

  const Json* Find(const char* key) const {
    const auto it = entry_.find(key);
    return it == entry_.end() ? nullptr : &*it;
  }
  [[noreturn]] void Fail(const std::string& key,
                         const std::string& message) const {
    throw ResultsError(source_, path_ + "." + key, message);
  }

  std::string String(const char* key, const std::string& fallback) const {
    const Json* v = Find(key);
    if (v == nullptr) return fallback;
    if (!v->is_string()) Fail(key, "expected a string, got " + Describe(*v));
    return v->get<std::string>();
  }
  /// A name: printed to the terminal and into Markdown tables, so control
  /// characters and invalid UTF-8 are refused.
  std::string Name(const char* key, const std::string& fallback) const {
    std::string text = String(key, fallback);
    if (HasUnsafeCharacters(text)) {
      Fail(
          key,
          "expected a name without control characters, in valid UTF-8, got \"" +
              Excerpt(text) + "\"");
    }
    return text;
  }
  /// Free text (a message): control characters and invalid UTF-8 escaped.
  std::string Message(const char* key) const {
    const std::string text = String(key, "");
    return HasUnsafeCharacters(text) ? Excerpt(text, 4096) : text;
  }
  bool Bool(const char* key, bool fallback) const {
    const Json* v = Find(key);
    if (v == nullptr) return fallback;
    if (!v->is_boolean())
      Fail(key, "expected true or false, got " + Describe(*v));
    return v->get<bool>();
  }
  long Integer(const char* key, long fallback) const {
    const Json* v = Find(key);
    if (v == nullptr) return fallback;
    if (v->is_number_integer()) return v->get<long>();
    if (v->is_number_float()) {
      const double d = v->get<double>();
      if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 1e15) {
        return static_cast<long>(d);
      }
    }
    Fail(key, "expected an integer, got " + Describe(*v));
  }
  double Number(const std::string& key, double fallback) const {
    const auto it = entry_.find(key);
    if (it == entry_.end()) return fallback;
    return NumberValue(*it, key);
  }
  double NumberValue(const Json& v, const std::string& key) const {
    if (v.is_null()) return kNaN;
    if (v.is_number()) return v.get<double>();
    Fail(key,
         "expected a number (NaN, Infinity, -Infinity or null allowed), "
         "got " +
             Describe(v));
  }

 private:
  const Json& entry_;
  std::string path_;
  const std::string& source_;
};

// The fixed fields Google Benchmark 1.7.1 writes in a benchmark entry
// (json_reporter.cc); every other key is a user counter.
const std::set<std::string>& KnownFields() {
  static const std::set<std::string> fields = {"name",
                                               "family_index",
                                               "per_family_instance_index",
                                               "run_name",
                                               "run_type",
                                               "repetitions",
                                               "repetition_index",
                                               "threads",
                                               "aggregate_name",
                                               "aggregate_unit",
                                               "error_occurred",
                                               "error_message",
                                               "iterations",
                                               "real_time",
                                               "cpu_time",
                                               "time_unit",
                                               "label",
                                               "big_o",
                                               "cpu_coefficient",
                                               "real_coefficient",
                                               "rms",
                                               "allocs_per_iter",
                                               "max_bytes_used"};
  return fields;
}

double SecondsPerUnit(const std::string& unit) {
  if (unit == "ns") return 1e-9;
  if (unit == "us") return 1e-6;
  if (unit == "ms") return 1e-3;
  if (unit == "s") return 1.0;
  return 0;
}

}  // namespace

BenchmarkEntry ReadEntry(const Json& j, const std::string& path,
                         const std::string& source) {
  if (!j.is_object()) {
    throw ResultsError(
        source, path,
        "expected a benchmark entry (an object), got " + Describe(j));
  }
  const EntryReader r(j, path, source);
  BenchmarkEntry e;
  const Json* name = r.Find("name");
  if (name == nullptr) r.Fail("name", "missing; every entry needs a name");
  e.name = r.Name("name", "");
  e.run_type = r.Name("run_type", "iteration");
  if (e.run_type != "iteration" && e.run_type != "aggregate") {
    r.Fail("run_type", "expected \"iteration\" or \"aggregate\", got \"" +
                           Excerpt(e.run_type) + "\"");
  }
  e.aggregate_name = r.Name("aggregate_name", "");
  r.String("aggregate_unit", "");
  r.String("big_o", "");
  std::string default_run_name = e.name;
  const std::string suffix = "_" + e.aggregate_name;
  if (e.is_aggregate() && !e.aggregate_name.empty() &&
      e.name.size() > suffix.size() &&
      e.name.compare(e.name.size() - suffix.size(), suffix.size(), suffix) ==
          0) {
    default_run_name = e.name.substr(0, e.name.size() - suffix.size());
  }
  e.run_name = r.Name("run_name", default_run_name);
  e.base_name = StripBenchmarkSuffixes(e.run_name);
  r.Integer("family_index", 0);
  r.Integer("per_family_instance_index", 0);
  r.Integer("threads", 1);
  e.repetitions = static_cast<int>(r.Integer("repetitions", 1));
  e.repetition_index = static_cast<int>(r.Integer("repetition_index", -1));
  e.error_occurred = r.Bool("error_occurred", false);
  e.error_message = r.Message("error_message");
  e.label = r.Message("label");
  e.iterations = r.Number("iterations", 0);
  e.real_time = r.Number("real_time", kNaN);
  e.cpu_time = r.Number("cpu_time", kNaN);
  for (const char* key : {"cpu_coefficient", "real_coefficient", "rms",
                          "allocs_per_iter", "max_bytes_used"}) {
    r.Number(key, 0);
  }
  e.time_unit = r.String("time_unit", "ns");
  const double scale = SecondsPerUnit(e.time_unit);
  if (scale == 0) {
    r.Fail("time_unit", "expected \"ns\", \"us\", \"ms\" or \"s\", got \"" +
                            Excerpt(e.time_unit) + "\"");
  }
  e.real_time_s = e.real_time * scale;
  e.cpu_time_s = e.cpu_time * scale;

  for (const auto& [key, value] : j.items()) {
    const auto mark = key.find(kDuplicateMark);
    if (mark == std::string::npos) {
      if (KnownFields().count(key) == 0) {
        if (HasUnsafeCharacters(key)) {
          r.Fail(Excerpt(key),
                 "expected counter names without control characters");
        }
        e.counters[key] = r.NumberValue(value, key);
      }
      continue;
    }
    r.Fail(Excerpt(key.substr(0, mark)),
           "appears more than once (expected every key once; a counter must "
           "not be named like a Google Benchmark field)");
  }
  e.counters.shrink_to_fit();
  return e;
}

}  // namespace herdbench::results
