// Adding instruction entries to Google Benchmark JSON by text insertion:
// the rest of the file stays byte for byte as written, NaN tokens and all.
#include "bench/gate/instruction_results.h"

#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

namespace herdbench::gate {
namespace {

// Shaped like Google Benchmark 1.7.1's output, with the awkward parts: an
// empty array in the context, bare NaN / Infinity values, and strings
// holding brackets, braces, escaped quotes and the word NaN.
const char kSuite[] = R"({
  "context": {
    "date": "2026-01-01T00:00:00+00:00",
    "caches": [
    ],
    "load_avg": [0.5,0.25,0.125],
    "odd": "a \"quoted\" } ] { [ NaN"
  },
  "benchmarks": [
    {
      "name": "replay/x/lm/manual_time_cv",
      "run_type": "aggregate",
      "iterations": 5,
      "real_time": NaN,
      "cpu_time": Infinity,
      "fails": -Infinity,
      "label": "]}"
    }
  ]
}
)";

// The fixture's non-finite values, made JSON (each follows ": ", which no
// string of the fixture contains before NaN / Infinity).
nlohmann::ordered_json ParseLeniently(std::string text) {
  for (const std::string token : {"-Infinity", "Infinity", "NaN"}) {
    for (auto at = text.find(": " + token); at != std::string::npos;
         at = text.find(": " + token, at)) {
      text.replace(at + 2, token.size(), "null");
    }
  }
  return nlohmann::ordered_json::parse(text);
}

TEST(InstructionResults, EntryHasGoogleBenchmarksShape) {
  const auto entry =
      nlohmann::ordered_json::parse(FormatInstructionEntry({"lm", 123, 20}));
  std::vector<std::string> keys;
  for (const auto& item : entry.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{
                      "name", "run_name", "run_type", "repetitions",
                      "repetition_index", "threads", "iterations", "real_time",
                      "cpu_time", "time_unit", "instructions", "solves"}));
  EXPECT_EQ(entry["name"], "instructions/lm");
  EXPECT_EQ(entry["run_name"], "instructions/lm");
  EXPECT_EQ(entry["run_type"], "iteration");
  EXPECT_EQ(entry["instructions"], 123);
  EXPECT_EQ(entry["solves"], 20);
  EXPECT_EQ(entry["time_unit"], "ns");
}

TEST(InstructionResults, AppendOnlyInsertsText) {
  const std::string original = kSuite;
  const std::string merged = AppendInstructionResults(
      original, "suite.json", {{"instructions_tool", "valgrind-3.19.0"}},
      {{"lm", 2096157, 20}, {"ceres", 4680645, 20}});
  // Removing what was inserted gives the original back, byte for byte.
  std::string stripped = merged;
  const std::string ctx_added =
      ",\n    \"instructions_tool\": \"valgrind-3.19.0\"";
  const auto ctx_at = stripped.find(ctx_added);
  ASSERT_NE(ctx_at, std::string::npos) << merged;
  stripped.erase(ctx_at, ctx_added.size());
  const std::string entries =
      ",\n" + FormatInstructionEntry({"lm", 2096157, 20}) + ",\n" +
      FormatInstructionEntry({"ceres", 4680645, 20});
  const auto bench_at = stripped.find(entries);
  ASSERT_NE(bench_at, std::string::npos) << merged;
  stripped.erase(bench_at, entries.size());
  EXPECT_EQ(stripped, original);

  EXPECT_EQ(CheckResultsShape(merged, "merged"), 3);
  const auto j = ParseLeniently(merged);
  EXPECT_EQ(j["context"]["instructions_tool"], "valgrind-3.19.0");
  EXPECT_EQ(j["context"]["odd"], "a \"quoted\" } ] { [ NaN");
  EXPECT_EQ(j["benchmarks"][1]["name"], "instructions/lm");
  EXPECT_EQ(j["benchmarks"][2]["instructions"], 4680645);
}

TEST(InstructionResults, AppendsToEmptyContainers) {
  const std::string empty =
      "{\n  \"context\": {\n  },\n  \"benchmarks\": [\n  ]\n}\n";
  const std::string merged = AppendInstructionResults(
      empty, "e", {{"a", "1"}, {"b", "2"}}, {{"lm", 7, 20}});
  EXPECT_EQ(CheckResultsShape(merged, "merged"), 1);
  const auto j = nlohmann::ordered_json::parse(merged);
  EXPECT_EQ(j["context"].size(), 2u);
  EXPECT_EQ(j["context"]["b"], "2");
  EXPECT_EQ(j["benchmarks"][0]["instructions"], 7);
  EXPECT_EQ(MakeInstructionResults({{"a", "1"}, {"b", "2"}}, {{"lm", 7, 20}}),
            merged);
}

TEST(InstructionResults, NothingToAddLeavesTheTextAlone) {
  EXPECT_EQ(AppendInstructionResults(kSuite, "s", {}, {}), kSuite);
}

TEST(InstructionResults, RejectsFilesOfAnotherShape) {
  for (const std::string& text :
       {std::string("[]"), std::string("{\"benchmarks\": []}"),
        std::string("{\"context\": {}}"),
        std::string("{\"context\": [], \"benchmarks\": []}"),
        std::string("{\"context\": {}, \"benchmarks\": [")}) {
    EXPECT_THROW(AppendInstructionResults(text, "x.json", {}, {}),
                 ResultsShapeError)
        << text;
  }
  EXPECT_THROW(AppendInstructionResults(kSuite, "x.json", {{"date", "d"}}, {}),
               ResultsShapeError);
}

TEST(InstructionResults, ShapeCheckAcceptsNanTokensOnly) {
  EXPECT_EQ(CheckResultsShape(kSuite, "s"), 1);
  EXPECT_THROW(
      CheckResultsShape("{\"context\": {}, \"benchmarks\": [NaNx]}", "s"),
      ResultsShapeError);
  EXPECT_THROW(
      CheckResultsShape("{\"context\": {}, \"benchmarks\": [{}]}", "s"),
      ResultsShapeError);
  EXPECT_THROW(CheckResultsShape("not json", "s"), ResultsShapeError);
}

TEST(InstructionResults, ReplaceContextStringChangesOnlyThatValue) {
  const std::string suite = kSuite;
  const std::string out =
      ReplaceContextString(suite, "suite.json", "date", "today");
  const std::string old_value = "\"2026-01-01T00:00:00+00:00\"";
  std::string expected = suite;
  expected.replace(expected.find(old_value), old_value.size(), "\"today\"");
  EXPECT_EQ(out, expected);
  EXPECT_THROW(ReplaceContextString(suite, "s", "absent", "x"),
               ResultsShapeError);
  EXPECT_THROW(ReplaceContextString(suite, "s", "load_avg", "x"),
               ResultsShapeError);
  try {
    ReplaceContextString("{\"context\": [", "s.json", "date", "x");
    ADD_FAILURE() << "no error";
  } catch (const ResultsShapeError& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.json: not a Google Benchmark results file: unbalanced "
              "brackets");
  }
}

}  // namespace
}  // namespace herdbench::gate
