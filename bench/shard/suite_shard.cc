#include "bench/shard/suite_shard.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "bench/results/benchmark_results.h"
#include "bench/shard/shard_costs.h"

namespace herdbench::bench {

std::vector<std::string> ListRegisteredBenchmarks(const std::string& filter) {
  std::string program = "herdbench run";
  std::string list = "--benchmark_list_tests=true";
  char* argv[] = {program.data(), list.data(), nullptr};
  int argc = 2;
  benchmark::Initialize(&argc, argv);
  // In list mode RunSpecifiedBenchmarks writes one name per line to the
  // display reporter's stream and runs nothing.
  std::ostringstream out, err;
  benchmark::ConsoleReporter reporter;
  reporter.SetOutputStream(&out);
  reporter.SetErrorStream(&err);
  benchmark::RunSpecifiedBenchmarks(&reporter, filter.empty() ? "." : filter);
  std::vector<std::string> names;
  std::istringstream lines(out.str());
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) names.push_back(line);
  }
  return names;
}

std::string ExactNameFilter(const std::vector<std::string>& names) {
  // Escapes what is special in both POSIX extended and ECMAScript regexes.
  std::string regex = "^(";
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) regex += '|';
    for (char c : names[i]) {
      if (std::string(".[]{}()*+?^$|\\").find(c) != std::string::npos) {
        regex += '\\';
      }
      regex += c;
    }
  }
  return regex + ")$";
}

ShardSelection SelectShard(const ShardSpec& spec, const std::string& filter,
                           const std::string& cost_file, int replay_stride) {
  ShardSelection s;
  s.spec = spec;
  s.names = ListRegisteredBenchmarks(filter);
  if (s.names.empty()) {
    throw std::invalid_argument("--filter '" + filter +
                                "' matches no benchmark");
  }
  s.cost_source = cost_file;
  if (cost_file.empty()) {
    s.costs = EstimateCosts(s.names, nullptr, replay_stride);
  } else {
    const results::BenchmarkResults source =
        results::LoadBenchmarkResults(cost_file);
    CheckCostSource(source);
    s.costs = EstimateCosts(s.names, &source, replay_stride);
  }
  s.plan = PlanShards(s.names, s.costs, spec.count);
  for (int i : s.plan.Members(spec.index)) s.member_names.push_back(s.names[i]);
  return s;
}

void AddShardContext(const ShardSelection& s, const std::string& filter) {
  benchmark::AddCustomContext("shard_index", std::to_string(s.spec.index));
  benchmark::AddCustomContext("shard_count", std::to_string(s.spec.count));
  benchmark::AddCustomContext("shard_filter", filter);
  benchmark::AddCustomContext("shard_plan", s.plan.Fingerprint(s.names));
  benchmark::AddCustomContext("shard_total", std::to_string(s.names.size()));
  std::string members;
  for (int i : s.plan.Members(s.spec.index)) {
    members += (members.empty() ? "" : ",") + std::to_string(i);
  }
  benchmark::AddCustomContext("shard_members", members);
  benchmark::AddCustomContext("shard_cost_source", s.cost_source);
  char text[32];
  std::snprintf(text, sizeof text, "%.3f",
                s.plan.load[static_cast<std::size_t>(s.spec.index - 1)]);
  benchmark::AddCustomContext("shard_expected_cost_s", text);
}

std::string DescribePlan(const ShardSelection& s) {
  std::string text = std::to_string(s.names.size()) + " benchmarks in " +
                     std::to_string(s.plan.count) + " shards, costs from " +
                     (s.cost_source.empty()
                          ? std::string("(no results file: 1 s per repetition)")
                          : s.cost_source) +
                     "\n";
  char line[128];
  for (int k = 1; k <= s.plan.count; ++k) {
    std::snprintf(line, sizeof line,
                  "  shard %d/%d: %zu benchmarks, expected %.1f s\n", k,
                  s.plan.count, s.plan.Members(k).size(),
                  s.plan.load[static_cast<std::size_t>(k - 1)]);
    text += line;
  }
  std::snprintf(line, sizeof line,
                "  imbalance (largest / mean expected load): %.3f\n",
                s.plan.Imbalance());
  return text + line;
}

}  // namespace herdbench::bench
