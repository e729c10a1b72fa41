// The replay benchmarks' label: the library version and the returned
// ||h||_2 of every unconverged sample, read back by the report.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/results/replay_label.h"

namespace herdbench::results {
namespace {

TEST(ReplayLabel, UnconvergedSamplesRoundTripWithThreeDigits) {
  const std::vector<double> h = {1.234e-4, 0.5, std::nan(""), 2e-12, 0.01234};
  const std::string label = FormatReplayLabel("Ceres 2.1.0 | eigen", h, 1e-3);
  EXPECT_EQ(label, "Ceres 2.1.0 | eigen | unconverged 1:0.5 2:nan 4:0.0123");
  std::vector<std::pair<int, double>> back;
  ASSERT_TRUE(ParseReplayUnconverged(label, &back)) << label;
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].first, 1);
  EXPECT_DOUBLE_EQ(back[0].second, 0.5);
  EXPECT_EQ(back[1].first, 2);
  EXPECT_TRUE(std::isnan(back[1].second));
  EXPECT_DOUBLE_EQ(back[2].second, 0.0123);
  // Everything converged: an empty list, which is not "unknown".
  EXPECT_TRUE(ParseReplayUnconverged(FormatReplayLabel("lm", {1e-4}, 1e-3),
                                     &back));
  EXPECT_TRUE(back.empty());
}

TEST(ReplayLabel, LabelsWithoutTheListOrGarbledOnesReadAsUnknown) {
  std::vector<std::pair<int, double>> back = {{1, 1.0}};
  EXPECT_FALSE(ParseReplayUnconverged("KINSOL 6.4.1", &back));
  EXPECT_TRUE(back.empty());
  for (const char* bad :
       {"lm | unconverged 1:1e-3 x", "lm | unconverged 1:1e-3x",
        "lm | unconverged 1-0.5", "lm | unconverged -1:0.5",
        "lm | unconverged :0.5"}) {
    EXPECT_FALSE(ParseReplayUnconverged(bad, &back)) << bad;
    EXPECT_TRUE(back.empty());
  }
}

}  // namespace
}  // namespace herdbench::results
