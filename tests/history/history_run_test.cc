// What the history reads from a results file's context: the date (ISO
// 8601 with its zone), the order of files, and the kind of run.
#include "bench/history/history_run.h"

#include <gtest/gtest.h>

#include "bench/results/benchmark_results.h"

namespace herdbench::history {
namespace {

results::BenchmarkResults WithContext(const std::string& context) {
  return results::ParseBenchmarkResults(
      "{\"context\": {" + context +
          "}, \"benchmarks\": [{\"name\": \"f/a/repeats:1\", \"run_name\": "
          "\"f/a/repeats:1\", \"run_type\": \"iteration\", \"repetitions\": "
          "1, \"repetition_index\": 0, \"iterations\": 1, \"real_time\": 1, "
          "\"cpu_time\": 1, \"time_unit\": \"ns\"}]}",
      "ctx.json");
}

TEST(ParseContextDate, ReadsTheZone) {
  long long utc = 0, other = 0;
  ASSERT_TRUE(ParseContextDate("2026-12-22T11:26:32+00:00", &utc));
  ASSERT_TRUE(ParseContextDate("2026-12-22T13:26:32+02:00", &other));
  EXPECT_EQ(utc, other);
  ASSERT_TRUE(ParseContextDate("2026-12-22T11:26:32Z", &other));
  EXPECT_EQ(utc, other);
  ASSERT_TRUE(ParseContextDate("2026-12-22T11:26:32", &other));
  EXPECT_EQ(utc, other);
  ASSERT_TRUE(ParseContextDate("2026-12-22T06:26:32.123456-0500", &other));
  EXPECT_EQ(utc, other);
}

TEST(ParseContextDate, CountsDaysAcrossYearsAndLeapDays) {
  long long t = 0;
  ASSERT_TRUE(ParseContextDate("1970-01-01T00:00:00Z", &t));
  EXPECT_EQ(t, 0);
  ASSERT_TRUE(ParseContextDate("1970-01-02T00:00:01Z", &t));
  EXPECT_EQ(t, 86401);
  ASSERT_TRUE(ParseContextDate("2000-03-01T00:00:00Z", &t));
  EXPECT_EQ(t, 951868800);  // 2000 is a leap year
  ASSERT_TRUE(ParseContextDate("2024-02-29T00:00:00Z", &t));
  EXPECT_EQ(t, 1709164800);
}

TEST(ParseContextDate, RefusesOtherText) {
  long long t = 0;
  for (const char* bad :
       {"", "2026-12-22", "2026-12-22T11:26", "22/12/2026 11:26:32",
        "2026-13-01T00:00:00Z", "2026-02-30T00:00:00Z", "2023-02-29T00:00:00Z",
        "2026-12-22T24:00:00Z", "2026-12-22T11:26:32+0",
        "2026-12-22T11:26:32 x", "1969-12-31T23:59:59Z"}) {
    EXPECT_FALSE(ParseContextDate(bad, &t)) << bad;
  }
}

TEST(DescribeRun, CommitDateAndSettings) {
  const HistoryRun run = DescribeRun(
      WithContext("\"date\": \"2026-12-22T11:26:32+00:00\", "
                  "\"herdbench_commit\": \"6c8f15ae12b9\", \"suite_mode\": "
                  "\"full\", \"suite_repetitions\": \"3\", \"iteration_cap\": "
                  "\"1000\", \"host_name\": \"vm\""),
      "results/m/2026-12-22-6c8f15ae12b9.json");
  EXPECT_EQ(run.file, "2026-12-22-6c8f15ae12b9.json");
  EXPECT_EQ(run.commit, "6c8f15ae12b9");
  EXPECT_EQ(run.date, "2026-12-22T11:26:32+00:00");
  EXPECT_EQ(run.kind, "full");
  EXPECT_EQ(run.setup,
            "suite_mode full, suite_repetitions 3, iteration_cap 1000");
  EXPECT_EQ(run.benchmarks, 1);
}

TEST(DescribeRun, KindsOfRuns) {
  const std::string date = "\"date\": \"2026-01-01T00:00:00Z\", ";
  EXPECT_EQ(
      DescribeRun(WithContext(date + "\"suite_mode\": \"quick\""), "q").kind,
      "quick");
  EXPECT_EQ(DescribeRun(WithContext(date.substr(0, date.size() - 2)), "n").kind,
            "unknown mode");
  EXPECT_EQ(
      DescribeRun(WithContext(date + "\"suite_mode\": \"full\", "
                                     "\"shard_index\": \"2\", \"shard_count\": "
                                     "\"4\", \"shard_filter\": \"\""),
                  "s")
          .kind,
      "full, shard 2/4");
  EXPECT_EQ(
      DescribeRun(WithContext(date + "\"suite_mode\": \"quick\", "
                                     "\"shard_index\": \"1\", \"shard_count\": "
                                     "\"2\", \"shard_filter\": \"replay/\""),
                  "f")
          .kind,
      "quick, shard 1/2, filtered: replay/");
  EXPECT_EQ(
      DescribeRun(WithContext(date + "\"suite_mode\": \"full\", "
                                     "\"benchmark_filter\": \"^scaling/\""),
                  "r")
          .kind,
      "full, filtered: ^scaling/");
  EXPECT_EQ(DescribeRun(WithContext(date + "\"suite_mode\": \"full\", "
                                           "\"benchmark_filter\": \"\""),
                        "w")
                .kind,
            "full");
  EXPECT_EQ(DescribeRun(WithContext(date + "\"suite_mode\": \"full\", "
                                           "\"merged_from_shards\": \"4\""),
                        "m")
                .kind,
            "full, merged from 4 shards");
  EXPECT_EQ(DescribeRun(WithContext(date + "\"herdbench_commit\": \"x\""), "u")
                .commit,
            "x");
  EXPECT_EQ(
      DescribeRun(WithContext(date + "\"suite_mode\": \"full\""), "u").commit,
      "unknown");
}

TEST(DescribeRun, RefusesAMissingOrUnreadableDateNamingTheFile) {
  try {
    DescribeRun(WithContext("\"suite_mode\": \"full\""), "results/m/x.json");
    FAIL() << "no error";
  } catch (const results::ResultsError& e) {
    EXPECT_EQ(e.file(), "results/m/x.json");
    EXPECT_EQ(e.field(), "context.date");
  }
  try {
    DescribeRun(WithContext("\"date\": \"yesterday\""), "results/m/y.json");
    FAIL() << "no error";
  } catch (const results::ResultsError& e) {
    EXPECT_NE(std::string(e.what()).find("yesterday"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("ISO 8601"), std::string::npos);
  }
}

TEST(RunsInOrder, DateThenCommitThenFile) {
  HistoryRun a, b;
  a.date_utc_s = 10;
  b.date_utc_s = 20;
  a.commit = "z";
  b.commit = "a";
  EXPECT_TRUE(RunsInOrder(a, b));
  EXPECT_FALSE(RunsInOrder(b, a));
  b.date_utc_s = 10;
  EXPECT_TRUE(RunsInOrder(b, a));  // same date: by commit
  b.commit = "z";
  a.file = "1.json";
  b.file = "2.json";
  EXPECT_TRUE(RunsInOrder(a, b));  // same commit: by file
}

}  // namespace
}  // namespace herdbench::history
