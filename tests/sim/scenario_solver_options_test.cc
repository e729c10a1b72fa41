// The solver section in the backends' vocabulary: one table sets the
// common options of a solve and names the field an option error came from.
#include <herdbench/sim/scenario/scenario_solver_options.h>

#include <gtest/gtest.h>

#include <string>

#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

std::string TableOnePath() {
  return testing::SourcePath("scenarios/paper/table1-inverse.yaml");
}

TEST(ScenarioSolverOptionsTest, EveryCommonOptionComesFromItsField) {
  ScenarioSolver s;
  s.k_max = 7;
  s.residual_tolerance = 2e-4;
  s.step_tolerance = 3e-5;
  s.time_limit = 0.5;
  s.profile = SettingsProfile::kLibraryDefaults;
  const CommonOptions o = CommonOptionsOf(s);
  EXPECT_EQ(o.max_iterations, 7);
  EXPECT_EQ(o.residual_tolerance, 2e-4);
  EXPECT_EQ(o.step_tolerance, 3e-5);
  EXPECT_EQ(o.time_limit_s, 0.5);
  EXPECT_EQ(o.profile, SettingsProfile::kLibraryDefaults);
}

TEST(ScenarioSolverOptionsTest, CommonOptionErrorsNameTheSolverField) {
  EXPECT_EQ(ScenarioFieldOfCommonOption("max_iterations"), "solver.k_max");
  EXPECT_EQ(ScenarioFieldOfCommonOption("residual_tolerance"),
            "solver.residual_tolerance");
  EXPECT_EQ(ScenarioFieldOfCommonOption("step_tolerance"),
            "solver.step_tolerance");
  EXPECT_EQ(ScenarioFieldOfCommonOption("time_limit_s"), "solver.time_limit");
}

TEST(ScenarioSolverOptionsTest, ABadCommonOptionIsRefusedAtItsField) {
  Scenario s = LoadScenario(TableOnePath());
  s.solver.residual_tolerance = -1.0;  // past the schema, as code can do
  try {
    Experiment::Build(s);
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.field(), "solver.residual_tolerance");
  }
}

TEST(ScenarioSolverOptionsTest,
     ABackendOptionNamedLikeACommonOneIsTheBackends) {
  // Not solver.k_max: the option was given under solver.options.lm.
  try {
    Experiment::Build(LoadScenario(
        TableOnePath(), {{"solver.options.lm.max_iterations", "3"}}));
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.field(), "solver.options.lm.max_iterations");
  }
}

}  // namespace
}  // namespace herdbench
