// The site's data file: one script statement whose JSON follows the layout
// of bench/history/history_data.h.
#include "bench/history/history_data.h"

#include <gtest/gtest.h>

#include <limits>

#include <nlohmann/json.hpp>

namespace herdbench::history {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

MachineHistory TwoRuns() {
  MachineHistory m;
  m.machine = "m<1>";
  HistoryRun a, b;
  a.file = "a.json";
  a.commit = "c1";
  a.date = "2026-01-01T00:00:00Z";
  a.kind = "quick";
  b = a;
  b.file = "b.json";
  b.commit = "c2";
  b.kind = "full";
  m.runs = {a, b};
  PairVerdicts pair;
  pair.comparable = false;
  pair.reasons = {"context \"suite_mode\" differs"};
  m.pairs = {pair};
  BenchmarkHistory bench;
  bench.name = "replay/s/lm";
  bench.status = {"ok", "ok"};
  bench.steps = {StepVerdict{}, StepVerdict{Step::kNotComparable, "why"}};
  CounterSeries it;
  it.values = {4.0, 1.0 / 3.0};
  it.steps = {StepVerdict{}, StepVerdict{Step::kRegression, "higher"}};
  CounterSeries tau;
  tau.values = {kNaN, 2e-4};
  tau.steps = {StepVerdict{}, StepVerdict{}};
  CounterSeries time;
  time.values = {0.5, 0.25};
  time.steps = {StepVerdict{}, StepVerdict{Step::kUnchanged, ""}};
  bench.counters = {
      {"tau_mean", tau}, {"solver_iterations", it}, {"real_time", time}};
  m.benchmarks = {bench};
  return m;
}

nlohmann::json Parse(const std::string& script) {
  const std::string prefix = "window.HERDBENCH_HISTORY = ";
  EXPECT_EQ(script.compare(0, prefix.size(), prefix), 0);
  EXPECT_EQ(script.substr(script.size() - 2), ";\n");
  return nlohmann::json::parse(
      script.substr(prefix.size(), script.size() - prefix.size() - 2));
}

TEST(HistoryData, Layout) {
  const nlohmann::json data = Parse(HistoryDataScript({TwoRuns()}));
  EXPECT_EQ(data["format"], "herdbench-history");
  const nlohmann::json& m = data["machines"][0];
  EXPECT_EQ(m["machine"], "m<1>");
  EXPECT_EQ(m["runs"][1]["commit"], "c2");
  EXPECT_EQ(m["runs"][0]["kind"], "quick");
  EXPECT_EQ(m["pairs"][0]["comparable"], false);
  // The wall time first, then the gated counters, then the rest.
  ASSERT_EQ(m["counters"].size(), 3u);
  EXPECT_EQ(m["counters"][0]["name"], "real_time");
  EXPECT_EQ(m["counters"][0]["unit"], "s");
  EXPECT_EQ(m["counters"][1]["name"], "solver_iterations");
  EXPECT_EQ(m["counters"][1]["unit"], "iterations");
  EXPECT_EQ(m["counters"][1]["gate"], "higher-is-worse");
  EXPECT_EQ(m["counters"][2]["name"], "tau_mean");
  EXPECT_EQ(m["counters"][2]["gate"], "not-gated");
  const nlohmann::json& b = m["benchmarks"][0];
  EXPECT_EQ(b["steps"], "-X");
  EXPECT_EQ(b["notes"]["1"], "why");
  ASSERT_EQ(b["series"].size(), 3u);
  EXPECT_EQ(b["series"][1]["c"], 1);
  EXPECT_EQ(b["series"][1]["s"], "-R");
  EXPECT_EQ(b["series"][1]["n"]["1"], "higher");
  EXPECT_EQ(b["series"][1]["v"][1], 0.3333333333);  // 10 digits
  EXPECT_TRUE(b["series"][2]["v"][0].is_null());    // NaN
  EXPECT_FALSE(b["series"][2].contains("n"));
  EXPECT_EQ(b["series"][0]["s"], "-U");
}

TEST(HistoryData, NoMarkupCharactersInTheText) {
  const std::string script = HistoryDataScript({TwoRuns()});
  EXPECT_EQ(script.find('<'), std::string::npos);
  EXPECT_NE(script.find("\\u003c"), std::string::npos);
}

TEST(HistoryData, TheSameHistoryGivesTheSameText) {
  EXPECT_EQ(HistoryDataScript({TwoRuns()}), HistoryDataScript({TwoRuns()}));
}

}  // namespace
}  // namespace herdbench::history
