// Replays the committed regression corpus (tests/fuzz/regressions/<target>/,
// every input a fuzzer or a tester ever found failing) through the fuzzed
// entry points, each under a hang guard, in the normal test suite.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/fuzz/fuzz_entries.h"
#include "tests/support/bounded_run.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;

using Entry = int (*)(const std::uint8_t*, std::size_t);

void Replay(const std::string& target, Entry entry) {
  const fs::path folder = testing::SourcePath("tests/fuzz/regressions/" + target);
  int replayed = 0;
  for (const auto& file : fs::directory_iterator(folder)) {
    if (!file.is_regular_file() || file.path().filename() == "README.md") continue;
    std::ifstream in(file.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto r = testing::RunBounded(
        [&] {
          return entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        },
        60, 2048);
    EXPECT_TRUE(r.finished) << file.path() << ": timed out " << r.timed_out << ", memory "
                            << r.too_big << ", exit " << r.exit_code;
    EXPECT_EQ(r.exit_code, 0) << file.path();
    ++replayed;
  }
  EXPECT_GT(replayed, 0) << "no inputs in " << folder;
}

TEST(FuzzRegressions, Scenario) {
  Replay("scenario", fuzz::FuzzScenario);
}
TEST(FuzzRegressions, Results) {
  Replay("results", fuzz::FuzzResults);
}
TEST(FuzzRegressions, Compare) {
  Replay("compare", fuzz::FuzzCompare);
}
TEST(FuzzRegressions, Merge) {
  Replay("merge", fuzz::FuzzMerge);
}

}  // namespace
}  // namespace herdbench
