// Results files that used to crash, pass the gate wrongly or take quadratic
// time (issue 12): deep nesting, empty or duplicated benchmarks, control
// characters in names, 50 000 entries.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "bench/compare/compare_markdown.h"
#include "bench/compare/compare_results.h"
#include "tests/compare/results_json.h"
#include "tests/support/bounded_run.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

using testing::Parse;
using testing::Repetition;
using testing::ResultsFile;

std::string ParseError(const std::string& text) {
  try {
    Parse(text);
  } catch (const results::ResultsError& e) {
    return e.what();
  }
  return "";
}

TEST(ResultsHardening, DeepNestingIsRefusedNotAStackOverflow) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const auto r = testing::RunBounded([&] { return ParseError(deep).empty() ? 1 : 0; }, 60, 2048);
  EXPECT_TRUE(r.finished) << "crashed or hung";
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(ParseError(deep).find("nested deeper than 64"), std::string::npos);
  const std::string inside =
      "{\"benchmarks\": [" + std::string(5000, '{') + std::string(5000, '}') + "]}";
  EXPECT_NE(ParseError(inside), "");
}

TEST(ResultsHardening, EmptyBenchmarksAreRefusedByTheReader) {
  EXPECT_NE(ParseError("{\"benchmarks\": []}").find("empty"), std::string::npos);
}

TEST(ResultsHardening, DuplicateRepetitionsAreRefused) {
  const std::string text =
      ResultsFile({Repetition("a", 0, 1, "\"k_mean\": 1"), Repetition("a", 0, 1, "\"k_mean\": 9")});
  const std::string message = ParseError(text);
  EXPECT_NE(message.find("benchmarks[1].name"), std::string::npos) << message;
  EXPECT_NE(message.find("benchmarks[0]"), std::string::npos) << message;
}

TEST(ResultsHardening, ControlCharactersInNamesAreRefused) {
  const std::string message =
      ParseError(ResultsFile({Repetition("a\\u001b[31m", 0, 1)}));
  EXPECT_NE(message.find("control characters"), std::string::npos) << message;
  EXPECT_EQ(message.find('\x1b'), std::string::npos);
  // In a message they are escaped, not refused.
  const auto r = Parse(ResultsFile({"{\"name\": \"a\", \"error_occurred\": true, "
                                    "\"error_message\": \"x\\u001by\"}"}));
  EXPECT_EQ(r.entries.at(0).error_message, "x\\x1By");
}

TEST(CompareHardening, FiftyThousandBenchmarksCompareInNearLinearTime) {
  std::vector<std::string> entries;
  for (int i = 0; i < 50000; ++i) {
    entries.push_back(Repetition("f/" + std::to_string(i), 0, 1, "\"k_mean\": 3"));
  }
  const std::string text = ResultsFile(entries);
  // Generous: the quadratic matching took minutes at this size.
  const auto r = testing::RunBounded(
      [&] {
        const auto base = Parse(text, "base.json");
        const auto cur = Parse(text, "current.json");
        const auto result = compare::CompareBenchmarkResults(base, cur, {});
        return result.matched == 50000 && !result.failed() ? 0 : 1;
      },
      120, 4096);
  EXPECT_TRUE(r.finished) << "timed out: " << r.timed_out;
  EXPECT_EQ(r.exit_code, 0);
}

}  // namespace
}  // namespace herdbench
