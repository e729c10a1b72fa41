// The history of the fixture machine tests/history/data/results/m1/: four
// files whose names are not in date order, a quick run among full ones,
// benchmark names with and without Google Benchmark's option suffixes, a
// regression, an improvement, an errored benchmark, one removed and one
// added. The verdicts are the gate's (herdbench compare) on each pair.
#include "bench/history/machine_history.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bench/history/results_folder.h"
#include "tests/support/test_paths.h"

namespace herdbench::history {
namespace {

const char kReplay[] = "replay/s/lm";
const char kClosed[] = "closed_loop/s/implicit/lm/T:10";
const char kScaling[] = "scaling/lm/m:2";

class FixtureHistory : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::vector<MachineFolder> machines =
        FindMachineFolders(testing::SourcePath("tests/history/data/results"));
    ASSERT_EQ(machines.size(), 2u);
    history_ = new MachineHistory(BuildMachineHistory(machines[0]));
  }
  static void TearDownTestSuite() {
    delete history_;
    history_ = nullptr;
  }

  static const BenchmarkHistory& Benchmark(const std::string& name) {
    for (const BenchmarkHistory& b : history_->benchmarks) {
      if (b.name == name) return b;
    }
    ADD_FAILURE() << "no benchmark " << name;
    static const BenchmarkHistory none;
    return none;
  }
  static const CounterSeries& Series(const std::string& name,
                                     const std::string& counter) {
    const BenchmarkHistory& b = Benchmark(name);
    const auto it = b.counters.find(counter);
    if (it == b.counters.end()) {
      ADD_FAILURE() << name << " has no counter " << counter;
      static const CounterSeries none;
      return none;
    }
    return it->second;
  }
  static Step StepOf(const std::string& name, const std::string& counter,
                     std::size_t run) {
    const CounterSeries& s = Series(name, counter);
    return run < s.steps.size() ? s.steps[run].step : Step::kNone;
  }

  static MachineHistory* history_;
};

MachineHistory* FixtureHistory::history_ = nullptr;

TEST_F(FixtureHistory, FilesInDateOrderWithTheirZones) {
  // d-quick.json (c1) is at 10:00 +02:00, before c-full.json (c2) at 09:00
  // UTC: the order reads the zone, not the text or the file name.
  ASSERT_EQ(history_->runs.size(), 4u);
  EXPECT_EQ(history_->machine, "m1");
  const char* commits[] = {"c1", "c2", "c3", "c4"};
  const char* files[] = {"d-quick.json", "c-full.json", "b-full.json",
                         "a-full.json"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(history_->runs[i].commit, commits[i]) << i;
    EXPECT_EQ(history_->runs[i].file, files[i]) << i;
  }
  EXPECT_EQ(history_->runs[0].kind, "quick");
  EXPECT_EQ(history_->runs[1].kind, "full");
  EXPECT_EQ(history_->pairs.size(), 3u);
}

TEST_F(FixtureHistory, OneBenchmarkAcrossNamesWithAndWithoutSuffixes) {
  // ".../min_time:0.020/repeats:2", ".../min_time:0.200/repeats:2" and the
  // bare name are one benchmark.
  std::vector<std::string> names;
  for (const BenchmarkHistory& b : history_->benchmarks)
    names.push_back(b.name);
  EXPECT_EQ(names, (std::vector<std::string>{kReplay, kClosed, kScaling}));
  const CounterSeries& it = Series(kReplay, "solver_iterations");
  ASSERT_EQ(it.values.size(), 4u);
  EXPECT_EQ(it.values[0], 4.0);
  EXPECT_EQ(it.values[1], 4.0);
  EXPECT_EQ(it.values[2], 5.0);
  EXPECT_TRUE(std::isnan(it.values[3]));  // errored
  EXPECT_EQ(Benchmark(kReplay).status[3], "errored: solver crashed");
  EXPECT_EQ(Benchmark(kClosed).status[3], "");
  EXPECT_EQ(Benchmark(kScaling).status[0], "");
  EXPECT_EQ(Benchmark(kScaling).status[3], "ok");
}

TEST_F(FixtureHistory, WallTimeIsTheMedianInSeconds) {
  // Two repetitions of 10 and 10.5 ms.
  const CounterSeries& t = Series(kReplay, "real_time");
  EXPECT_NEAR(t.values[0], 0.01025, 1e-12);
}

TEST_F(FixtureHistory, QuickNextToFullIsNotComparable) {
  const PairVerdicts& pair = history_->pairs[0];
  EXPECT_FALSE(pair.comparable);
  ASSERT_FALSE(pair.reasons.empty());
  EXPECT_NE(pair.reasons[0].find("suite_mode"), std::string::npos);
  EXPECT_EQ(StepOf(kReplay, "solver_iterations", 1), Step::kNotComparable);
  EXPECT_EQ(StepOf(kReplay, "tau_mean", 1), Step::kNotComparable);
  EXPECT_EQ(Benchmark(kReplay).steps[1].step, Step::kNotComparable);
  EXPECT_EQ(StepOf(kReplay, "solver_iterations", 0), Step::kNone);
}

TEST_F(FixtureHistory, TheGatesVerdictsBetweenComparableFiles) {
  const PairVerdicts& pair = history_->pairs[1];
  EXPECT_TRUE(pair.comparable);
  EXPECT_EQ(pair.regressions, 1);
  EXPECT_EQ(pair.improvements, 1);
  EXPECT_EQ(pair.matched, 2);
  EXPECT_EQ(StepOf(kReplay, "solver_iterations", 2), Step::kRegression);
  EXPECT_NE(Series(kReplay, "solver_iterations")
                .steps[2]
                .note.find("higher "
                           "is worse"),
            std::string::npos);
  EXPECT_EQ(StepOf(kReplay, "residual_evals", 2), Step::kUnchanged);
  EXPECT_EQ(StepOf(kReplay, "success_rate", 2), Step::kUnchanged);
  EXPECT_EQ(StepOf(kReplay, "tau_mean", 2), Step::kNone);  // not gated
  EXPECT_EQ(StepOf(kClosed, "k_mean", 2), Step::kImprovement);
  EXPECT_EQ(StepOf(kClosed, "k_max_seen", 2), Step::kUnchanged);
  EXPECT_EQ(StepOf(kClosed, "eta_mean", 2), Step::kNone);
  // Two repetitions a side cannot reach p < 0.05: the wall time is unchanged.
  EXPECT_EQ(StepOf(kClosed, "real_time", 2), Step::kUnchanged);
  EXPECT_EQ(Benchmark(kReplay).steps[2].step, Step::kUnchanged);
}

TEST_F(FixtureHistory, ErroredRemovedAndAddedBenchmarks) {
  const PairVerdicts& pair = history_->pairs[2];
  EXPECT_TRUE(pair.comparable);
  // The errored benchmark fails the gate, for each of its counters too.
  EXPECT_EQ(Benchmark(kReplay).steps[3].step, Step::kRegression);
  EXPECT_EQ(StepOf(kReplay, "solver_iterations", 3), Step::kRegression);
  EXPECT_EQ(StepOf(kReplay, "tau_mean", 3), Step::kRegression);
  EXPECT_EQ(StepOf(kClosed, "k_mean", 3), Step::kAbsent);
  EXPECT_EQ(StepOf(kScaling, "solver_iterations", 3), Step::kAbsent);
  EXPECT_EQ(pair.removed, 1);
  EXPECT_EQ(pair.added, 1);
  // Half of the previous file's benchmarks are gone: a file-level row.
  ASSERT_EQ(pair.notes.size(), 1u);
  EXPECT_NE(pair.notes[0].find("missing"), std::string::npos);
  // A benchmark absent from both files of a pair has no step there.
  EXPECT_EQ(Benchmark(kScaling).steps[1].step, Step::kNone);
}

TEST_F(FixtureHistory, RowsAreNotKeptInThePairs) {
  for (const PairVerdicts& p : history_->pairs) {
    EXPECT_TRUE(p.rows.empty());
    EXPECT_TRUE(p.errored.empty());
  }
}

TEST(MachineHistory, AFileThatIsNotResultsIsNamed) {
  MachineFolder folder;
  folder.machine = "m";
  folder.files = {testing::SourcePath("tests/history/data/bad/m/broken.json")};
  try {
    BuildMachineHistory(folder);
    FAIL() << "no error";
  } catch (const results::ResultsError& e) {
    EXPECT_EQ(e.file(), folder.files[0]);
  }
}

TEST(StepSeverity, RegressionFirst) {
  EXPECT_LT(StepSeverity(Step::kRegression), StepSeverity(Step::kImprovement));
  EXPECT_LT(StepSeverity(Step::kImprovement), StepSeverity(Step::kWarning));
  EXPECT_LT(StepSeverity(Step::kWarning), StepSeverity(Step::kUnchanged));
  EXPECT_LT(StepSeverity(Step::kUnchanged), StepSeverity(Step::kNone));
  EXPECT_STREQ(StepCode(Step::kNone), "");
  EXPECT_STREQ(StepCode(Step::kRegression), "R");
  EXPECT_STREQ(StepCode(Step::kNotComparable), "X");
}

}  // namespace
}  // namespace herdbench::history
