// The raw JSON scanner (bench/results/raw_json_scanner.h), and the analysis
// library used on its own: this binary links herdbench_analysis and
// GoogleTest only (tests/CMakeLists.txt), so reading and comparing results
// here proves the library needs no solver, simulation or suite.
#include "bench/results/raw_json_scanner.h"

#include <gtest/gtest.h>

#include <string>

#include "bench/compare/compare_markdown.h"
#include "bench/compare/compare_results.h"
#include "bench/results/benchmark_results.h"

namespace herdbench::results {
namespace {

// Google Benchmark's shape: a bare NaN token, a repeated key, escapes.
const std::string kText =
    "{\n"
    "  \"context\": {\"executable\": \"/a/b/herdbench-bench\", \"k\": 1},\n"
    "  \"benchmarks\": [\n"
    "    {\"name\": \"x/\\\"q\\\"\", \"v\": NaN, \"v\": [1, {\"a\": \"]\"}]},\n"
    "    {\"name\": \"y\", \"w\": -Infinity}\n"
    "  ]\n"
    "}\n";

TEST(RawJsonScanner, FindsTheSpansOfMembersAndElements) {
  const RawJsonScanner scan(kText);
  const JsonObjectSpan top = scan.Object(0);
  ASSERT_EQ(top.members.size(), 2u);
  EXPECT_EQ(top.members[0].key, "context");
  EXPECT_EQ(kText[top.close], '}');
  const JsonObjectSpan context = scan.Object(top.Find("context")->value.begin);
  const JsonMember* executable = context.Find("executable");
  ASSERT_NE(executable, nullptr);
  EXPECT_EQ(scan.Text(executable->value), "\"/a/b/herdbench-bench\"");

  const std::vector<JsonSpan> entries =
      scan.ArrayElements(top.Find("benchmarks")->value);
  ASSERT_EQ(entries.size(), 2u);
  const JsonObjectSpan first = scan.Object(entries[0].begin);
  ASSERT_EQ(first.members.size(), 3u);  // the repeated key is kept
  EXPECT_EQ(first.members[0].key, "name");
  EXPECT_EQ(scan.Text(first.members[0].value), "\"x/\\\"q\\\"\"");
  EXPECT_EQ(scan.Text(first.Find("v")->value), "NaN");  // the first "v"
  EXPECT_EQ(scan.Text(first.members[2].value), "[1, {\"a\": \"]\"}]");
  const JsonObjectSpan second = scan.Object(entries[1].begin);
  EXPECT_EQ(scan.Text(second.Find("w")->value), "-Infinity");
  EXPECT_EQ(first.Find("absent"), nullptr);
}

TEST(RawJsonScanner, InsertionPointFollowsTheLastElement) {
  const std::string text = "{\"a\": [1, 2 ]\n, \"b\": {  }}";
  const RawJsonScanner scan(text);
  const JsonObjectSpan top = scan.Object(0);
  bool empty = true;
  EXPECT_EQ(scan.InsertionPoint(top.Find("a")->value, empty),
            text.find("2") + 1);
  EXPECT_FALSE(empty);
  EXPECT_EQ(scan.InsertionPoint(top.Find("b")->value, empty),
            text.find("{  }") + 1);
  EXPECT_TRUE(empty);
  EXPECT_EQ(scan.ArrayElements(top.Find("a")->value).size(), 2u);
}

TEST(RawJsonScanner, BadShapesThrowWithTheProblem) {
  const auto problem = [](const std::string& text) -> std::string {
    try {
      const RawJsonScanner scan(text);
      const JsonObjectSpan top = scan.Object(0);
      for (const JsonMember& m : top.members) {
        if (text[m.value.begin] == '[') scan.ArrayElements(m.value);
      }
    } catch (const RawJsonError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(problem("[1]"), "expected a JSON object");
  EXPECT_EQ(problem("{\"a\": \"open"), "unterminated string");
  EXPECT_EQ(problem("{\"a\": [1, [2]"), "unbalanced brackets");
  EXPECT_EQ(problem("{\"a\" 1}"), "expected ':'");
  EXPECT_EQ(problem("{a: 1}"), "expected a key");
  EXPECT_EQ(problem("{\"a\": 1 \"b\": 2}"), "expected ',' or '}'");
  EXPECT_EQ(problem("{\"a\": }"), "value expected at offset 6");
  EXPECT_EQ(problem("{\"a\": [1 2]}"), "expected ',' or ']'");
  EXPECT_EQ(problem("{\"a\": "), "value expected at the end of the text");
  EXPECT_EQ(problem("{\"a\": 1}"), "");
}

// One repetition of one benchmark, with the given median time.
std::string ResultsFile(double real_time_ns) {
  return "{\"context\": {\"suite_mode\": \"quick\"}, \"benchmarks\": [{"
         "\"name\": \"replay/s/lm/warm-start\", \"run_name\": "
         "\"replay/s/lm/warm-start\", \"run_type\": \"iteration\", "
         "\"repetitions\": 1, \"repetition_index\": 0, \"threads\": 1, "
         "\"iterations\": 1, \"real_time\": " +
         std::to_string(real_time_ns) +
         ", \"cpu_time\": 1, \"time_unit\": \"ns\", "
         "\"solver_iterations\": 3}]}";
}

TEST(AnalysisLibrary, ReadsAndComparesResultsWithoutTheSuite) {
  const BenchmarkResults baseline =
      ParseBenchmarkResults(ResultsFile(100), "baseline");
  const BenchmarkResults current =
      ParseBenchmarkResults(ResultsFile(100), "current");
  ASSERT_EQ(baseline.entries.size(), 1u);
  EXPECT_EQ(baseline.Context("suite_mode"), "quick");
  const compare::ComparisonResult result =
      compare::CompareBenchmarkResults(baseline, current, {});
  EXPECT_EQ(result.matched, 1);
  EXPECT_FALSE(result.failed());
  EXPECT_FALSE(compare::RenderComparisonMarkdown(result, {}).empty());
}

}  // namespace
}  // namespace herdbench::results
