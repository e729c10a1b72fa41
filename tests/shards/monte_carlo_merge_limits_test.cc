// `herdbench merge` of Monte Carlo shards that are valid but for one hostile
// value: overrides nested 100 000 arrays deep (it used to overflow the stack
// when the merged file was printed), shard numbers beyond int (4294967298
// read as 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <herdbench/sim/montecarlo/monte_carlo.h>
#include "tests/support/bounded_run.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;

constexpr int kRuns = 4;
constexpr std::uint64_t kSeed = 7;

/// A montecarlo.json of runs [first, end) of kRuns; `overrides` and the
/// shard index / count are raw JSON text.
std::string Shard(const std::string& overrides, const std::string& index,
                  const std::string& count, int first, int end) {
  std::string rows;
  for (int run = first; run < end; ++run) {
    rows += std::string(rows.empty() ? "" : ", ") +
            "{\"run\": " + std::to_string(run) +
            ", \"seed\": " + std::to_string(MonteCarloRunSeed(kSeed, run)) +
            ", \"success\": true, \"final_error_max\": 0.1, "
            "\"settling_time_s\": 2.5, \"k_mean\": 3, \"eta_mean\": 0.01, "
            "\"tau_mean_s\": 0.001, \"failures\": 0, \"cpu_limited\": false, "
            "\"failure_class\": \"success\", \"settled_and_stayed\": true}";
  }
  return "{\"format\": \"herdbench-montecarlo\", \"format_version\": 3, "
         "\"scenario\": \"paper/table1-inverse\", \"settings\": {\"T\": 0.1}, "
         "\"overrides\": " +
         overrides + ", \"seed\": " + std::to_string(kSeed) +
         ", \"runs\": " + std::to_string(kRuns) +
         ", \"perturb\": 0.3, \"herdbench_commit\": \"abc\", "
         "\"solver_library\": \"built-in\", \"shard\": {\"index\": " +
         index + ", \"count\": " + count +
         ", \"first_run\": " + std::to_string(first) +
         ", \"end_run\": " + std::to_string(end) +
         "}, \"timing_keys\": [], \"rows\": [" + rows +
         "], \"aggregate\": {}}\n";
}

class MonteCarloMergeLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir(
        std::string("mc-limits-") +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  testing::BoundedResult Merge(const std::vector<std::string>& files) {
    std::vector<std::string> args = {"merge"};
    args.insert(args.end(), files.begin(), files.end());
    args.insert(args.end(), {"--out", out()});
    return testing::RunCommandBounded(testing::CliPath(), args, 120, 2048);
  }
  std::string out() const { return dir_ + "/merged.json"; }
  std::string dir_;
};

TEST_F(MonteCarloMergeLimits, WellFormedShardsMerge) {
  // The fixture itself is sound: without the hostile value it merges.
  const auto r = Merge({Write("a.json", Shard("[\"T=0.1\"]", "1", "2", 0, 2)),
                        Write("b.json", Shard("[\"T=0.1\"]", "2", "2", 2, 4))});
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out()));
}

TEST_F(MonteCarloMergeLimits, DeepOverridesAreRefusedNotACrash) {
  for (const int depth : {100000, 65}) {
    const std::string deep = std::string(depth, '[') + std::string(depth, ']');
    const std::string a = Write("a.json", Shard(deep, "1", "2", 0, 2));
    const std::string b = Write("b.json", Shard(deep, "2", "2", 2, 4));
    const auto r = Merge({a, b});
    EXPECT_TRUE(r.finished) << depth << ": crashed or hung: " << r.output;
    EXPECT_EQ(r.exit_code, 2) << depth << ": " << r.output;
    EXPECT_NE(r.output.find(a), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("nested deeper than 64"), std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out()));
  }
}

TEST_F(MonteCarloMergeLimits, DeepValueInARowIsRefused) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  std::string shard = Shard("[]", "2", "2", 2, 4);
  shard.replace(shard.find("\"k_mean\": 3"), 11, "\"k_mean\": " + deep);
  const auto r = Merge(
      {Write("a.json", Shard("[]", "1", "2", 0, 2)), Write("b.json", shard)});
  EXPECT_TRUE(r.finished) << "crashed or hung: " << r.output;
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nested deeper than 64"), std::string::npos)
      << r.output;
}

TEST_F(MonteCarloMergeLimits, ShardNumbersBeyondIntAreRefused) {
  // 4294967298 = 2^32 + 2 used to be read as 2: shard 2/2 of 4 runs.
  for (const auto& [index, count, field] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"4294967298", "4294967298", "shard.index"},
           {"2", "4294967298", "shard.count"},
           {"-4294967294", "2", "shard.index"},
           {"18446744073709551618", "2", "shard.index"}}) {
    const auto r = Merge({Write("a.json", Shard("[]", "1", "2", 0, 2)),
                          Write("b.json", Shard("[]", index, count, 2, 4))});
    EXPECT_TRUE(r.finished);
    EXPECT_EQ(r.exit_code, 2) << index << "/" << count << ": " << r.output;
    EXPECT_NE(r.output.find("b.json"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("'" + field + "'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out()));
  }
}

}  // namespace
}  // namespace herdbench
