// Results files that used to crash, pass the gate wrongly or take quadratic
// time (issue 12): deep nesting, empty or duplicated benchmarks, control
// characters in names, 50 000 entries.
#include <gtest/gtest.h>

#include <filesystem>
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

// ---- Missing data fails the gate (issue "Hardening, second round", 12) ----

std::vector<std::string> Suite(int n, const std::string& counters) {
  std::vector<std::string> entries;
  for (int i = 0; i < n; ++i) {
    entries.push_back(Repetition("f/" + std::to_string(i), 0, 1, counters));
  }
  return entries;
}

constexpr char kGated[] =
    "\"success\": 1, \"final_error_max\": 0.5, \"k_mean\": 3";

compare::ComparisonResult CompareTexts(const std::string& base,
                                       const std::string& cur,
                                       bool allow_missing = false) {
  compare::CompareOptions options;
  options.allow_missing = allow_missing;
  return compare::CompareBenchmarkResults(Parse(base, "base.json"),
                                          Parse(cur, "current.json"), options);
}

TEST(CompareHardening, AlmostEveryBenchmarkMissingFailsTheGate) {
  const std::vector<std::string> all = Suite(374, kGated);
  const std::string base = ResultsFile(all);
  const std::string one = ResultsFile({all.front()});
  const auto result = CompareTexts(base, one);
  EXPECT_EQ(result.removed.size(), 373u);
  EXPECT_TRUE(result.failed()) << compare::VerdictLine(result);
  EXPECT_EQ(result.Regressions(compare::Gate::kMissing), 1);
  const std::string markdown = compare::RenderComparisonMarkdown(result, {});
  EXPECT_NE(markdown.find("373 of the baseline's 374 benchmarks are missing"),
            std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("--allow-missing"), std::string::npos);
  // Accepted on request, with a warning.
  const auto allowed = CompareTexts(base, one, true);
  EXPECT_FALSE(allowed.failed());
  EXPECT_GE(allowed.Count(compare::Verdict::kWarning), 1);
}

TEST(CompareHardening, AFewMissingBenchmarksWithinTheShareStillPass) {
  const std::vector<std::string> all = Suite(100, kGated);
  std::vector<std::string> most(all.begin(), all.end() - 5);  // 5 % missing
  const auto result = CompareTexts(ResultsFile(all), ResultsFile(most));
  EXPECT_EQ(result.removed.size(), 5u);
  EXPECT_FALSE(result.failed()) << compare::VerdictLine(result);
  most.pop_back();  // 6 %
  EXPECT_TRUE(CompareTexts(ResultsFile(all), ResultsFile(most)).failed());
}

TEST(CompareHardening, NullsWhereTheBaselineHasNumbersFailTheGate) {
  const std::string base = ResultsFile(Suite(10, kGated));
  const std::string nulls = ResultsFile(
      Suite(10, "\"success\": null, \"final_error_max\": null, \"k_mean\": 3"));
  const auto result = CompareTexts(base, nulls);
  EXPECT_TRUE(result.failed()) << compare::VerdictLine(result);
  EXPECT_EQ(result.Regressions(compare::Gate::kMissing), 20);
  const auto allowed = CompareTexts(base, nulls, true);
  EXPECT_FALSE(allowed.failed()) << compare::VerdictLine(allowed);
  // NaN written as a bare token is the same missing value.
  const std::string nans = ResultsFile(
      Suite(10, "\"success\": NaN, \"final_error_max\": 0.5, \"k_mean\": 3"));
  EXPECT_TRUE(CompareTexts(base, nans).failed());
  // A gated counter dropped from the entries is missing too.
  const std::string dropped =
      ResultsFile(Suite(10, "\"final_error_max\": 0.5, \"k_mean\": 3"));
  EXPECT_TRUE(CompareTexts(base, dropped).failed());
  EXPECT_FALSE(CompareTexts(base, dropped, true).failed());
}

TEST(CompareHardening, NaNInTheBaselineIsNoVerdictNotAFailure) {
  const std::string base =
      ResultsFile(Suite(3, "\"success\": null, \"k_mean\": 3"));
  const std::string cur =
      ResultsFile(Suite(3, "\"success\": 1, \"k_mean\": 3"));
  const auto result = CompareTexts(base, cur);
  EXPECT_FALSE(result.failed()) << compare::VerdictLine(result);
  EXPECT_EQ(result.Count(compare::Verdict::kNotAvailable), 3);
}

TEST(CompareHardening, MemoryStaysBelowOneKilobytePerEntryRead) {
  // 100 000 entries a file: the reader used to hold a document of the
  // whole file and a rewritten copy of its text (about 1.75 KB per entry
  // read in all, 350 MB here), then the typed entries with a node per
  // counter and a row per unchanged metric (1.04 KB per entry read); it
  // now keeps flat counters and counts the unchanged rows.
  const std::string dir = testing::MakeTempDir("compare-memory");
  const std::string file = dir + "/results.json";
  {
    std::ofstream out(file);
    out << "{\"context\": {\"suite_mode\": \"quick\"}, \"benchmarks\": [\n";
    for (int i = 0; i < 100000; ++i) {
      out << (i ? ",\n" : "") << Repetition("f/" + std::to_string(i), 0, 1,
                                             "\"k_mean\": 3, \"success\": 1");
    }
    out << "\n]}\n";
  }
  const auto r = testing::RunCommandBounded(testing::CliPath(), {"compare", file, file}, 600, 4096);
  EXPECT_TRUE(r.finished) << "timed out " << r.timed_out << ", too big " << r.too_big;
  EXPECT_EQ(r.exit_code, 0) << r.output.substr(0, 2000);
#if defined(__SANITIZE_ADDRESS__)
  constexpr long kPerEntryBytes = 4096;  // ASan's redzones and quarantine
#else
  constexpr long kPerEntryBytes = 1024;
#endif
  const long entries_read = 2 * 100000;
  // The whole peak, the program's own few MB included.
  EXPECT_LT(r.peak_rss_kb, (entries_read * kPerEntryBytes) / 1024)
      << "peak RSS " << r.peak_rss_kb << " KB for " << entries_read << " entries";
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace herdbench
