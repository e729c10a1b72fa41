// The replay benchmarks' label: the library version and every sample's
// returned ||h||_2, read back by the report.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/results/replay_label.h"

namespace herdbench::results {
namespace {

TEST(ReplayLabel, ResidualsRoundTripWithThreeDigits) {
  const std::vector<double> h = {1.234e-4, 0.5, std::nan(""), 2e-12};
  const std::string label = FormatReplayLabel("Ceres 2.1.0 | eigen", h);
  std::vector<double> back;
  ASSERT_TRUE(ParseReplayResiduals(label, &back)) << label;
  ASSERT_EQ(back.size(), 4u);
  EXPECT_DOUBLE_EQ(back[0], 1.23e-4);
  EXPECT_DOUBLE_EQ(back[1], 0.5);
  EXPECT_TRUE(std::isnan(back[2]));
  EXPECT_DOUBLE_EQ(back[3], 2e-12);
  EXPECT_TRUE(ParseReplayResiduals(FormatReplayLabel("lm", {}), &back));
  EXPECT_TRUE(back.empty());
}

TEST(ReplayLabel, LabelsWithoutResidualsOrGarbledOnesReadAsNone) {
  std::vector<double> back = {1};
  EXPECT_FALSE(ParseReplayResiduals("KINSOL 6.4.1", &back));
  EXPECT_TRUE(back.empty());
  EXPECT_FALSE(ParseReplayResiduals("lm | residuals 1e-3 x 2", &back));
  EXPECT_FALSE(ParseReplayResiduals("lm | residuals 1e-3x", &back));
  EXPECT_TRUE(back.empty());
}

}  // namespace
}  // namespace herdbench::results
