// `herdbench simulate` and `montecarlo` with the root-tracking settings: every
// predictor and step limit runs and reports the tracking metrics; bad
// settings exit 2 naming the field, before anything is written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/bounded_run.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

namespace fs = std::filesystem;
using testing::BoundedResult;

BoundedResult Herdbench(const std::vector<std::string>& args) {
  return testing::RunCommandBounded(testing::CliPath(), args, 120, 2048, {});
}

bool Has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str());
}

class TrackingCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::MakeTempDir(
        std::string("tracking-") +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::string dir_;
};

TEST_F(TrackingCli, EveryPredictorAndStepLimitRunsWithTheTrackingMetrics) {
  for (const char* predictor : {"previous", "linear", "quadratic", "tangent"}) {
    for (const char* limit : {"none", "reachable-box", "penalty"}) {
      SCOPED_TRACE(std::string(predictor) + " " + limit);
      const std::string out = dir_ + "/" + predictor + "-" + limit;
      const BoundedResult r = Herdbench(
          {"simulate", "paper/table1-inverse", "--solver", "lm-adaptive", "--set",
           std::string("controller.predictor=") + predictor, "--set",
           std::string("controller.step_limit=") + limit, "--set", "duration=2",
           "--out", out});
      ASSERT_EQ(r.exit_code, 0) << r.output;
      const nlohmann::json j = ReadJson(out + "/summary.json");
      EXPECT_EQ(j["predictor"], predictor);
      EXPECT_EQ(j["step_limit"], limit);
      EXPECT_TRUE(j["root_jump_p95_m"].is_number());
      EXPECT_TRUE(j["saturated_share"].is_number());
      EXPECT_TRUE(j["branch_switches"].is_number());
      if (std::string(limit) == "reachable-box") {
        // Every root within one sample's reach per coordinate (0.4 m/s *
        // 10 ms), so within sqrt(2) of it per herder; the percentile is a
        // histogram bin edge, up to 0.1 % above the value.
        EXPECT_LE(j["root_jump_p95_m"].get<double>(), 0.004 * std::sqrt(2.0) * 1.001);
        EXPECT_EQ(j["branch_switches"], 0);
      }
    }
  }
}

TEST_F(TrackingCli, BadSettingsExitTwoNamingTheField) {
  const struct {
    std::vector<std::string> args;
    std::vector<std::string> needles;
  } cases[] = {
      {{"--set", "controller.predictor=cubic"}, {"controller.predictor", "nearest"}},
      {{"--set", "controller.step_limit=tight"}, {"controller.step_limit", "reachable-box"}},
      {{"--set", "controller.step_limit_factor=-1"}, {"controller.step_limit_factor", "-1"}},
      {{"--set", "controller.penalty_weight=-1"}, {"controller.penalty_weight", "> 0"}},
      {{"--set", "controller.multistart_starts=1"}, {"controller.multistart_starts"}},
      {{"--solver", "eigen-hybrid", "--set", "controller.step_limit=reachable-box"},
       {"controller.step_limit", "takes bounds", "'eigen-hybrid' does not"}},
      // eigen-hybrid is always built in (a minimal build has no kinsol).
      {{"--solver", "eigen-hybrid", "--set", "controller.step_limit=penalty"},
       {"controller.step_limit", "least-squares", "overdetermined"}},
  };
  for (const auto& c : cases) {
    const std::string out = dir_ + "/bad";
    std::vector<std::string> args = {"simulate", "paper/table1-inverse"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    args.insert(args.end(), {"--out", out});
    const BoundedResult r = Herdbench(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const std::string& needle : c.needles) {
      EXPECT_TRUE(Has(r.output, needle)) << needle << " in: " << r.output;
    }
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST_F(TrackingCli, MonteCarloRecordsTheStepLimitInItsSettings) {
  const std::string out = dir_ + "/mc";
  const BoundedResult r = Herdbench(
      {"montecarlo", "tracking/table1-exponential", "--runs", "2", "--seed", "1",
       "--set", "duration=1", "--jobs", "1", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = ReadJson(out + "/montecarlo.json");
  EXPECT_EQ(j["settings"]["step_limit"], "penalty");
  EXPECT_EQ(j["settings"]["penalty_weight"], 0.003);
  EXPECT_EQ(j["settings"]["solver"], "lm");
}

}  // namespace
}  // namespace herdbench
