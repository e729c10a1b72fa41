// montecarlo.json and its merge (sim/montecarlo/monte_carlo_file.h): the keys of the
// contract, shards that merge into exactly the unsharded file, and every
// refusal — overlap, missing runs, mismatched experiments, damaged files —
// with a message naming the file and nothing written.
#include <herdbench/sim/montecarlo/monte_carlo_file.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include <herdbench/sim/scenario/scenario_file.h>
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// Rows as a run would give them (seeds of the runs, varied values, one
/// run that never settles and one with a NaN error).
MonteCarloResult Rows(std::uint64_t seed, int runs,
                      const MonteCarloShard& shard) {
  MonteCarloResult result;
  result.solver_name = "lm";
  result.solver_library = "built-in (test)";
  result.integrator = "none";
  const MonteCarloRunRange range = ShardRunRange(runs, shard);
  for (int run = range.first; run < range.end; ++run) {
    MonteCarloRow r;
    r.run = run;
    r.seed = MonteCarloRunSeed(seed, run);
    r.success = run % 3 != 0;
    r.final_error_max = run == 4 ? std::numeric_limits<double>::quiet_NaN()
                                 : 0.01 * (run + 1) / 3.0;
    if (run % 5 != 2) r.settling_time_s = 10.0 + run / 7.0;
    r.k_mean = 3.0 + run / 9.0;
    r.eta_mean = 1e-3 / (run + 1);
    r.tau_mean_s = 1e-5 * (run + 1) / 11.0;
    r.failures = run * 7;
    r.failure_class = r.success      ? FailureClass::kSuccess
                      : run == 0     ? FailureClass::kLostHerd
                      : run % 2 == 0 ? FailureClass::kNearMiss
                                     : FailureClass::kStalled;
    r.settled_and_stayed = r.success && run % 4 != 1;
    // Every success, and run 6 (a near miss that passed through), met the
    // stopping rule.
    if (r.success || run == 6) r.stopped_at_success_s = 5.0 + run;
    if (run != 3) {  // run 3: no tracking (as an explicit run)
      r.root_jump_p95_m = 0.004 * (run + 1);
      r.saturated_share = run / 100.0;
      r.branch_switches = run;
    }
    if (run == 7) {  // stopped at the CPU limit
      r = MonteCarloRow{};
      r.run = run;
      r.seed = MonteCarloRunSeed(seed, run);
      r.final_error_max = r.k_mean = r.eta_mean = r.tau_mean_s =
          std::numeric_limits<double>::quiet_NaN();
      r.cpu_limited = true;
      r.failure_class = FailureClass::kCpuLimited;
    }
    result.rows.push_back(r);
  }
  return result;
}

class MonteCarloFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir(
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    scenario_ = LoadScenario(
        testing::SourcePath("scenarios/paper/table1-exponential.yaml"),
        overrides_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  /// Writes the file of shard K/N of a 10-run experiment and returns its path.
  std::string Write(const std::string& name, MonteCarloShard shard,
                    std::uint64_t seed = 5, int runs = 10,
                    const Scenario* scenario = nullptr) {
    MonteCarloSettings settings;
    settings.runs = runs;
    settings.seed = seed;
    settings.perturb = 0.3;
    settings.shard = shard;
    const std::string path = dir_ + "/" + name;
    WriteText(path,
              FormatMonteCarloJson(scenario ? *scenario : scenario_, overrides_,
                                   settings, Rows(seed, runs, shard)));
    return path;
  }

  /// Expects the merge to fail with every needle in its message and to
  /// write nothing.
  void ExpectRefused(const std::vector<std::string>& inputs,
                     const std::vector<std::string>& needles) {
    const std::string out = dir_ + "/merged-refused.json";
    try {
      MergeMonteCarloFiles(inputs, out);
      ADD_FAILURE() << "merge accepted";
    } catch (const MonteCarloMergeError& e) {
      for (const std::string& needle : needles) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
            << "'" << needle << "' not in: " << e.what();
      }
    }
    EXPECT_FALSE(fs::exists(out));
  }

  std::string dir_;
  std::vector<ScenarioOverride> overrides_ = {{"solver.name", "lm"},
                                              {"T", "0.01"}};
  Scenario scenario_;
};

TEST_F(MonteCarloFile, HasTheContractKeysInOrder) {
  const Json j = Json::parse(ReadText(Write("full.json", {1, 1})));
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  const std::vector<std::string> expected = {
      "format",         "format_version", "scenario",
      "settings",       "overrides",      "seed",
      "runs",           "perturb",        "herdbench_commit",
      "solver_library", "shard",          "timing_keys",
      "rows",           "aggregate"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["format"], "herdbench-montecarlo");
  EXPECT_EQ(j["format_version"], kMonteCarloFormatVersion);
  EXPECT_EQ(j["scenario"], "paper/table1-exponential");
  EXPECT_EQ(j["settings"]["solver"], "lm");
  EXPECT_EQ(j["settings"]["controller"], "implicit");
  EXPECT_EQ(j["overrides"], Json::array({"solver.name=lm", "T=0.01"}));
  EXPECT_EQ(
      j["shard"],
      (Json{{"index", 1}, {"count", 1}, {"first_run", 0}, {"end_run", 10}}));
  ASSERT_EQ(j["rows"].size(), 10u);
  std::vector<std::string> row_keys;
  for (const auto& [key, value] : j["rows"][0].items()) row_keys.push_back(key);
  EXPECT_EQ(row_keys,
            (std::vector<std::string>{
                "run", "seed", "success", "final_error_max", "settling_time_s",
                "k_mean", "eta_mean", "tau_mean_s", "failures", "cpu_limited",
                "failure_class", "settled_and_stayed", "root_jump_p95_m",
                "saturated_share", "branch_switches", "stopped_at_success_s"}));
  EXPECT_EQ(j["rows"][6]["stopped_at_success_s"], 11.0);
  EXPECT_TRUE(j["rows"][0]["stopped_at_success_s"].is_null());
  EXPECT_DOUBLE_EQ(j["rows"][1]["root_jump_p95_m"].get<double>(), 0.008);
  EXPECT_DOUBLE_EQ(j["rows"][2]["saturated_share"].get<double>(), 0.02);
  EXPECT_EQ(j["rows"][5]["branch_switches"], 5);
  EXPECT_TRUE(j["rows"][3]["root_jump_p95_m"].is_null());
  EXPECT_TRUE(j["rows"][7]["branch_switches"].is_null());  // CPU limit
  EXPECT_EQ(j["rows"][0]["failure_class"], "lost_herd");
  EXPECT_EQ(j["rows"][3]["failure_class"], "stalled");
  EXPECT_EQ(j["rows"][6]["failure_class"], "near_miss");
  EXPECT_EQ(j["rows"][7]["failure_class"], "cpu_limited");
  EXPECT_EQ(j["rows"][1]["failure_class"], "success");
  EXPECT_EQ(j["rows"][2]["settled_and_stayed"], true);
  EXPECT_EQ(j["rows"][5]["settled_and_stayed"], false);
  EXPECT_TRUE(j["rows"][2]["settling_time_s"].is_null());  // never settles
  EXPECT_TRUE(j["rows"][4]["final_error_max"].is_null());  // NaN
  EXPECT_EQ(j["rows"][6]["cpu_limited"], false);
  EXPECT_EQ(j["rows"][7]["cpu_limited"], true);
  EXPECT_TRUE(j["rows"][7]["k_mean"].is_null());
  EXPECT_EQ(j["settings"]["run_cpu_limit_s"], 0);
  const Json& a = j["aggregate"];
  EXPECT_EQ(a["runs"], 10);
  EXPECT_EQ(a["successes"], 5);  // runs 0, 3, 6, 9 fail; 7 was stopped
  EXPECT_DOUBLE_EQ(a["success_rate"].get<double>(), 0.5);
  const ProportionInterval ci = Wilson95(5, 10);
  EXPECT_EQ(a["success_ci95"], Json::array({ci.low, ci.high}));
  EXPECT_EQ(a["settled_runs"], 8);  // 2 and 7 never settle
  EXPECT_EQ(a["cpu_limited_runs"], 1);
  // Successes 1, 2, 4, 5, 8; stayed all but 1 and 5. Failures 0 (lost),
  // 3 and 9 (stalled), 6 (near miss), 7 (CPU limit).
  EXPECT_EQ(a["stayed_successes"], 3);
  EXPECT_DOUBLE_EQ(a["stayed_success_rate"].get<double>(), 0.3);
  const ProportionInterval stayed = Wilson95(3, 10);
  EXPECT_EQ(a["stayed_success_ci95"], Json::array({stayed.low, stayed.high}));
  // The stopping rule: the 5 successes and run 6.
  EXPECT_EQ(a["stop_rule_successes"], 6);
  EXPECT_DOUBLE_EQ(a["stop_rule_success_rate"].get<double>(), 0.6);
  const ProportionInterval stop = Wilson95(6, 10);
  EXPECT_EQ(a["stop_rule_success_ci95"], Json::array({stop.low, stop.high}));
  EXPECT_EQ(a["failure_classes"], (Json{{"success", 5},
                                        {"near_miss", 1},
                                        {"stalled", 2},
                                        {"lost_herd", 1},
                                        {"cpu_limited", 1}}));
  for (const char* key :
       {"median_final_error_max", "median_settling_time_s", "median_k_mean",
        "median_eta_mean", "median_tau_mean_s", "median_root_jump_p95_m",
        "median_saturated_share", "median_branch_switches"}) {
    EXPECT_TRUE(a[key].is_number()) << key;
  }
  EXPECT_EQ(j["timing_keys"],
            Json::array({"rows.tau_mean_s", "aggregate.median_tau_mean_s"}));
  EXPECT_TRUE(IsMonteCarloFile(dir_ + "/full.json"));
}

TEST_F(MonteCarloFile, ShardsMergeIntoTheUnshardedFile) {
  const std::string full = ReadText(Write("full.json", {1, 1}));
  const std::string a = Write("a.json", {1, 2});
  const std::string b = Write("b.json", {2, 2});
  MergeMonteCarloFiles({a, b}, dir_ + "/ab.json");
  EXPECT_EQ(ReadText(dir_ + "/ab.json"), full);
  // Any order; three shards; a merged file reads back.
  MergeMonteCarloFiles({b, a}, dir_ + "/ba.json");
  EXPECT_EQ(ReadText(dir_ + "/ba.json"), full);
  MergeMonteCarloFiles({Write("t3.json", {3, 3}), Write("t1.json", {1, 3}),
                        Write("t2.json", {2, 3})},
                       dir_ + "/three.json");
  EXPECT_EQ(ReadText(dir_ + "/three.json"), full);
  const MonteCarloFileContents merged = ReadMonteCarloFile(dir_ + "/ab.json");
  EXPECT_EQ(merged.rows.size(), 10u);
  EXPECT_EQ(merged.rows[1].root_jump_p95_m, 0.008);  // read back
  EXPECT_EQ(merged.rows[5].branch_switches, 5);
  EXPECT_EQ(merged.rows[6].stopped_at_success_s, 11.0);
  EXPECT_FALSE(merged.rows[0].stopped_at_success_s.has_value());
  EXPECT_FALSE(merged.rows[3].saturated_share.has_value());
  EXPECT_EQ(merged.range.first, 0);
  EXPECT_EQ(merged.range.end, 10);
  // A single complete file merges into itself.
  MergeMonteCarloFiles({dir_ + "/full.json"}, dir_ + "/self.json");
  EXPECT_EQ(ReadText(dir_ + "/self.json"), full);
}

TEST_F(MonteCarloFile, OverlapsAreRefused) {
  const std::string a = Write("a.json", {1, 2});
  const std::string b = Write("b.json", {2, 2});
  ExpectRefused({a, a}, {"a.json", "overlaps", "runs 0-4"});
  ExpectRefused({a, b, Write("full.json", {1, 1})}, {"overlaps", "full.json"});
  // Shards of different counts may mix, but not overlap.
  ExpectRefused({Write("q1.json", {1, 3}), Write("h1.json", {1, 2}), b},
                {"overlaps", "runs 0-2"});
}

TEST_F(MonteCarloFile, MissingRunsAreRefused) {
  const std::string a = Write("a.json", {1, 2});
  ExpectRefused({a}, {"runs 5-9", "missing"});
  ExpectRefused({Write("t1.json", {1, 3}), Write("t3.json", {3, 3})},
                {"runs 3-5", "missing"});
  ExpectRefused({Write("b.json", {2, 2})}, {"runs 0-4", "missing"});
  ExpectRefused({}, {"no Monte Carlo files"});
}

TEST_F(MonteCarloFile, DifferentExperimentsAreRefused) {
  const std::string a = Write("a.json", {1, 2});
  ExpectRefused({a, Write("seed.json", {2, 2}, 6)},
                {"seed.json", "'seed'", "a.json"});
  ExpectRefused({a, Write("runs.json", {2, 2}, 5, 12)}, {"'runs'"});
  const Scenario other = LoadScenario(
      testing::SourcePath("scenarios/paper/table1-exponential.yaml"),
      {{"solver.name", "lm-adaptive"}});
  ExpectRefused(
      {a, Write("solver.json", {2, 2}, 5, 10, &other)},
      {"solver.json", "'settings.solver'", "\"lm-adaptive\"", "\"lm\""});
  // Same settings reached with other flags: the overrides differ.
  overrides_ = {{"T", "0.01"}, {"solver.name", "lm"}};
  ExpectRefused({a, Write("order.json", {2, 2})}, {"'overrides'"});
  // Another commit or solver library, another perturbation.
  overrides_ = {{"solver.name", "lm"}, {"T", "0.01"}};
  const std::string b = Write("b.json", {2, 2});
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, Json>>{{"herdbench_commit", "0000"},
                                                 {"solver_library", "x 1.0"},
                                                 {"perturb", 0.5},
                                                 {"scenario", "paper/other"}}) {
    Json j = Json::parse(ReadText(b));
    j[key] = value;
    WriteText(dir_ + "/edited.json", j.dump(2));
    ExpectRefused({a, dir_ + "/edited.json"}, {"edited.json", "'" + key + "'"});
  }
}

TEST_F(MonteCarloFile, DamagedFilesAreRefusedWithTheirField) {
  const std::string a = Write("a.json", {1, 2});
  const std::string b = Write("b.json", {2, 2});
  ExpectRefused({a, dir_ + "/absent.json"}, {"absent.json", "cannot read"});
  WriteText(dir_ + "/text.json", "{\"format\": ");
  ExpectRefused({a, dir_ + "/text.json"}, {"text.json", "not valid JSON"});
  WriteText(dir_ + "/other.json", "{\"benchmarks\": []}");
  ExpectRefused({a, dir_ + "/other.json"},
                {"other.json", "not a Monte Carlo file"});
  EXPECT_FALSE(IsMonteCarloFile(dir_ + "/other.json"));
  EXPECT_FALSE(IsMonteCarloFile(dir_ + "/absent.json"));
  const auto edited = [&](const std::function<void(Json&)>& edit) {
    Json j = Json::parse(ReadText(b));
    edit(j);
    WriteText(dir_ + "/edited.json", j.dump(2));
    return dir_ + "/edited.json";
  };
  ExpectRefused({a, edited([](Json& j) { j["format_version"] = 1; })},
                {"'format_version'", "version 3"});
  ExpectRefused(
      {a, edited([](Json& j) { j["rows"][0]["failure_class"] = "lost"; })},
      {"'rows.0.failure_class'", "near_miss"});
  ExpectRefused(
      {a, edited([](Json& j) { j["rows"][1]["failure_class"] = "success"; })},
      {"'rows.1.failure_class'"});  // run 6 failed
  ExpectRefused(
      {a, edited([](Json& j) { j["rows"][1]["settled_and_stayed"] = true; })},
      {"'rows.1.settled_and_stayed'", "only for a success"});
  ExpectRefused({a, edited([](Json& j) { j["rows"].erase(0); })},
                {"edited.json", "'rows'", "expected 5 rows"});
  ExpectRefused({a, edited([](Json& j) { j["rows"][1]["seed"] = 12345; })},
                {"'rows.1.seed'"});
  ExpectRefused({a, edited([](Json& j) { j["rows"][2]["run"] = 9; })},
                {"'rows.2.run'"});
  ExpectRefused({a, edited([](Json& j) { j["rows"][0].erase("k_mean"); })},
                {"'rows.0.k_mean' is missing"});
  ExpectRefused({a, edited([](Json& j) { j["rows"][0]["success"] = 1; })},
                {"'rows.0.success'"});
  ExpectRefused({a, edited([](Json& j) { j["shard"]["first_run"] = 4; })},
                {"'shard'"});
  ExpectRefused({a, edited([](Json& j) { j["shard"]["index"] = 3; })},
                {"'shard'"});
}

TEST_F(MonteCarloFile, AFailedMergeKeepsAnExistingOutput) {
  const std::string a = Write("a.json", {1, 2});
  const std::string out = dir_ + "/merged.json";
  WriteText(out, "previous");
  EXPECT_THROW(MergeMonteCarloFiles({a}, out), MonteCarloMergeError);
  EXPECT_EQ(ReadText(out), "previous");
}

}  // namespace
}  // namespace herdbench
