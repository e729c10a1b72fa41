// Bad input that used to hang, crash or grow without bound (issue 12): the
// scenario reader, the metrics, the simulator's non-finite guard and the
// adaptive integrator's step budget. Work that used to loop runs under a
// generous hang and memory guard (tests/support/bounded_run.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <herdbench/control/explicit_controller.h>
#include <herdbench/models/static_reference.h>
#include <herdbench/sim/closed_loop/closed_loop_simulator.h>
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/closed_loop/run_metrics.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/sim/text/text_safety.h>
#include <herdbench/solvers/solver_registry.h>
#include "tests/support/bounded_run.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

std::string TableOnePath() { return testing::SourcePath("scenarios/paper/table1-inverse.yaml"); }

/// The message of the ScenarioError `parse` throws ("" when none).
template <typename Parse>
std::string ErrorOf(Parse parse) {
  try {
    parse();
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

std::string LoadError(const std::vector<ScenarioOverride>& overrides) {
  return ErrorOf([&] { LoadScenario(TableOnePath(), overrides); });
}

// Exit 0 when the text is refused with a ScenarioError, 1 when accepted.
int RefusedInChild(const std::string& text, const std::vector<ScenarioOverride>& overrides) {
  try {
    ParseScenario(text, "c.yaml", overrides);
  } catch (const ScenarioError&) {
    return 0;
  }
  return 1;
}

TEST(ScenarioHardening, StrayCommaDoesNotMakeTheParserLoop) {
  for (const std::string text : {",", ", a", "--- ,", "\n\n  ,\n", ",,,,", "a: 1\n--- ,"}) {
    const auto r = testing::RunBounded([&] { return RefusedInChild(text, {}); }, 60, 1024);
    EXPECT_TRUE(r.finished) << "'" << text << "' timed out: " << r.timed_out
                            << ", memory: " << r.too_big;
    EXPECT_EQ(r.exit_code, 0) << text;
  }
  const std::string message = ErrorOf([] { ParseScenario(",", "c.yaml"); });
  EXPECT_NE(message.find("c.yaml"), std::string::npos) << message;
  EXPECT_NE(message.find("line 1"), std::string::npos) << message;
}

TEST(ScenarioHardening, StrayCommaInASetValueDoesNotLoop) {
  const auto r = testing::RunBounded(
      [&] {
        try {
          LoadScenario(TableOnePath(), {{"T", ","}});
        } catch (const ScenarioError&) {
          return 0;
        }
        return 1;
      },
      60, 1024);
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.exit_code, 0);
}

TEST(ScenarioHardening, SeveralDocumentsAreStillRefused) {
  const std::string message = ErrorOf([] { ParseScenario("a: 1\n---\nb: 2\n", "two.yaml"); });
  EXPECT_NE(message.find("more than one YAML document"), std::string::npos) << message;
}

TEST(ScenarioHardening, TaggedTextIsNotANumber) {
  const std::string message = LoadError({{"T", "!!str 0.01"}});
  EXPECT_NE(message.find("field 'T'"), std::string::npos) << message;
  // !!float says what a plain number says.
  EXPECT_EQ(LoadError({{"T", "!!float 0.01"}}), "");
}

TEST(ScenarioHardening, TextFieldsMustBeValidUtf8WithoutControlCharacters) {
  const std::string bad_utf8 = LoadError({{"name", "bad\xff"}});
  EXPECT_NE(bad_utf8.find("field 'name'"), std::string::npos) << bad_utf8;
  EXPECT_NE(bad_utf8.find("UTF-8"), std::string::npos) << bad_utf8;
  EXPECT_EQ(bad_utf8.find('\xff'), std::string::npos) << "the byte is escaped";
  const std::string escape = LoadError({{"description", "\"a\\e[31mred\""}});
  EXPECT_NE(escape.find("field 'description'"), std::string::npos) << escape;
  EXPECT_EQ(escape.find('\x1b'), std::string::npos);
  EXPECT_EQ(LoadError({{"name", "caf\xc3\xa9"}}), "");  // valid UTF-8 is fine
}

TEST(ScenarioHardening, RunsThatCannotFitAreRefused) {
  const std::string samples = LoadError({{"T", "1e-6"}, {"duration", "2000"}});
  EXPECT_NE(samples.find("field 'duration'"), std::string::npos) << samples;
  EXPECT_NE(samples.find("samples"), std::string::npos) << samples;
  const std::string duration = LoadError({{"T", "1e299"}, {"duration", "1e300"}});
  EXPECT_NE(duration.find("field 'duration'"), std::string::npos) << duration;

  std::string herders = "[";
  for (int i = 0; i < 2000; ++i) herders += (i ? ", [" : "[") + std::to_string(10 + i) + ", 40]";
  herders += "]";
  const std::string wide = LoadError({{"herders", herders}});
  EXPECT_NE(wide.find("field 'herders'"), std::string::npos) << wide.substr(0, 300);
  EXPECT_NE(wide.find("at most 256"), std::string::npos) << wide.substr(0, 300);
}

TEST(ScenarioHardening, AdaptiveToleranceBelowDoublePrecisionIsRefused) {
  const std::string message = LoadError({{"controller.design", "explicit"},
                                         {"controller.integrator", "adaptive"},
                                         {"controller.abs_tol", "1e-30"},
                                         {"controller.rel_tol", "1e-30"}});
  EXPECT_NE(message.find("controller.rel_tol"), std::string::npos) << message;
}

TEST(ScenarioHardening, MessagesQuoteOnlyAnExcerpt) {
  const std::string huge(60000, 'x');
  const std::string from_set = LoadError({{"controller.design", huge}});
  EXPECT_NE(from_set.find("controller.design"), std::string::npos);
  EXPECT_LT(from_set.size(), 1000u);
  const std::string file_text = std::string(3 << 20, ' ') + "x";
  const std::string from_file = ErrorOf([&] { ParseScenario(file_text, "big.yaml"); });
  EXPECT_NE(from_file.find("big.yaml"), std::string::npos);
  EXPECT_LT(from_file.size(), 1000u);
  const std::string key = LoadError({{"solver." + std::string(5000, 'k'), "1"}});
  EXPECT_LT(key.size(), 1500u);
}

TEST(TextSafety, ExcerptEscapesAndCuts) {
  EXPECT_EQ(Excerpt("plain"), "plain");
  EXPECT_EQ(Excerpt("a\x1b[1m\n"), "a\\x1B[1m\\n");
  EXPECT_EQ(Excerpt("bad\xff"), "bad\\xFF");
  const std::string cut = Excerpt(std::string(1000, 'y'), 60);
  EXPECT_LT(cut.size(), 80u);
  EXPECT_NE(cut.find("(1000 bytes)"), std::string::npos);
  EXPECT_TRUE(IsValidUtf8("caf\xc3\xa9"));
  EXPECT_FALSE(IsValidUtf8("\xc0\xaf"));  // overlong
  EXPECT_FALSE(IsValidUtf8("\xed\xa0\x80"));  // surrogate
  EXPECT_TRUE(HasUnsafeCharacters("\xc2\x9b"));  // C1 CSI
}

// ---- Metrics ----------------------------------------------------------------

Trajectory OneSample(double T) {
  Trajectory tr;
  tr.num_evaders = 1;
  tr.num_herders = 1;
  tr.sample_time = T;
  tr.steps = 1;
  tr.t = {0.0, T};
  tr.evaders = Eigen::MatrixXd::Zero(2, 2);
  tr.herders = Eigen::MatrixXd::Ones(2, 2);
  tr.reference = Eigen::MatrixXd::Zero(2, 2);
  tr.command = Eigen::MatrixXd::Zero(2, 1);
  tr.reports.resize(1);
  return tr;
}

TEST(MetricsHardening, ErrorAtGrowsWithSamplesNotWithDuration) {
  const RunMetrics m = ComputeRunMetrics(OneSample(1e6), 0.05);
  EXPECT_LE(m.error_at.size(), 2u);  // two columns
  EXPECT_EQ(m.error_at.count(5), 1u);
}

TEST(MetricsHardening, ErrorAtKeepsEveryFiveSecondsOfAnOrdinaryRun) {
  Trajectory tr;
  tr.num_evaders = 1;
  tr.num_herders = 1;
  tr.sample_time = 0.03;
  tr.steps = 700;  // 21 s
  tr.t.resize(701);
  for (int k = 0; k <= 700; ++k) tr.t[k] = k * 0.03;
  tr.evaders = Eigen::MatrixXd::Zero(2, 701);
  for (int k = 0; k <= 700; ++k) tr.evaders(0, k) = k;
  tr.herders = Eigen::MatrixXd::Ones(2, 701);
  tr.reference = Eigen::MatrixXd::Zero(2, 701);
  tr.command = Eigen::MatrixXd::Zero(2, 700);
  tr.reports.resize(700);
  const RunMetrics m = ComputeRunMetrics(tr, 0.05);
  ASSERT_EQ(m.error_at.size(), 4u);
  EXPECT_DOUBLE_EQ(m.error_at.at(5), 167);   // lround(5 / 0.03)
  EXPECT_DOUBLE_EQ(m.error_at.at(10), 333);
  EXPECT_DOUBLE_EQ(m.error_at.at(20), 667);
}

TEST(MetricsHardening, NaNStateIsNeitherSettledNorSuccessful) {
  Trajectory tr = OneSample(0.01);
  tr.evaders(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(tr.ErrorMax(1)));
  const RunMetrics m = ComputeRunMetrics(tr, 0.05);
  EXPECT_FALSE(m.success);
  EXPECT_FALSE(m.settling_time_s.has_value());
}

// ---- Non-finite states ------------------------------------------------------

/// A controller that commands NaN from sample 3 on.
class NaNController : public Controller {
 public:
  ControllerDesign design() const override {
    return ControllerDesign::kExplicit;
  }
  double sample_time() const override { return 0.01; }
  SolveReport Compute(const Eigen::VectorXd&, const Eigen::VectorXd&, double,
                      Eigen::Ref<Eigen::VectorXd> velocity) override {
    velocity.setConstant(calls_++ >= 3 ? std::numeric_limits<double>::quiet_NaN() : 0.1);
    SolveReport r;
    r.status = SolveStatus::kConverged;
    return r;
  }

 private:
  int calls_ = 0;
};

TEST(SimulatorHardening, NonFiniteStateEndsTheRun) {
  NaNController controller;
  const Herd plant({EvaderParameters{}});
  const StaticReference reference(std::vector<double>{0.0, 0.0});
  Eigen::VectorXd x0(2), u0(2);
  x0 << 1.0, 0.0;
  u0 << 3.0, 0.0;
  SimulationSettings settings;
  settings.steps = 100;
  const Trajectory tr = SimulateClosedLoop(controller, plant, reference, x0, u0, settings);
  EXPECT_TRUE(tr.non_finite_state);
  EXPECT_EQ(tr.steps, 4);
  EXPECT_EQ(tr.evaders.cols(), 5);
  EXPECT_FALSE(tr.herders.col(4).allFinite());
  const RunMetrics m = ComputeRunMetrics(tr, 0.05);
  EXPECT_TRUE(m.non_finite_state);
  EXPECT_FALSE(m.success);
  EXPECT_EQ(m.steps, 4);
}

TEST(SimulatorHardening, HugeGainFailsOnEveryBackendAndDesign) {
  std::vector<std::vector<ScenarioOverride>> cases;
  for (const std::string& solver : RegisteredSolverNames()) {
    if (!MakeRootSolver(solver)->available()) continue;
    cases.push_back({{"solver.name", solver}});
  }
  for (const char* integrator : {"euler", "rk4", "adaptive"}) {
    cases.push_back({{"controller.design", "explicit"}, {"controller.integrator", integrator}});
  }
  for (auto overrides : cases) {
    overrides.push_back({"controller.K_f", "1e308"});
    overrides.push_back({"duration", "0.05"});
    std::string label;
    for (const auto& o : overrides) label += o.path + "=" + o.value + " ";
    const ExperimentResult r = RunExperiment(LoadScenario(TableOnePath(), overrides));
    const bool finite = r.trajectory.evaders.allFinite() && r.trajectory.herders.allFinite();
    EXPECT_EQ(r.metrics.non_finite_state, !finite) << label;
    if (!finite) {
      EXPECT_FALSE(r.metrics.success) << label;
    }
    if (r.metrics.success) {
      EXPECT_LE(r.metrics.final_error_max, 0.05) << label;
    }
    if (overrides.front().value == "lm") {
      EXPECT_TRUE(r.metrics.non_finite_state) << label;
      EXPECT_FALSE(r.metrics.success) << label;
    }
  }
}

// ---- Adaptive integrator ----------------------------------------------------

TEST(ExplicitHardening, AdaptiveStepBudgetEndsASampleThatCannotMeetItsTolerance) {
  const Scenario s = LoadScenario(TableOnePath());
  const auto r = testing::RunBounded(
      [&] {
        ExplicitControllerOptions o;
        o.integrator = ExplicitIntegrator::kAdaptive;
        o.abs_tol = 1e-30;
        o.rel_tol = 1e-30;
        o.sample_time = s.T;
        auto problem = std::make_unique<HerdingProblem>(MakeModelHerd(s), s.num_herders(),
                                                        MakeReference(s), s.controller.k_f,
                                                        s.controller.jacobian);
        ExplicitController controller(std::move(problem), o);
        Experiment e = Experiment::Build(s);
        Eigen::VectorXd v(e.u0.size());
        const SolveReport report = controller.Compute(e.x0, e.u0, 0.0, v);
        return report.status == SolveStatus::kMaxIterations && v.allFinite() ? 0 : 1;
      },
      120, 2048);
  EXPECT_TRUE(r.finished) << "timed out: " << r.timed_out;
  EXPECT_EQ(r.exit_code, 0);
}

}  // namespace
}  // namespace herdbench
