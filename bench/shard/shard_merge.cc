#include "bench/shard/shard_merge.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/report/report_writer.h"
#include "bench/results/benchmark_results.h"
#include "bench/results/raw_json_scanner.h"
#include "bench/results/run_coverage.h"
#include "bench/shard/file_names.h"
#include <herdbench/sim/output/atomic_file.h>
#include <herdbench/sim/output/staged_write.h>
#include <herdbench/sim/text/json_input.h>

namespace herdbench::bench {
namespace {

namespace fs = std::filesystem;

// The entries are copied as written, so the merge finds where each value
// begins and ends (bench/results/raw_json_scanner.h) instead of parsing and
// re-printing it. The files were validated by LoadBenchmarkResults first.

using Span = results::JsonSpan;

// The top-level members of `text` by key (the first of a repeated key).
std::map<std::string, Span> TopMembers(const std::string& text,
                                       const std::string& path) {
  std::map<std::string, Span> members;
  try {
    const results::JsonObjectSpan top = results::RawJsonScanner(text).Object(0);
    for (const results::JsonMember& m : top.members) {
      members.emplace(m.key, m.value);
    }
  } catch (const results::RawJsonError& e) {
    throw results::ResultsError(path, "", e.what());
  }
  return members;
}

// The elements of the array `span` of `text`.
std::vector<Span> Elements(const std::string& text, const Span& span,
                           const std::string& path) {
  try {
    return results::RawJsonScanner(text).ArrayElements(span);
  } catch (const results::RawJsonError& e) {
    throw results::ResultsError(path, "", e.what());
  }
}

// The text of a results or Monte Carlo file, within the limits of every
// JSON input (sim/text/json_input.h: a regular file, its size, its nesting).
std::string ReadText(const std::string& path) {
  try {
    std::string text =
        ReadJsonInputFile(path,
                          "a results file of `herdbench run --shard K/N` or "
                          "`herdbench montecarlo --shard K/N`");
    CheckJsonText(text, path);
    return text;
  } catch (const JsonInputError& e) {
    throw results::ResultsError(path, "", e.problem());
  }
}

// ---- Shards -----------------------------------------------------------------

struct Shard {
  std::string path;
  std::string text;
  results::BenchmarkResults results;
  std::vector<Span> entries;  // parallel to results.entries
  Span context;
  int index = 0, count = 0, total = 0;
  std::vector<int> members;
};

int ContextInt(const Shard& s, const std::string& key) {
  const std::string value = s.results.Context(key, "");
  try {
    std::size_t used = 0;
    const int v = std::stoi(value, &used);
    if (used == value.size() && v >= 0) return v;
  } catch (const std::exception&) {
  }
  throw MergeError(s.path + ": context '" + key +
                   "' is not a non-negative integer ('" + value + "')");
}

Shard LoadShard(const std::string& path) {
  Shard s;
  s.path = path;
  s.text = ReadText(path);
  s.results = results::ParseBenchmarkResults(s.text, path);
  if (s.results.context.count("shard_index") == 0) {
    throw MergeError(path +
                     ": not a shard (its context has no shard_index); merge "
                     "joins the files of `herdbench run --shard K/N`");
  }
  s.index = ContextInt(s, "shard_index");
  s.count = ContextInt(s, "shard_count");
  s.total = ContextInt(s, "shard_total");
  std::stringstream members(s.results.Context("shard_members", ""));
  for (std::string item; std::getline(members, item, ',');) {
    try {
      s.members.push_back(std::stoi(item));
    } catch (const std::exception&) {
      throw MergeError(path +
                       ": context 'shard_members' is not a list of "
                       "integers");
    }
  }
  const auto top = TopMembers(s.text, path);
  const auto benchmarks = top.find("benchmarks");
  const auto context = top.find("context");
  if (benchmarks == top.end() || context == top.end()) {
    throw results::ResultsError(path, "",
                                "expected 'context' and 'benchmarks'");
  }
  s.context = context->second;
  s.entries = Elements(s.text, benchmarks->second, path);
  // The reader places the "skipped" benchmarks among the others; the spans
  // are those of "benchmarks" only.
  std::size_t ran = 0;
  for (const results::BenchmarkEntry& e : s.results.entries) {
    ran += e.skipped ? 0 : 1;
  }
  if (s.entries.size() != ran) {
    throw results::ResultsError(path, "benchmarks",
                                "entries could not be delimited");
  }
  return s;
}

// Context keys that differ between the processes of one run.
const std::set<std::string> kPerProcessKeys = {"date",
                                               "host_name",
                                               "executable",
                                               "num_cpus",
                                               "mhz_per_cpu",
                                               "cpu_scaling_enabled",
                                               "caches",
                                               "load_avg",
                                               "shard_index",
                                               "shard_members",
                                               "shard_expected_cost_s",
                                               "shard_cost_source"};

void CheckSameRun(const Shard& a, const Shard& b) {
  static const std::pair<const char*, const char*> kNamed[] = {
      {"herdbench_commit", "commits"},     {"suite_mode", "modes (quick/full)"},
      {"suite_version", "suite versions"}, {"shard_count", "shard counts"},
      {"shard_filter", "filters"},         {"shard_plan", "shard plans"},
  };
  for (const auto& [key, what] : kNamed) {
    const std::string va = a.results.Context(key, "(none)");
    const std::string vb = b.results.Context(key, "(none)");
    if (va != vb) {
      throw MergeError(std::string("cannot merge shards of different ") + what +
                       ": " + a.path + " has " + key + " '" + va + "', " +
                       b.path + " has '" + vb + "'" +
                       (std::string(key) == "shard_plan"
                            ? " (planned from different cost files; pass the "
                              "same --shard-costs to every shard)"
                            : ""));
    }
  }
  std::set<std::string> keys;
  for (const auto& [k, v] : a.results.context) keys.insert(k);
  for (const auto& [k, v] : b.results.context) keys.insert(k);
  for (const std::string& key : keys) {
    if (kPerProcessKeys.count(key)) continue;
    const std::string va = a.results.Context(key, "(none)");
    const std::string vb = b.results.Context(key, "(none)");
    if (va != vb) {
      throw MergeError("cannot merge shards of different runs: context '" +
                       key + "' is '" + va + "' in " + a.path + " and '" + vb +
                       "' in " + b.path);
    }
  }
}

std::string Indent(const std::string& text) {
  std::string out;
  for (char c : text) {
    out += c;
    if (c == '\n') out += "  ";
  }
  return out;
}

void CopyTrajectories(const std::string& from, const std::string& to) {
  const std::string partial = to + ".partial";
  std::error_code ec;
  fs::remove_all(partial, ec);  // left by a merge that was killed
  StagedEntry staged(partial, to);
  fs::copy(from, partial, fs::copy_options::recursive, ec);
  if (!ec) fs::remove_all(to, ec);
  if (!ec) staged.Publish(ec);
  if (ec) {  // the staged copy is removed
    throw OutputError(to + ": cannot copy the figure trajectories from " +
                      from + " (" + ec.message() + ")");
  }
}

}  // namespace

ResultsKind DetectResultsKind(const std::string& path) {
  const std::string text = ReadText(path);
  const auto top = TopMembers(text, path);
  const auto format = top.find("format");
  if (format != top.end() &&
      text.compare(format->second.begin,
                   format->second.end - format->second.begin,
                   "\"herdbench-montecarlo\"") == 0) {
    return ResultsKind::kMonteCarlo;
  }
  return ResultsKind::kSuite;
}

MergeSummary MergeSuiteShards(const std::vector<std::string>& inputs,
                              const std::string& output) {
  if (inputs.empty()) throw MergeError("no shard files given");
  std::vector<Shard> shards;
  for (const std::string& path : inputs) shards.push_back(LoadShard(path));
  const Shard& first = shards.front();
  for (std::size_t i = 1; i < shards.size(); ++i) {
    CheckSameRun(first, shards[i]);
  }
  // Every shard index exactly once.
  const int count = first.count;
  std::map<int, const Shard*> by_index;
  for (const Shard& s : shards) {
    if (s.index < 1 || s.index > count) {
      throw MergeError(s.path + ": shard_index " + std::to_string(s.index) +
                       " is not in 1.." + std::to_string(count));
    }
    const auto [it, fresh] = by_index.emplace(s.index, &s);
    if (!fresh) {
      throw MergeError("overlap: " + it->second->path + " and " + s.path +
                       " are both shard " + std::to_string(s.index) + "/" +
                       std::to_string(count));
    }
  }
  std::string missing;
  for (int k = 1; k <= count; ++k) {
    if (by_index.count(k) == 0) {
      missing += (missing.empty() ? "" : ", ") + std::to_string(k);
    }
  }
  if (!missing.empty()) {
    std::string got;
    for (const auto& [k, s] : by_index) {
      got += "\n  " + s->path + " (shard " + std::to_string(k) + "/" +
             std::to_string(count) + ")";
    }
    throw MergeError("missing shard(s) " + missing + " of " +
                     std::to_string(count) + "; got:" + got);
  }
  std::size_t listed = 0;
  for (const Shard& s : shards) {
    std::set<std::string> names;
    for (const results::BenchmarkEntry& e : s.results.entries) {
      names.insert(e.run_name);
    }
    if (names.size() != s.members.size()) {
      throw MergeError(s.path + ": has " + std::to_string(names.size()) +
                       " benchmarks but its plan lists " +
                       std::to_string(s.members.size()) +
                       " (an interrupted or edited shard?)");
    }
    listed += s.members.size();
  }
  if (listed != static_cast<std::size_t>(first.total)) {
    throw MergeError("the shards list " + std::to_string(listed) +
                     " benchmarks but their suite has " +
                     std::to_string(first.total) +
                     " (shard_total): some benchmark is in no shard or in "
                     "two");
  }
  // Each shard's benchmarks (entries sharing a run_name), placed at its
  // suite index.
  // A skipped benchmark has no span, only its entry.
  std::vector<std::vector<Span>> placed(first.total);
  std::vector<const results::BenchmarkEntry*> skipped(first.total, nullptr);
  std::vector<const Shard*> owner(first.total, nullptr);
  std::map<std::string, const Shard*> seen;
  for (const Shard& s : shards) {
    std::vector<std::string> order;
    std::map<std::string, std::vector<Span>> groups;
    std::map<std::string, const results::BenchmarkEntry*> skipped_here;
    std::size_t span = 0;
    for (const results::BenchmarkEntry& e : s.results.entries) {
      const std::string& name = e.run_name;
      if (groups.count(name) == 0 && skipped_here.count(name) == 0) {
        order.push_back(name);
      }
      if (e.skipped) {
        skipped_here[name] = &e;
      } else {
        groups[name].push_back(s.entries[span++]);
      }
    }
    for (std::size_t g = 0; g < order.size(); ++g) {
      const auto [it, fresh] = seen.emplace(order[g], &s);
      if (!fresh) {
        throw MergeError("overlap: benchmark '" + order[g] + "' is in " +
                         it->second->path + " and " + s.path);
      }
      const int at = s.members[g];
      if (at < 0 || at >= first.total || owner[at] != nullptr) {
        throw MergeError(
            s.path + ": shard_members lists suite index " + std::to_string(at) +
            (at >= 0 && at < first.total ? " also listed by " + owner[at]->path
                                         : " out of range"));
      }
      owner[at] = &s;
      placed[at] = groups[order[g]];
      const auto skip = skipped_here.find(order[g]);
      if (skip != skipped_here.end()) skipped[at] = skip->second;
    }
  }
  for (int i = 0; i < first.total; ++i) {
    if (owner[i] == nullptr) {
      throw MergeError("benchmark " + std::to_string(i) + " of " +
                       std::to_string(first.total) + " is in no shard");
    }
  }
  // The context of shard 1, without the shard keys.
  const Shard& one = *by_index.at(1);
  nlohmann::ordered_json context;
  try {
    context = nlohmann::ordered_json::parse(one.text.substr(
        one.context.begin, one.context.end - one.context.begin));
  } catch (const nlohmann::json::exception& e) {
    throw results::ResultsError(one.path, "context",
                                std::string("not plain JSON: ") + e.what());
  }
  for (auto it = context.begin(); it != context.end();) {
    it = it.key().rfind("shard_", 0) == 0 ? context.erase(it) : std::next(it);
  }
  context["merged_from_shards"] = std::to_string(count);

  std::string text =
      "{\n  \"context\": " + Indent(context.dump(2)) + ",\n  \"benchmarks\": [";
  bool comma = false;
  for (int i = 0; i < first.total; ++i) {
    for (const Span& span : placed[i]) {
      text += comma ? ",\n    " : "\n    ";
      text += owner[i]->text.substr(span.begin, span.end - span.begin);
      comma = true;
    }
  }
  // The same "skipped" array a whole run writes (suite_reporters.h).
  text += "\n  ],\n  \"skipped\": [";
  comma = false;
  for (int i = 0; i < first.total; ++i) {
    if (skipped[i] == nullptr) continue;
    nlohmann::ordered_json item;
    item["name"] = skipped[i]->name;
    item["error_message"] = skipped[i]->error_message;
    item["position"] = i;
    text += (comma ? ",\n    " : "\n    ") +
            item.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    comma = true;
  }
  text += comma ? "\n  ]\n}\n" : "]\n}\n";
  const results::BenchmarkResults merged =
      results::ParseBenchmarkResults(text, output);  // reads back
  const fs::path folder = fs::path(output).parent_path();
  PrepareOutputDirectory(folder.empty() ? "." : folder.string());
  WriteFileAtomically(output, text);

  MergeSummary summary;
  summary.shards = count;
  summary.benchmarks = static_cast<int>(merged.BaseNames().size());
  summary.output = output;
  const std::string trajectories = report::TrajectoriesDirFor(one.path);
  if (fs::is_directory(trajectories)) {
    summary.trajectories = report::TrajectoriesDirFor(output);
    CopyTrajectories(trajectories, summary.trajectories);
  }
  return summary;
}

std::string DefaultMergedPath(const std::string& first_input,
                              const std::string& results_dir) {
  const results::BenchmarkResults r =
      results::LoadBenchmarkResults(first_input);
  const std::string machine = r.Context("machine", "");
  const std::string commit = r.Context("herdbench_commit", "");
  const std::string date = r.Context("date", "").substr(0, 10);
  if (!IsSlug(machine) || !IsSlug(commit) || !IsIsoDate(date)) {
    throw MergeError(first_input +
                     ": context lacks a usable machine, herdbench_commit or "
                     "date to name the merged file; pass --out FILE");
  }
  const bool quick = r.Context("suite_mode", "") == "quick";
  const bool filtered =
      !r.Context("shard_filter", "").empty() || !results::RunFilter(r).empty();
  return results_dir + "/" + machine + "/" + date + "-" + commit +
         (quick ? "-quick" : "") + (filtered ? "-filtered" : "") + ".json";
}

}  // namespace herdbench::bench
