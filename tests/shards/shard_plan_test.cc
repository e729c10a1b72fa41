// The suite's partition (bench/shard/shard_plan.h) and its costs
// (bench/shard/shard_costs.h): every benchmark in exactly one shard, no
// empty shard, the same plan for the same inputs, balance bounds, and the
// cost estimate's fallbacks for names the cost file lacks.
#include "bench/shard/shard_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>

#include "bench/results/benchmark_results.h"
#include "bench/shard/shard_costs.h"
#include "tests/support/test_paths.h"

namespace herdbench::bench {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Names(int n) {
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) names.push_back("family/b" + std::to_string(i));
  return names;
}

TEST(ParseShardSpec, AcceptsKOfN) {
  const ShardSpec s = ParseShardSpec("3/4");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(ParseShardSpec("1/1").count, 1);
}

TEST(ParseShardSpec, RefusesWhatIsNotKOfN) {
  for (const char* bad : {"", "3", "0/2", "3/2", "1/0", "-1/2", "a/b", "1/2/3",
                          "1 /2", "1/2x", "1/99999999999"}) {
    EXPECT_THROW(ParseShardSpec(bad), std::invalid_argument) << bad;
  }
}

TEST(PlanShards, EveryBenchmarkInExactlyOneNonEmptyShard) {
  std::mt19937 rng(7);
  std::lognormal_distribution<double> cost(0, 2);
  for (int n : {1, 2, 3, 10, 57, 283}) {
    std::vector<double> costs(n);
    for (double& c : costs) c = std::max(kMinimumCost, cost(rng));
    for (int count = 1; count <= std::min(n, 9); ++count) {
      const ShardPlan plan = PlanShards(Names(n), costs, count);
      ASSERT_EQ(plan.shard_of.size(), static_cast<std::size_t>(n));
      std::vector<int> seen(n, 0);
      double total = 0;
      for (int k = 1; k <= count; ++k) {
        const std::vector<int> members = plan.Members(k);
        EXPECT_FALSE(members.empty()) << n << " in " << count;
        EXPECT_TRUE(std::is_sorted(members.begin(), members.end()));
        double load = 0;
        for (int i : members) {
          ++seen[i];
          load += costs[i];
        }
        EXPECT_DOUBLE_EQ(load, plan.load[k - 1]);
        total += load;
      }
      EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), n);
      // Greedy list scheduling: no shard exceeds the mean by more than the
      // largest single cost.
      const double largest = *std::max_element(costs.begin(), costs.end());
      EXPECT_LE(*std::max_element(plan.load.begin(), plan.load.end()),
                total / count + largest + 1e-9);
    }
  }
}

TEST(PlanShards, SameInputsSamePlan) {
  std::vector<double> costs = {3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5};
  const ShardPlan a = PlanShards(Names(11), costs, 3);
  const ShardPlan b = PlanShards(Names(11), costs, 3);
  EXPECT_EQ(a.shard_of, b.shard_of);
  EXPECT_EQ(a.Fingerprint(Names(11)), b.Fingerprint(Names(11)));
  // Another cost vector, another plan, another fingerprint.
  costs[5] = 0.5;
  const ShardPlan c = PlanShards(Names(11), costs, 3);
  EXPECT_NE(a.shard_of, c.shard_of);
  EXPECT_NE(a.Fingerprint(Names(11)), c.Fingerprint(Names(11)));
}

TEST(PlanShards, LongestFirstOnTheLightestShard) {
  // 9 -> 1, 6 -> 2, 5 -> 3, 5 -> 3 (load 10), 4 -> 2 (10), 3 -> 1 (12) ...
  const std::vector<double> costs = {5, 9, 4, 6, 5, 3};
  const ShardPlan plan = PlanShards(Names(6), costs, 3);
  EXPECT_EQ(plan.shard_of, (std::vector<int>{3, 1, 2, 2, 3, 1}));
  EXPECT_EQ(plan.load, (std::vector<double>{12, 10, 10}));
  EXPECT_NEAR(plan.Imbalance(), 12.0 / (32.0 / 3), 1e-12);
}

TEST(PlanShards, RefusesTooManyShardsAndBadCosts) {
  EXPECT_THROW(PlanShards(Names(3), {1, 1, 1}, 4), std::invalid_argument);
  EXPECT_THROW(PlanShards(Names(3), {1, 1, 1}, 0), std::invalid_argument);
  EXPECT_THROW(PlanShards(Names(3), {1, 0, 1}, 2), std::invalid_argument);
  EXPECT_THROW(PlanShards(Names(3), {1, NAN, 1}, 2), std::invalid_argument);
  EXPECT_THROW(PlanShards(Names(3), {1, 1}, 2), std::invalid_argument);
}

TEST(PlanShards, CommittedFullResultsSplitEvenly) {
  // The committed results of the reference machine as the cost source, its
  // own benchmarks as the suite: two shards within 1 % of each other.
  const std::string dir = testing::SourcePath("results");
  std::string file;
  for (const auto& machine : fs::directory_iterator(dir)) {
    if (!machine.is_directory() || machine.path().filename() == "baseline") {
      continue;
    }
    const std::string f = FindCostFile(machine.path().string(), false);
    if (!f.empty() && f.find("-quick") == std::string::npos) file = f;
  }
  if (file.empty()) GTEST_SKIP() << "no full results file committed";
  const results::BenchmarkResults source = results::LoadBenchmarkResults(file);
  std::vector<std::string> names;
  for (const std::string& base : source.BaseNames()) {
    names.push_back(source.Repetitions(base).front()->run_name);
  }
  const std::vector<double> costs = EstimateCosts(names, &source, 1);
  const ShardPlan plan = PlanShards(names, costs, 2);
  EXPECT_LT(plan.Imbalance(), 1.01) << file;
}

// ---- Costs
// -------------------------------------------------------------------

results::BenchmarkResults Source() {
  // Times in seconds: a closed loop of 2 s per repetition, a min-time
  // benchmark of 1 ms per iteration, a replay at stride 1.
  const std::string text = R"({
  "context": {"replay_stride": "1"},
  "benchmarks": [
    {"name": "closed_loop/a/iterations:1/repeats:2", "run_name": "closed_loop/a/iterations:1/repeats:2",
     "run_type": "iteration", "iterations": 1, "real_time": 2, "cpu_time": 2, "time_unit": "s"},
    {"name": "closed_loop/a/iterations:1/repeats:2", "run_name": "closed_loop/a/iterations:1/repeats:2",
     "run_type": "iteration", "iterations": 1, "real_time": 4, "cpu_time": 4, "time_unit": "s"},
    {"name": "closed_loop/b/iterations:1/repeats:1", "run_name": "closed_loop/b/iterations:1/repeats:1",
     "run_type": "iteration", "iterations": 1, "real_time": 10, "cpu_time": 10, "time_unit": "s"},
    {"name": "jacobian/x/min_time:0.200/repeats:1", "run_name": "jacobian/x/min_time:0.200/repeats:1",
     "run_type": "iteration", "iterations": 200, "real_time": 1, "cpu_time": 1, "time_unit": "ms"},
    {"name": "replay/r/min_time:0.200/repeats:1/manual_time", "run_name": "replay/r/min_time:0.200/repeats:1/manual_time",
     "run_type": "iteration", "iterations": 1, "real_time": 5, "cpu_time": 5, "time_unit": "s"}
  ]})";
  return results::ParseBenchmarkResults(text, "source.json");
}

TEST(EstimateCosts, FromTheSourceWithTheCurrentRepetitionsAndMinTime) {
  const results::BenchmarkResults source = Source();
  const std::vector<double> c =
      EstimateCosts({"closed_loop/a/iterations:1/repeats:3",
                     "jacobian/x/min_time:0.050/repeats:2",
                     "replay/r/min_time:0.050/repeats:1/manual_time"},
                    &source, 5);
  EXPECT_DOUBLE_EQ(c[0], 3 * 3.0);              // mean 3 s x 3 repetitions
  EXPECT_DOUBLE_EQ(c[1], 2 * (0.050 + 0.001));  // max(min_time, t) + t
  EXPECT_DOUBLE_EQ(c[2], 5.0 / 5 + 5.0 / 5);    // stride 5: a fifth
}

TEST(EstimateCosts, UnknownNamesFallBackToTheirFamilyThenTheWholeSource) {
  const results::BenchmarkResults source = Source();
  const std::vector<double> c = EstimateCosts(
      {"closed_loop/new/iterations:1/repeats:1", "testset/lm/warm-start",
       "brand-new-family/x/min_time:30/repeats:2"},
      &source, 1);
  EXPECT_DOUBLE_EQ(c[0], 6.5);       // median of closed_loop's 3 s and 10 s
  EXPECT_DOUBLE_EQ(c[1], 4.0);       // median of 3, 10, 0.2, 5 per repetition
  EXPECT_DOUBLE_EQ(c[2], 2 * 30.0);  // at least its min time
}

TEST(EstimateCosts, WithoutASourceOneSecondPerRepetition) {
  const std::vector<double> c =
      EstimateCosts({"a/b/repeats:3", "c/d"}, nullptr, 1);
  EXPECT_EQ(c, (std::vector<double>{3, 1}));
}

// A results file of one benchmark with `context` entries.
std::string CostSource(const std::string& context) {
  return "{\"context\": {" + context +
         "}, \"benchmarks\": [{\"name\": \"a/b\", \"iterations\": 1, "
         "\"real_time\": 1, \"time_unit\": \"s\"}]}";
}

TEST(FindCostFile, NewestWholeRunOfTheSameMode) {
  const std::string dir = testing::MakeTempDir("shard-costs");
  for (const char* name :
       {"2026-01-02-aaaa.json", "2026-03-01-bbbb.json",
        "2026-02-01-cccc-quick.json", "2026-04-01-dddd-quick-shard-1-of-2.json",
        "2026-05-01-eeee-shard-2-of-2.json", "2026-06-01-ffff-filtered.json",
        "2026-06-01-ffff-quick-filtered.json", "notes.json"}) {
    std::ofstream(fs::path(dir) / name) << CostSource("");
  }
  // Named like whole runs, but their contexts say otherwise, or unreadable.
  std::ofstream(fs::path(dir) / "2026-07-01-gggg.json")
      << CostSource("\"benchmark_filter\": \"^scaling/\"");
  std::ofstream(fs::path(dir) / "2026-07-02-hhhh.json")
      << CostSource("\"shard_index\": \"1\"");
  std::ofstream(fs::path(dir) / "2026-07-03-iiii.json") << "{}";
  std::ofstream(fs::path(dir) / "2026-07-04-jjjj-quick.json")
      << CostSource("\"benchmark_filter\": \"x\"");
  EXPECT_EQ(fs::path(FindCostFile(dir, false)).filename().string(),
            "2026-03-01-bbbb.json");
  EXPECT_EQ(fs::path(FindCostFile(dir, true)).filename().string(),
            "2026-02-01-cccc-quick.json");
  fs::remove(fs::path(dir) / "2026-02-01-cccc-quick.json");
  EXPECT_EQ(fs::path(FindCostFile(dir, true)).filename().string(),
            "2026-03-01-bbbb.json");  // the other mode when none matches
  EXPECT_EQ(FindCostFile(dir + "/absent", true), "");
  fs::remove_all(dir);
}

TEST(CheckCostSource, RefusesAFilteredRunOrAShard) {
  results::BenchmarkResults r;
  r.source = "x.json";
  EXPECT_NO_THROW(CheckCostSource(r));
  r.context["benchmark_filter"] = "";
  EXPECT_NO_THROW(CheckCostSource(r));
  r.context["benchmark_filter"] = "^scaling/";
  try {
    CheckCostSource(r);
    ADD_FAILURE() << "accepted a filtered run";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "--shard-costs: x.json is a filtered run (benchmark_filter "
                  "'^scaling/')"),
              std::string::npos)
        << e.what();
  }
  r.context = {{"shard_index", "2"}};
  EXPECT_THROW(CheckCostSource(r), std::invalid_argument);
}

}  // namespace
}  // namespace herdbench::bench
