// `herdbench merge` (bench/shard/shard_merge.h and the command): shards are
// joined in the suite's order with their entries byte for byte, and every
// kind of mismatch is refused with the files named, nothing written.
#include "bench/shard/shard_merge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "bench/results/benchmark_results.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace herdbench::bench {
namespace {

namespace fs = std::filesystem;

// One benchmark entry as Google Benchmark 1.7.1 writes it: a NaN counter and
// a deterministic counter (solver_iterations).
std::string Entry(const std::string& name, int value) {
  std::ostringstream e;
  e << "{\n      \"name\": \"" << name << "\",\n      \"run_name\": \"" << name
    << "\",\n      \"run_type\": \"iteration\",\n      \"iterations\": 1,\n"
    << "      \"real_time\": 1.5, \"cpu_time\": 1.5, \"time_unit\": \"ms\",\n"
    << "      \"k_mean\": NaN,\n      \"success\": " << value
    << ",\n      \"solver_iterations\": " << value * 7 << "\n    }";
  return e.str();
}

struct ShardFile {
  int index = 1, count = 2;
  std::vector<int> members;  // suite indices
  int total = 4;
  std::map<std::string, std::string> context_changes;
  std::set<int> skipped;  // suite indices that did not run ("skipped")
};

// Names of the suite used here, in suite order.
std::string NameAt(int i) {
  return "fam/b" + std::to_string(i);
}

std::string Write(const std::string& dir, const std::string& file,
                  const ShardFile& s) {
  std::map<std::string, std::string> context = {
      {"date", "2026-12-14T10:00:00+00:00"},
      {"host_name", "host" + std::to_string(s.index)},
      {"herdbench_commit", "abc123"},
      {"machine", "test-cpu-2c"},
      {"suite_mode", "quick"},
      {"suite_version", "v1"},
      {"shard_index", std::to_string(s.index)},
      {"shard_count", std::to_string(s.count)},
      {"shard_filter", ""},
      {"shard_plan", "plan1"},
      {"shard_total", std::to_string(s.total)},
      {"shard_expected_cost_s", std::to_string(s.index)},
  };
  std::string members;
  for (int m : s.members) {
    members += (members.empty() ? "" : ",") + std::to_string(m);
  }
  context["shard_members"] = members;
  for (const auto& [k, v] : s.context_changes) context[k] = v;
  std::string text = "{\n  \"context\": {\n";
  bool comma = false;
  for (const auto& [k, v] : context) {
    text +=
        std::string(comma ? ",\n" : "") + "    \"" + k + "\": \"" + v + "\"";
    comma = true;
  }
  text += "\n  },\n  \"benchmarks\": [\n    ";
  std::string skipped;
  comma = false;
  for (std::size_t i = 0; i < s.members.size(); ++i) {
    const int m = s.members[i];
    if (s.skipped.count(m) > 0) {
      skipped += std::string(skipped.empty() ? "" : ", ") + "{\"name\": \"" +
                 NameAt(m) + "\", \"error_message\": \"cannot take " +
                 std::to_string(m) + "\", \"position\": " + std::to_string(i) +
                 "}";
      continue;
    }
    text += (comma ? ",\n    " : "") + Entry(NameAt(m), m);
    comma = true;
  }
  text += "\n  ],\n  \"skipped\": [" + skipped + "]\n}\n";
  const std::string path = dir + "/" + file;
  std::ofstream(path) << text;
  return path;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class MergeTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::MakeTempDir("shard-merge"); }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string Shard1(ShardFile s = {1, 2, {0, 3}, 4, {}, {}}) {
    return Write(dir_, "s1.json", s);
  }
  std::string Shard2(ShardFile s = {2, 2, {1, 2}, 4, {}, {}}) {
    return Write(dir_, "s2.json", s);
  }
  // Expects a refusal naming each of `named`, and no output.
  void ExpectRefused(const std::vector<std::string>& inputs,
                     const std::vector<std::string>& named,
                     const std::string& reason) {
    const std::string out = dir_ + "/merged.json";
    try {
      MergeSuiteShards(inputs, out);
      ADD_FAILURE() << "merged, expected a refusal: " << reason;
    } catch (const MergeError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(reason), std::string::npos) << what;
      for (const std::string& f : named) {
        EXPECT_NE(what.find(f), std::string::npos) << f << " in: " << what;
      }
    }
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out + ".partial"));
  }
  std::string dir_;
};

TEST_F(MergeTest, JoinsInSuiteOrderEntriesByteForByte) {
  const std::string a = Shard1(), b = Shard2();
  fs::create_directories(dir_ + "/s1-trajectories");
  std::ofstream(dir_ + "/s1-trajectories/trajectory-x.csv") << "t\n0\n";
  const std::string out = dir_ + "/out/merged.json";
  const MergeSummary summary = MergeSuiteShards({b, a}, out);
  EXPECT_EQ(summary.shards, 2);
  EXPECT_EQ(summary.benchmarks, 4);
  const results::BenchmarkResults merged = results::LoadBenchmarkResults(out);
  ASSERT_EQ(merged.entries.size(), 4u);
  const std::string text = ReadAll(out);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(merged.entries[i].name, NameAt(i));
    EXPECT_EQ(merged.entries[i].counters.at("solver_iterations"), 7.0 * i);
    EXPECT_TRUE(std::isnan(merged.entries[i].counters.at("k_mean")));
    EXPECT_NE(text.find(Entry(NameAt(i), i)), std::string::npos) << i;
  }
  EXPECT_EQ(merged.Context("merged_from_shards"), "2");
  EXPECT_EQ(merged.Context("herdbench_commit"), "abc123");
  EXPECT_EQ(merged.Context("host_name"), "host1");  // shard 1's context
  for (const auto& [key, value] : merged.context) {
    EXPECT_NE(key.rfind("shard_", 0), 0u) << key;
  }
  EXPECT_TRUE(fs::exists(dir_ + "/out/merged-trajectories/trajectory-x.csv"));
  EXPECT_EQ(DefaultMergedPath(a, "R"),
            "R/test-cpu-2c/2026-12-14-abc123-quick.json");
}

// Skipped benchmarks keep their places in the suite through the merge,
// also a shard whose every benchmark was skipped.
TEST_F(MergeTest, SkippedBenchmarksKeepTheirPlaces) {
  const std::string a = Shard1({1, 2, {0, 3}, 4, {}, {0, 3}});
  const std::string b = Shard2({2, 2, {1, 2}, 4, {}, {2}});
  const std::string out = dir_ + "/merged.json";
  const MergeSummary summary = MergeSuiteShards({a, b}, out);
  EXPECT_EQ(summary.benchmarks, 4);
  const results::BenchmarkResults merged = results::LoadBenchmarkResults(out);
  EXPECT_EQ(
      merged.BaseNames(),
      (std::vector<std::string>{NameAt(0), NameAt(1), NameAt(2), NameAt(3)}));
  for (int i : {0, 2, 3}) {
    const auto reps = merged.Repetitions(NameAt(i));
    ASSERT_EQ(reps.size(), 1u);
    EXPECT_TRUE(reps[0]->skipped) << i;
    EXPECT_EQ(reps[0]->error_message, "cannot take " + std::to_string(i));
  }
  EXPECT_FALSE(merged.Repetitions(NameAt(1))[0]->skipped);
  const std::string text = ReadAll(out);
  EXPECT_NE(text.find("\"name\":\"fam/b2\",\"error_message\":\"cannot take "
                      "2\",\"position\":2}"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(Entry(NameAt(1), 1)), std::string::npos) << text;
}

TEST_F(MergeTest, RefusesDifferentRuns) {
  const std::string a = Shard1();
  const struct {
    const char* key;
    const char* value;
    const char* reason;
  } cases[] = {
      {"herdbench_commit", "def456", "different commits"},
      {"suite_mode", "full", "different modes"},
      {"suite_version", "v2", "different suite versions"},
      {"shard_filter", "^fam/", "different filters"},
      {"shard_plan", "plan2", "different shard plans"},
      {"machine", "other-cpu-8c", "context 'machine'"},
  };
  for (const auto& c : cases) {
    ShardFile s{2, 2, {1, 2}, 4, {}, {}};
    s.context_changes[c.key] = c.value;
    ExpectRefused({a, Shard2(s)}, {a, dir_ + "/s2.json"}, c.reason);
  }
  ExpectRefused({a, Shard2({2, 3, {1, 2}, 4, {}, {}})}, {a, dir_ + "/s2.json"},
                "different shard counts");
}

TEST_F(MergeTest, RefusesOverlapsAndMissingParts) {
  const std::string a = Shard1();
  ExpectRefused({a}, {a}, "missing shard(s) 2 of 2");
  const std::string copy = dir_ + "/s1-copy.json";
  fs::copy_file(a, copy);
  ExpectRefused({a, copy, Shard2()}, {a, copy}, "are both shard 1/2");
  // Shard 2 claiming a benchmark shard 1 already has.
  ExpectRefused({a, Shard2({2, 2, {1, 3}, 4, {}, {}})}, {a, dir_ + "/s2.json"},
                "overlap: benchmark 'fam/b3'");
  // A plan listing more benchmarks than the file holds.
  ShardFile short_file{2, 2, {1, 2}, 4, {}, {}};
  short_file.context_changes["shard_members"] = "1,2,5";
  ExpectRefused({a, Shard2(short_file)}, {dir_ + "/s2.json"},
                "has 2 benchmarks but its plan lists 3");
  // Benchmarks of the suite that no shard ran (also guards the allocation
  // of shard_total slots).
  ExpectRefused({a, Shard2({2, 2, {1}, 4, {}, {}})}, {},
                "the shards list 3 benchmarks but their suite has 4");
}

TEST_F(MergeTest, RefusesFilesThatAreNotShards) {
  const std::string plain = dir_ + "/plain.json";
  std::ofstream(plain) << "{\"context\": {}, \"benchmarks\": [" +
                              Entry("fam/b0", 0) + "]}";
  ExpectRefused({plain, Shard2()}, {plain}, "not a shard");
  const std::string broken = dir_ + "/broken.json";
  std::ofstream(broken) << "{\"context\": ";
  EXPECT_THROW(MergeSuiteShards({broken}, dir_ + "/m.json"),
               results::ResultsError);
}

TEST_F(MergeTest, DetectsMonteCarloFiles) {
  const std::string mc = dir_ + "/montecarlo.json";
  std::ofstream(mc) << "{\"runs\": [1, {\"format\": \"x\"}], \"format\": "
                       "\"herdbench-montecarlo\"}";
  EXPECT_EQ(DetectResultsKind(mc), ResultsKind::kMonteCarlo);
  EXPECT_EQ(DetectResultsKind(Shard1()), ResultsKind::kSuite);
}

TEST_F(MergeTest, CommandExitCodesAndMessages) {
  const std::string a = Shard1(), b = Shard2();
  const std::string out = dir_ + "/cli.json";
  testing::CommandResult r =
      testing::RunCommand(testing::CliPath(), {"merge", a, b, "--out", out});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("merged: " + out + " (4 benchmarks from 2 shards)"),
            std::string::npos)
      << r.out;
  // A refusal leaves an existing output as it was.
  const std::string before = ReadAll(out);
  r = testing::RunCommand(testing::CliPath(), {"merge", a, "--out", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing shard(s) 2 of 2"), std::string::npos) << r.err;
  EXPECT_EQ(ReadAll(out), before);
  r = testing::RunCommand(testing::CliPath(), {"merge", a, b});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out FILE or --results-dir DIR"), std::string::npos);
  const std::string mc = dir_ + "/montecarlo.json";
  std::ofstream(mc) << "{\"format\": \"herdbench-montecarlo\"}";
  r = testing::RunCommand(testing::CliPath(), {"merge", mc, "--out", out});
  EXPECT_EQ(r.exit_code, 2);
  // A damaged Monte Carlo file goes to the Monte Carlo merge, which names
  // the file and the missing field; the output is not written.
  EXPECT_NE(r.err.find(mc + ": field 'format_version' is missing"),
            std::string::npos)
      << r.err;
  r = testing::RunCommand(testing::CliPath(), {"merge", mc, a, "--out", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot merge Monte Carlo files"), std::string::npos);
  // report and compare read the merged file.
  r = testing::RunCommand(
      testing::CliPath(),
      {"report", out, "--out", dir_ + "/REPORT.md", "--no-figures"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = testing::RunCommand(testing::CliPath(), {"compare", out, out});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

}  // namespace
}  // namespace herdbench::bench
