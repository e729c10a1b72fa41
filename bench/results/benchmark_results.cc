// Reader of Google Benchmark 1.7.1 JSON results (see the header): the file
// as a document (google_benchmark_json.h), its entries
// (benchmark_entry_reader.h), the checks across entries, and the names.
#include "bench/results/benchmark_results.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include <nlohmann/json.hpp>

#include "bench/results/benchmark_entry_reader.h"
#include "bench/results/google_benchmark_json.h"
#include <herdbench/sim/text/json_input.h>
#include <herdbench/sim/text/text_safety.h>

namespace herdbench::results {

ResultsError::ResultsError(std::string file, std::string field,
                           std::string message)
    : std::runtime_error(file + ": " +
                         (field.empty() ? "" : "field '" + field + "': ") +
                         message),
      file_(std::move(file)),
      field_(std::move(field)) {}

using Json = nlohmann::json;

double BenchmarkEntry::Counter(const std::string& key, double fallback) const {
  const auto it = counters.find(key);
  return it == counters.end() ? fallback : it->second;
}

std::string BenchmarkResults::Context(const std::string& key,
                                      const std::string& fallback) const {
  const auto it = context.find(key);
  return it == context.end() ? fallback : it->second;
}

std::vector<std::string> BenchmarkResults::BaseNames() const {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const BenchmarkEntry& e : entries) {
    if (seen.insert(e.base_name).second) names.push_back(e.base_name);
  }
  return names;
}

std::vector<const BenchmarkEntry*> BenchmarkResults::Repetitions(
    const std::string& base_name) const {
  std::vector<const BenchmarkEntry*> out;
  for (const BenchmarkEntry& e : entries) {
    if (!e.is_aggregate() && e.base_name == base_name) out.push_back(&e);
  }
  return out;
}

const BenchmarkEntry* BenchmarkResults::Aggregate(
    const std::string& base_name, const std::string& aggregate_name) const {
  for (const BenchmarkEntry& e : entries) {
    if (e.is_aggregate() && e.base_name == base_name &&
        e.aggregate_name == aggregate_name) {
      return &e;
    }
  }
  return nullptr;
}

namespace {

/// Orders entries (by index into `entries`) by what identifies a
/// repetition: name, run type, aggregate and repetition_index.
struct SameRepetition {
  const std::vector<BenchmarkEntry>* entries;
  bool operator()(std::size_t a, std::size_t b) const {
    const BenchmarkEntry& x = (*entries)[a];
    const BenchmarkEntry& y = (*entries)[b];
    return std::tie(x.name, x.run_type, x.aggregate_name, x.repetition_index) <
           std::tie(y.name, y.run_type, y.aggregate_name, y.repetition_index);
  }
};

// The top-level "skipped" array of the suite's reporter (see the header):
// one errored entry each, put at its place among the file's benchmarks.
void ReadSkipped(const Json& root, const std::string& source,
                 BenchmarkResults& results) {
  const auto skipped = root.find("skipped");
  if (skipped == root.end()) return;
  if (!skipped->is_array()) {
    throw ResultsError(source, "skipped",
                       "expected an array of {\"name\", \"error_message\", "
                       "\"position\"} objects, got " +
                           Describe(*skipped));
  }
  // The benchmarks that ran: runs of entries sharing a run_name.
  std::vector<std::pair<std::size_t, std::size_t>> groups;  // [begin, end)
  std::set<std::string> ran;
  for (std::size_t i = 0; i < results.entries.size(); ++i) {
    const std::string& name = results.entries[i].run_name;
    if (i == 0 || name != results.entries[i - 1].run_name) {
      groups.emplace_back(i, i + 1);
      ran.insert(name);
    } else {
      groups.back().second = i + 1;
    }
  }
  std::vector<std::pair<long long, BenchmarkEntry>> extra;  // position, entry
  std::set<std::string> names;
  long long last_position = -1;
  for (std::size_t i = 0; i < skipped->size(); ++i) {
    const Json& item = (*skipped)[i];
    const std::string path = "skipped[" + std::to_string(i) + "]";
    const auto field = [&item](const char* key) {
      return item.is_object() ? item.find(key) : item.end();
    };
    const auto name = field("name");
    const auto message = field("error_message");
    const auto position = field("position");
    if (!item.is_object() || name == item.end() || !name->is_string() ||
        name->get_ref<const std::string&>().empty() || message == item.end() ||
        !message->is_string() ||
        (position != item.end() && !position->is_number_integer())) {
      throw ResultsError(source, path,
                         "expected an object with a non-empty string "
                         "\"name\", a string \"error_message\" and an "
                         "integer \"position\", got " +
                             Describe(item));
    }
    BenchmarkEntry e;
    e.name = Excerpt(name->get<std::string>(), 4096);
    if (!names.insert(e.name).second || ran.count(e.name) > 0) {
      throw ResultsError(source, path + ".name",
                         "\"" + Excerpt(e.name) +
                             "\" appears again (expected a skipped benchmark "
                             "once, and not among the benchmarks that ran)");
    }
    long long at = static_cast<long long>(groups.size() + extra.size());
    if (position != item.end()) {
      at = position->get<long long>();
      if (at <= last_position ||
          at > static_cast<long long>(groups.size() + extra.size())) {
        throw ResultsError(
            source, path + ".position",
            "expected a place after the previous skipped benchmark's and at "
            "most the number of benchmarks before it (" +
                std::to_string(groups.size() + extra.size()) + "), got " +
                std::to_string(at));
      }
    }
    last_position = at;
    e.run_name = e.name;
    e.base_name = StripBenchmarkSuffixes(e.run_name);
    e.run_type = "iteration";
    e.error_occurred = true;
    e.skipped = true;
    e.error_message = Excerpt(message->get<std::string>(), 4096);
    e.real_time = e.cpu_time = e.real_time_s = e.cpu_time_s = 0;
    extra.emplace_back(at, std::move(e));
  }
  if (extra.empty()) return;
  std::vector<BenchmarkEntry> merged;
  merged.reserve(results.entries.size() + extra.size());
  std::size_t next_group = 0, next_extra = 0;
  for (long long place = 0;
       next_group < groups.size() || next_extra < extra.size(); ++place) {
    if (next_extra < extra.size() && extra[next_extra].first == place) {
      merged.push_back(std::move(extra[next_extra++].second));
    } else if (next_group < groups.size()) {
      const auto [begin, end] = groups[next_group++];
      for (std::size_t k = begin; k < end; ++k) {
        merged.push_back(std::move(results.entries[k]));
      }
    } else {
      merged.push_back(std::move(extra[next_extra++].second));
    }
  }
  results.entries = std::move(merged);
}

}  // namespace

BenchmarkResults ParseBenchmarkResults(const std::string& text,
                                       const std::string& source) {
  BenchmarkResults results;
  results.source = source;
  // The entries are read as the parser finishes each one (memory: the
  // typed entries, not a document of the whole file). A repeated entry
  // (same name, type and repetition) would be gated only once, so a
  // regressed copy could pass: refuse it.
  std::set<std::size_t, SameRepetition> first_seen(
      SameRepetition{&results.entries});
  // Room for every entry up front: each has one "name" key, so counting
  // that text bounds the entries from above (a "name" inside a string only
  // adds slack). Growing by doubling would hold up to twice the entries,
  // and a copy of them, at the peak.
  std::size_t names = 0;
  for (auto at = text.find("\"name\""); at != std::string::npos;
       at = text.find("\"name\"", at + 6)) {
    ++names;
  }
  // (Untouched room costs address space, not memory; the cap keeps a file
  // of nothing but "name" strings from asking for too much of either.)
  results.entries.reserve(std::min(names, text.size() / 16));
  const auto read = [&](Json&& j, std::size_t i) {
    const std::string path = "benchmarks[" + std::to_string(i) + "]";
    results.entries.push_back(ReadEntry(j, path, source));
    const BenchmarkEntry& entry = results.entries.back();
    // Without a repetition_index (hand-made files) entries of one name are
    // that benchmark's repetitions, in order.
    if (entry.repetition_index < 0) return;
    const auto [it, inserted] = first_seen.insert(i);
    if (!inserted) {
      throw ResultsError(source, path + ".name",
                         "\"" + Excerpt(entry.name) + "\" (repetition " +
                             std::to_string(entry.repetition_index) +
                             ") appears again; it is already benchmarks[" +
                             std::to_string(*it) +
                             "] (expected each benchmark repetition once)");
    }
  };
  const Json root = ParseGoogleBenchmarkJson(text, source, read);
  if (!root.is_object()) {
    throw ResultsError(source, "",
                       "expected a JSON object with \"context\" and "
                       "\"benchmarks\" (Google Benchmark JSON output), got " +
                           Describe(root));
  }
  const auto context = root.find("context");
  if (context != root.end()) {
    if (!context->is_object()) {
      throw ResultsError(source, "context",
                         "expected an object, got " + Describe(*context));
    }
    for (const auto& [key, value] : context->items()) {
      const auto mark = key.find(kDuplicateMark);
      if (mark != std::string::npos) {
        throw ResultsError(source, "context." + Excerpt(key.substr(0, mark)),
                           "appears more than once (expected every key once)");
      }
      const std::string text = ContextText(value);
      results.context[Excerpt(key, 200)] =
          HasUnsafeCharacters(text) ? Excerpt(text, 4096) : text;
    }
  }
  const auto benchmarks = root.find("benchmarks");
  if (benchmarks == root.end()) {
    throw ResultsError(source, "benchmarks",
                       "missing; expected an array of benchmark entries "
                       "(Google Benchmark JSON output)");
  }
  if (!benchmarks->is_array()) {
    throw ResultsError(
        source, "benchmarks",
        "expected an array of benchmark entries, got " + Describe(*benchmarks));
  }
  ReadSkipped(root, source, results);
  if (results.entries.empty()) {
    throw ResultsError(
        source, "benchmarks",
        "empty; expected the benchmark entries of a Google Benchmark run");
  }
  // Give back the slack only when there is much of it (the copy costs as
  // much memory as the entries for a moment).
  if (results.entries.capacity() > results.entries.size() + 64 &&
      results.entries.capacity() * 7 > results.entries.size() * 8) {
    results.entries.shrink_to_fit();
  }
  return results;
}

BenchmarkResults LoadBenchmarkResults(const std::string& path) {
  std::string text;
  try {
    text = ReadJsonInputFile(path, "a Google Benchmark JSON results file");
  } catch (const JsonInputError& e) {
    throw ResultsError(path, "", e.problem());
  }
  return ParseBenchmarkResults(text, path);
}

namespace {

bool AllDigits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

// A decimal number as Google Benchmark prints it in min_time (e.g. "0.050",
// "1e-2"), optionally with the "s"/"x" suffix of later versions.
bool IsNumberText(std::string s) {
  if (!s.empty() && (s.back() == 's' || s.back() == 'x')) s.pop_back();
  if (s.empty()) return false;
  bool digit = false;
  for (char c : s) {
    if (c >= '0' && c <= '9') {
      digit = true;
    } else if (c != '.' && c != 'e' && c != 'E' && c != '+' && c != '-') {
      return false;
    }
  }
  return digit;
}

bool StartsWith(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

// One "/..." component that Google Benchmark appends for a run option.
bool IsOptionComponent(const std::string& c) {
  if (c == "manual_time" || c == "real_time" || c == "process_time") {
    return true;
  }
  for (const char* prefix : {"iterations:", "repeats:", "threads:"}) {
    if (StartsWith(c, prefix)) return AllDigits(c.substr(std::strlen(prefix)));
  }
  for (const char* prefix : {"min_time:", "min_warmup_time:"}) {
    if (StartsWith(c, prefix)) {
      return IsNumberText(c.substr(std::strlen(prefix)));
    }
  }
  return false;
}

}  // namespace

std::string StripBenchmarkSuffixes(const std::string& run_name) {
  std::string base = run_name;
  for (;;) {
    const auto slash = base.rfind('/');
    if (slash == std::string::npos) break;
    if (!IsOptionComponent(base.substr(slash + 1))) break;
    base.erase(slash);
  }
  return base;
}

}  // namespace herdbench::results
