// The progress lines of the long commands: the stamp's durations and ETA,
// and `herdbench testset` showing its generation step by step.
#include "apps/progress_line.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace herdbench::cli {
namespace {

TEST(FormatDuration, SecondsMinutesHours) {
  EXPECT_EQ(FormatDuration(0), "0s");
  EXPECT_EQ(FormatDuration(44.6), "45s");
  EXPECT_EQ(FormatDuration(310), "5m10s");
  EXPECT_EQ(FormatDuration(7500), "2h05m");
  EXPECT_EQ(FormatDuration(-1), "--");
  EXPECT_EQ(FormatDuration(1.0 / 0.0), "--");
}

TEST(ProgressStamp, EtaExtrapolatesTheShareDone) {
  // A quarter done in 30 s: 90 s to go.
  EXPECT_EQ(ProgressStamp(3, 12, 30, 0.25), "[   3/12     30s, ETA 1m30s]");
  EXPECT_EQ(ProgressStamp(12, 12, 120, 1.0), "[  12/12    120s, ETA 0s]");
  // Nothing to extrapolate from yet.
  EXPECT_EQ(ProgressStamp(0, 12, 5, 0), "[   0/12      5s, ETA --]");
  EXPECT_EQ(ProgressStamp(1, 12, 0.2, 0.5), "[   1/12      0s, ETA --]");
  // No total: the count alone.
  EXPECT_EQ(ProgressStamp(7, 0, 3, 0), "[   7      3s]");
}

TEST(ProgressLines, TestSetGenerationReportsEachCombination) {
  const testing::CommandResult r =
      testing::RunCommand(testing::CliPath(), {"testset", "list"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("[   1/27 "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[  27/27 "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("generated m:10,n:20 mixed"), std::string::npos)
      << r.err;
  // The listing itself stays on stdout, free of progress.
  EXPECT_EQ(r.out.find("ETA"), std::string::npos);
}

}  // namespace
}  // namespace herdbench::cli
