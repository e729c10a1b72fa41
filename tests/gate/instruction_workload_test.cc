// The instruction workload natively: fixed size, balanced measurement
// window around every counted solve, identical results on every run.
#include "bench/gate/instruction_workload.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace herdbench::gate {
namespace {

class CountingWindow final : public MeasurementWindow {
 public:
  void Open() override {
    EXPECT_FALSE(open_) << "opened twice";
    open_ = true;
    ++opened;
  }
  void Close() override {
    EXPECT_TRUE(open_) << "closed while not open";
    open_ = false;
  }
  int opened = 0;
  bool is_open() const { return open_; }

 private:
  bool open_ = false;
};

TEST(InstructionWorkload, LmSolvesTwentyRecordedSamples) {
  CountingWindow window;
  const WorkloadSummary s = RunInstructionWorkload("lm", window);
  EXPECT_EQ(s.backend, "lm");
  EXPECT_EQ(s.solves, 20);  // 2000 samples, every 100th
  EXPECT_EQ(window.opened, 20);
  EXPECT_FALSE(window.is_open());
  EXPECT_GT(s.converged, 0);
  EXPECT_GE(s.iterations, s.solves);
  EXPECT_LE(s.iterations, 20L * 20);  // k_max 20 from the scenario
}

TEST(InstructionWorkload, RepeatsExactly) {
  MeasurementWindow none;
  const WorkloadSummary a = RunInstructionWorkload("lm-adaptive", none);
  const WorkloadSummary b = RunInstructionWorkload("lm-adaptive", none);
  EXPECT_EQ(WorkloadSummaryJson(a), WorkloadSummaryJson(b));
}

TEST(InstructionWorkload, RejectsUnknownBackends) {
  MeasurementWindow none;
  EXPECT_THROW(RunInstructionWorkload("no-such-solver", none),
               std::invalid_argument);
}

TEST(InstructionWorkload, SummaryRoundTripsThroughJson) {
  WorkloadSummary s;
  s.backend = "ceres";
  s.solves = 20;
  s.converged = 19;
  s.iterations = 96;
  s.residual_evaluations = 176;
  s.jacobian_evaluations = 80;
  s.herdbench_commit = "abc";
  s.compiler = "GNU 12.2.0";
  s.build_type = "Release";
  const std::string line = WorkloadSummaryJson(s);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(WorkloadSummaryJson(ParseWorkloadSummaryJson(line)), line);
  EXPECT_THROW(ParseWorkloadSummaryJson("{\"backend\": 1}"),
               std::runtime_error);
  EXPECT_THROW(ParseWorkloadSummaryJson("garbage"), std::runtime_error);
}

TEST(InstructionWorkload, DescriptionNamesScenarioAndStride) {
  const std::string d = InstructionWorkloadDescription();
  EXPECT_NE(d.find(kWorkloadScenario), std::string::npos);
  EXPECT_NE(d.find(std::to_string(kWorkloadStride)), std::string::npos);
  EXPECT_EQ(d.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace herdbench::gate
