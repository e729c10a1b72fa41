// The Google Benchmark 1.7.1 JSON reader: the fixed fields and counters,
// bare NaN / Infinity tokens, repeated keys, time units, suffix stripping,
// and every class of unusable input with a message naming file and field.
#include "bench/results/benchmark_results.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "tests/compare/results_json.h"
#include "tests/support/test_paths.h"

namespace herdbench::results {
namespace {

using ::herdbench::testing::Parse;
using ::herdbench::testing::Repetition;
using ::herdbench::testing::ResultsFile;

/// Parses `text` expecting a ResultsError; returns its what().
std::string ErrorOf(const std::string& text, const std::string& field) {
  try {
    Parse(text, "bad.json");
  } catch (const ResultsError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.field(), field) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << text;
  return "";
}

/// A one-entry file whose entry has `fields` after its name.
std::string OneEntry(const std::string& fields) {
  return "{\"benchmarks\": [{\"name\": \"b\"" +
         (fields.empty() ? "" : ", " + fields) + "}]}";
}

TEST(BenchmarkResults, ReadsTheSuiteFixture) {
  const BenchmarkResults r = LoadBenchmarkResults(
      testing::SourcePath("tests/compare/data/suite_results.json"));
  EXPECT_EQ(r.Context("suite_mode"), "full");
  EXPECT_EQ(r.Context("iteration_cap"), "1000");
  EXPECT_EQ(r.Context("num_cpus"), "2");
  EXPECT_EQ(r.Context("cpu_scaling_enabled"), "false");
  EXPECT_EQ(r.Context("caches"), "[]");
  EXPECT_EQ(r.Context("no such key", "fallback"), "fallback");
  ASSERT_EQ(r.entries.size(), 18u);

  const std::vector<std::string> names = r.BaseNames();
  ASSERT_EQ(names.size(), 4u);
  EXPECT_EQ(names[0], "closed_loop/table1-inverse/implicit/lm/T:100");
  EXPECT_EQ(names[1], "replay/table1-inverse/lm");
  EXPECT_EQ(names[2], "instructions/lm");
  EXPECT_EQ(names[3], "closed_loop/table1-inverse/implicit/ipopt/T:100");

  const auto closed = r.Repetitions(names[0]);
  ASSERT_EQ(closed.size(), 3u);
  EXPECT_EQ(closed[2]->repetition_index, 2);
  EXPECT_EQ(closed[0]->repetitions, 3);
  EXPECT_EQ(closed[0]->time_unit, "ms");
  EXPECT_NEAR(closed[0]->real_time_s, closed[0]->real_time * 1e-3, 1e-15);
  EXPECT_EQ(closed[0]->Counter("k_max_seen", -1), 1000);
  EXPECT_EQ(closed[0]->Counter("failures", -1), 149);
  EXPECT_EQ(closed[0]->Counter("absent", -1), -1);

  const BenchmarkEntry* cv = r.Aggregate(names[0], "cv");
  ASSERT_NE(cv, nullptr);
  EXPECT_TRUE(cv->is_aggregate());
  EXPECT_EQ(cv->repetition_index, -1);
  EXPECT_TRUE(std::isnan(cv->Counter("success", 0)));  // bare NaN in the file
  EXPECT_EQ(r.Aggregate(names[0], "p95"), nullptr);

  const auto replay = r.Repetitions(names[1]);
  ASSERT_EQ(replay.size(), 5u);
  EXPECT_EQ(replay[0]->label, "built-in (Eigen 3.4.0)");

  const auto errored = r.Repetitions(names[3]);
  ASSERT_EQ(errored.size(), 1u);
  EXPECT_TRUE(errored[0]->error_occurred);
  EXPECT_EQ(errored[0]->error_message, "ipopt: not built in");
}

TEST(BenchmarkResults, CounterNamedLikeAFixedFieldIsRefused) {
  // Google Benchmark 1.7.1 writes a user counter named like a fixed field
  // after that field, in the same object; the suite never names one so, and
  // such a file is refused rather than read one way or the other.
  const std::string what = ErrorOf(
      OneEntry("\"iterations\": 7970, \"real_time\": 1, \"time_unit\": \"us\", "
               "\"iterations\": 2.2067e+02, \"residual_evals\": 221"),
      "benchmarks[0].iterations");
  EXPECT_NE(what.find("appears more than once"), std::string::npos) << what;
}

TEST(BenchmarkResults, FixtureReplayHasItsIterationsCounter) {
  const BenchmarkResults r = LoadBenchmarkResults(
      testing::SourcePath("tests/compare/data/suite_results.json"));
  const auto replay = r.Repetitions("replay/table1-inverse/lm");
  ASSERT_FALSE(replay.empty());
  EXPECT_EQ(replay[0]->iterations, 1);
  EXPECT_DOUBLE_EQ(replay[0]->Counter("solver_iterations", 0), 220.671);
}

TEST(BenchmarkResults, BareNonFiniteTokensStayDistinct) {
  const BenchmarkResults r = Parse(
      OneEntry("\"a\": NaN, \"b\": Infinity, \"c\": -Infinity, \"d\": -NaN, "
               "\"e\": null, \"real_time\": NaN, \"cpu_time\": Infinity"));
  const BenchmarkEntry& e = r.entries.at(0);
  EXPECT_TRUE(std::isnan(e.Counter("a", 0)));
  EXPECT_EQ(e.Counter("b", 0), INFINITY);
  EXPECT_EQ(e.Counter("c", 0), -INFINITY);
  EXPECT_TRUE(std::isnan(e.Counter("d", 0)));
  EXPECT_TRUE(std::isnan(e.Counter("e", 0)));  // null reads as NaN
  EXPECT_TRUE(std::isnan(e.real_time));
  EXPECT_TRUE(std::isnan(e.real_time_s));
  EXPECT_EQ(e.cpu_time_s, INFINITY);
}

TEST(BenchmarkResults, NonFiniteWordsInsideStringsAreText) {
  const BenchmarkResults r = Parse(
      "{\"context\": {\"note\": \"NaN and Infinity \\\" null\", \"x\": NaN},"
      " \"benchmarks\": [{\"name\": \"a/NaN/Infinity\", \"error_message\": "
      "\"-Infinity\", \"label\": \"null\", \"k\": 1}]}");
  EXPECT_EQ(r.Context("note"), "NaN and Infinity \" null");
  EXPECT_EQ(r.Context("x"), "NaN");
  EXPECT_EQ(r.entries.at(0).name, "a/NaN/Infinity");
  EXPECT_EQ(r.entries.at(0).error_message, "-Infinity");
  EXPECT_EQ(r.entries.at(0).label, "null");
  EXPECT_EQ(r.entries.at(0).Counter("k", 0), 1);
}

TEST(BenchmarkResults, TimeUnitsConvertToSeconds) {
  const std::pair<const char*, double> units[] = {
      {"ns", 1e-9}, {"us", 1e-6}, {"ms", 1e-3}, {"s", 1.0}};
  for (const auto& [unit, scale] : units) {
    const BenchmarkResults r = Parse(OneEntry(
        std::string("\"real_time\": 2.5, \"cpu_time\": 4, \"time_unit\": \"") +
        unit + "\""));
    EXPECT_DOUBLE_EQ(r.entries[0].real_time_s, 2.5 * scale) << unit;
    EXPECT_DOUBLE_EQ(r.entries[0].cpu_time_s, 4 * scale) << unit;
    EXPECT_EQ(r.entries[0].real_time, 2.5);
  }
  // No time_unit: Google Benchmark's default, ns.
  EXPECT_DOUBLE_EQ(Parse(OneEntry("\"real_time\": 3")).entries[0].real_time_s,
                   3e-9);
}

TEST(BenchmarkResults, DefaultsOfAbsentFields) {
  const BenchmarkEntry e = Parse(OneEntry("")).entries.at(0);
  EXPECT_EQ(e.run_name, "b");
  EXPECT_EQ(e.base_name, "b");
  EXPECT_EQ(e.run_type, "iteration");
  EXPECT_EQ(e.repetition_index, -1);
  EXPECT_EQ(e.repetitions, 1);
  EXPECT_FALSE(e.error_occurred);
  EXPECT_TRUE(std::isnan(e.real_time));
  EXPECT_TRUE(e.counters.empty());
  // No context at all is fine.
  EXPECT_TRUE(Parse(OneEntry("")).context.empty());
}

TEST(BenchmarkResults, AggregateRunNameWithoutRunName) {
  const BenchmarkResults r = Parse(
      "{\"benchmarks\": [{\"name\": \"f/x/repeats:3_median\", \"run_type\": "
      "\"aggregate\", \"aggregate_name\": \"median\", \"aggregate_unit\": "
      "\"time\"}]}");
  EXPECT_EQ(r.entries[0].run_name, "f/x/repeats:3");
  EXPECT_EQ(r.entries[0].base_name, "f/x");
  EXPECT_NE(r.Aggregate("f/x", "median"), nullptr);
  EXPECT_TRUE(r.Repetitions("f/x").empty());
}

TEST(BenchmarkResults, LoadNamesTheMissingFile) {
  const std::string path = "/nonexistent/dir/base.json";
  try {
    LoadBenchmarkResults(path);
    FAIL();
  } catch (const ResultsError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos)
        << e.what();
  }
}

TEST(BenchmarkResults, LoadRejectsAFolder) {
  const std::string dir = testing::MakeTempDir("results-folder");
  try {
    LoadBenchmarkResults(dir);
    FAIL();
  } catch (const ResultsError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST(BenchmarkResults, NotJsonGivesTheOriginalLineAndColumn) {
  // The NaN before the error is rewritten internally; the position must
  // still refer to the text as written.
  const std::string text =
      "{\"benchmarks\": [\n{\"name\": \"a\", \"x\": NaN, ]}";
  const std::string what = ErrorOf(text, "");
  EXPECT_NE(what.find("not JSON"), std::string::npos) << what;
  EXPECT_NE(what.find("line 2, column 25"), std::string::npos) << what;
  EXPECT_NE(ErrorOf("", "").find("not JSON"), std::string::npos);
  EXPECT_NE(ErrorOf("compare: PASS", "").find("line 1"), std::string::npos);
}

TEST(BenchmarkResults, SchemaErrorsNameTheField) {
  EXPECT_NE(ErrorOf("[1, 2]", "").find("expected a JSON object"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\"context\": {}}", "benchmarks").find("missing"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf("{\"benchmarks\": {}}", "benchmarks").find("expected an array"),
      std::string::npos);
  EXPECT_NE(ErrorOf("{\"context\": 3, \"benchmarks\": []}", "context")
                .find("expected an object"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\"benchmarks\": [{\"name\": \"a\"}, 5]}", "benchmarks[1]")
                .find("expected a benchmark entry"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf("{\"benchmarks\": [{\"run_name\": \"a\"}]}", "benchmarks[0].name")
          .find("missing"),
      std::string::npos);
  EXPECT_NE(ErrorOf("{\"benchmarks\": [{\"name\": 3}]}", "benchmarks[0].name")
                .find("expected a string, got a number (3)"),
            std::string::npos);
}

TEST(BenchmarkResults, WronglyTypedKnownFields) {
  struct Case {
    const char* fields;
    const char* field;
    const char* expected;
  };
  const Case cases[] = {
      {"\"real_time\": \"fast\"", "real_time", "expected a number"},
      {"\"cpu_time\": [1]", "cpu_time", "expected a number"},
      {"\"iterations\": true", "iterations", "expected a number"},
      {"\"error_occurred\": \"yes\"", "error_occurred",
       "expected true or false"},
      {"\"repetitions\": 1.5", "repetitions", "expected an integer"},
      {"\"repetition_index\": NaN", "repetition_index", "got a number (NaN)"},
      {"\"threads\": \"1\"", "threads", "expected an integer"},
      {"\"run_type\": \"average\"", "run_type",
       "\"iteration\" or \"aggregate\""},
      {"\"run_name\": null", "run_name", "expected a string"},
      {"\"label\": 7", "label", "expected a string"},
      {"\"time_unit\": \"min\"", "time_unit",
       "\"ns\", \"us\", \"ms\" or \"s\""},
      {"\"k_mean\": \"3\"", "k_mean", "expected a number"},
      {"\"success\": {}", "success", "expected a number"},
      {"\"k_mean\": 1, \"k_mean\": 2", "k_mean", "appears more than once"},
      {"\"iterations\": 1, \"iterations\": 2, \"iterations\": 3", "iterations",
       "appears more than once"},
  };
  for (const Case& c : cases) {
    const std::string what =
        ErrorOf(OneEntry(c.fields), std::string("benchmarks[0].") + c.field);
    EXPECT_NE(what.find(c.expected), std::string::npos)
        << c.fields << " -> " << what;
  }
}

TEST(BenchmarkResults, IntegralFloatsAreIntegers) {
  const BenchmarkResults r = Parse(OneEntry("\"repetitions\": 5.0"));
  EXPECT_EQ(r.entries[0].repetitions, 5);
}

TEST(BenchmarkResults, BaseNamesAndRepetitionsKeepFileOrder) {
  const BenchmarkResults r = Parse(
      ResultsFile({Repetition("b/x/repeats:2", 0, 1), Repetition("a/y", 0, 1),
                   Repetition("b/x/repeats:2", 1, 1)}));
  EXPECT_EQ(r.BaseNames(), (std::vector<std::string>{"b/x", "a/y"}));
  const auto reps = r.Repetitions("b/x");
  ASSERT_EQ(reps.size(), 2u);
  EXPECT_EQ(reps[1]->repetition_index, 1);
}

// The suite's "skipped" array: one errored entry per benchmark, at the
// place the benchmark had in the run.
TEST(BenchmarkResults, SkippedBenchmarksTakeTheirPlaces) {
  const BenchmarkResults r = Parse(
      "{\"benchmarks\": [{\"name\": \"f/a\"}, {\"name\": \"f/c\"}, "
      "{\"name\": \"f/c\"}],\n"
      " \"skipped\": [{\"name\": \"f/0\", \"error_message\": \"x\", "
      "\"position\": 0},\n"
      "  {\"name\": \"f/b\", \"error_message\": \"not built in\", "
      "\"position\": 2},\n"
      "  {\"name\": \"f/z\", \"error_message\": \"\", \"position\": 4},\n"
      "  {\"name\": \"f/end\", \"error_message\": \"no place\"}]}");
  EXPECT_EQ(r.BaseNames(), (std::vector<std::string>{"f/0", "f/a", "f/b", "f/c",
                                                     "f/z", "f/end"}));
  const auto b = r.Repetitions("f/b");
  ASSERT_EQ(b.size(), 1u);
  EXPECT_TRUE(b[0]->error_occurred);
  EXPECT_TRUE(b[0]->skipped);
  EXPECT_EQ(b[0]->error_message, "not built in");
  EXPECT_EQ(r.Repetitions("f/c").size(), 2u);
  EXPECT_FALSE(r.Repetitions("f/c")[0]->skipped);
  // Only skipped benchmarks: a file still (a shard can be all skipped).
  EXPECT_EQ(Parse("{\"benchmarks\": [], \"skipped\": [{\"name\": \"f/a\", "
                  "\"error_message\": \"m\", \"position\": 0}]}")
                .BaseNames(),
            std::vector<std::string>{"f/a"});
}

TEST(BenchmarkResults, MalformedSkippedIsRefused) {
  const std::string one = "{\"benchmarks\": [{\"name\": \"f/a\"}], ";
  EXPECT_NE(
      ErrorOf(one + "\"skipped\": {}}", "skipped").find("expected an array"),
      std::string::npos);
  for (const char* item :
       {"3", "{}", "{\"name\": \"\", \"error_message\": \"m\"}",
        "{\"name\": \"f/b\"}",
        "{\"name\": \"f/b\", \"error_message\": \"m\", \"position\": 1.5}",
        "{\"name\": \"f/b\", \"error_message\": 2}"}) {
    EXPECT_NE(ErrorOf(one + "\"skipped\": [" + item + "]}", "skipped[0]")
                  .find("expected an object with a non-empty string"),
              std::string::npos)
        << item;
  }
  // Beyond the benchmarks before it, or not after the previous one.
  EXPECT_NE(ErrorOf(one + "\"skipped\": [{\"name\": \"f/b\", "
                          "\"error_message\": \"m\", \"position\": 2}]}",
                    "skipped[0].position")
                .find("at most the number of benchmarks before it (1), got 2"),
            std::string::npos);
  ErrorOf(one +
              "\"skipped\": [{\"name\": \"f/b\", \"error_message\": "
              "\"m\", \"position\": 1}, {\"name\": \"f/c\", "
              "\"error_message\": \"m\", \"position\": 1}]}",
          "skipped[1].position");
  ErrorOf(one +
              "\"skipped\": [{\"name\": \"f/b\", \"error_message\": "
              "\"m\", \"position\": -1}]}",
          "skipped[0].position");
  // Twice, or also among the benchmarks that ran.
  EXPECT_NE(ErrorOf(one + "\"skipped\": [{\"name\": \"f/a\", "
                          "\"error_message\": \"m\"}]}",
                    "skipped[0].name")
                .find("appears again"),
            std::string::npos);
  ErrorOf(one +
              "\"skipped\": [{\"name\": \"f/b\", \"error_message\": "
              "\"m\"}, {\"name\": \"f/b\", \"error_message\": \"m\"}]}",
          "skipped[1].name");
}

TEST(StripBenchmarkSuffixes, EachSuffix) {
  EXPECT_EQ(StripBenchmarkSuffixes("f/a/iterations:1"), "f/a");
  EXPECT_EQ(StripBenchmarkSuffixes("f/a/repeats:10"), "f/a");
  EXPECT_EQ(StripBenchmarkSuffixes("f/a/min_time:0.050"), "f/a");
  EXPECT_EQ(StripBenchmarkSuffixes("f/a/min_time:2"), "f/a");
  EXPECT_EQ(StripBenchmarkSuffixes("f/a/min_time:1e-2"), "f/a");
  EXPECT_EQ(StripBenchmarkSuffixes("f/a/min_warmup_time:0.5"), "f/a");
  EXPECT_EQ(StripBenchmarkSuffixes("f/a/manual_time"), "f/a");
  EXPECT_EQ(StripBenchmarkSuffixes("f/a/real_time"), "f/a");
  EXPECT_EQ(StripBenchmarkSuffixes("f/a/process_time"), "f/a");
  EXPECT_EQ(StripBenchmarkSuffixes("f/a/threads:4"), "f/a");
}

TEST(StripBenchmarkSuffixes, Combinations) {
  EXPECT_EQ(
      StripBenchmarkSuffixes(
          "replay/table1-inverse/lm/min_time:0.200/repeats:3/manual_time"),
      "replay/table1-inverse/lm");
  EXPECT_EQ(StripBenchmarkSuffixes(
                "closed_loop/table1-inverse/implicit/lm/T:10/iterations:1/"
                "repeats:3"),
            "closed_loop/table1-inverse/implicit/lm/T:10");
  EXPECT_EQ(StripBenchmarkSuffixes(
                "jacobian/inverse/analytic/m:5,n:5/min_time:0.050/repeats:1"),
            "jacobian/inverse/analytic/m:5,n:5");
  EXPECT_EQ(StripBenchmarkSuffixes(
                "x/min_time:0.5/iterations:9/repeats:2/real_time/threads:2"),
            "x");
  // Any order.
  EXPECT_EQ(StripBenchmarkSuffixes("x/threads:2/manual_time/repeats:2/"
                                   "min_time:0.1/iterations:3"),
            "x");
}

TEST(StripBenchmarkSuffixes, KeepsTheBenchmarksOwnParts) {
  EXPECT_EQ(StripBenchmarkSuffixes("closed_loop/s/implicit/lm/T:10"),
            "closed_loop/s/implicit/lm/T:10");
  EXPECT_EQ(StripBenchmarkSuffixes("scaling/lm/m:5,n:5"), "scaling/lm/m:5,n:5");
  // Option words in the middle are part of the name.
  EXPECT_EQ(StripBenchmarkSuffixes("f/real_time/x"), "f/real_time/x");
  // Not an option value.
  EXPECT_EQ(StripBenchmarkSuffixes("f/iterations:many"), "f/iterations:many");
  EXPECT_EQ(StripBenchmarkSuffixes("f/repeats:"), "f/repeats:");
  EXPECT_EQ(StripBenchmarkSuffixes("f/min_time:fast"), "f/min_time:fast");
  // The first component is never removed.
  EXPECT_EQ(StripBenchmarkSuffixes("manual_time"), "manual_time");
  EXPECT_EQ(StripBenchmarkSuffixes(""), "");
}

}  // namespace
}  // namespace herdbench::results
