// The RootSolver base-class contract (the NVI harness around every backend),
// exercised with a scripted fake backend: the harness, not the backend,
// decides the uniform status from its own ||h|| check, counts evaluations,
// restores non-finite output, catches escaping exceptions and refuses
// problems of the wrong size.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include <herdbench/solvers/root_solver.h>
#include <herdbench/tests/support/planted_problems.h>

namespace herdbench {
namespace {

using testing::PlantedProblem;

/// A backend whose DoSolve runs a script given by the test.
class FakeSolver final : public RootSolver {
 public:
  using Script = std::function<void(ResidualFunction&,
                                    Eigen::Ref<Eigen::VectorXd>, SolveReport&)>;

  explicit FakeSolver(bool wide = true) : wide_(wide) {}

  std::string_view name() const override { return "fake"; }
  CapabilitySet capabilities() const override {
    const CapabilitySet base = {Capability::kNeedsJacobian,
                                Capability::kThreadSafe};
    return wide_ ? base.With(Capability::kWideSystems) : base;
  }
  std::string library_version() const override { return "test fake"; }

  Script script;
  int solve_calls = 0;
  double knob = 0.0;

 private:
  void DoSetup(const ProblemSize&, const CommonOptions&,
               BackendOptions& options) override {
    knob = options.GetDouble("knob", 1.0, 0.0, 10.0);
  }
  void DoSolve(ResidualFunction& problem, Eigen::Ref<Eigen::VectorXd> u,
               SolveReport& report) override {
    ++solve_calls;
    if (script) script(problem, u, report);
  }

  bool wide_;
};

/// A residual that throws from Evaluate (a contract violation the harness
/// must survive).
class ThrowingProblem final : public ResidualFunction {
 public:
  int num_unknowns() const override { return 2; }
  int num_equations() const override { return 2; }
  bool Evaluate(const double*, double*, double*) override {
    throw std::runtime_error("evaluate exploded");
  }
};

BackendOptions Options(std::map<std::string, std::string> values) {
  return BackendOptions(std::move(values));
}

double ResidualNorm(ResidualFunction& problem, const Eigen::VectorXd& u) {
  Eigen::VectorXd h(problem.num_equations());
  EXPECT_TRUE(problem.Evaluate(u.data(), h.data(), nullptr));
  return h.norm();
}

class RootSolverBase : public ::testing::Test {
 protected:
  void SetUp() override {
    common_.residual_tolerance = 1e-8;
    solver_.Setup({problem_.num_unknowns(), problem_.num_equations()},
                  common_);
    start_ = problem_.StartAtDistance(0.5, 11);
  }

  PlantedProblem problem_{3, 3, 1};
  CommonOptions common_;
  FakeSolver solver_;
  Eigen::VectorXd start_;
};

TEST_F(RootSolverBase, FalseConvergedClaimBecomesStalled) {
  solver_.script = [](ResidualFunction&, Eigen::Ref<Eigen::VectorXd>,
                      SolveReport& r) {
    r.status = SolveStatus::kConverged;  // a lie: u was not moved
    r.native_code = 42;
    r.native_message = "trust me";
    r.iterations = 7;
  };
  Eigen::VectorXd u = start_;
  const SolveReport r = solver_.Solve(problem_, u);
  EXPECT_EQ(r.status, SolveStatus::kStalled);
  EXPECT_EQ(u, start_);
  EXPECT_NEAR(r.residual_norm, ResidualNorm(problem_, start_), 1e-14);
  EXPECT_GT(r.residual_norm, common_.residual_tolerance);
  // The backend's own code, message and iterations are passed through.
  EXPECT_EQ(r.native_code, 42);
  EXPECT_EQ(r.native_message, "trust me");
  EXPECT_EQ(r.iterations, 7);
  EXPECT_EQ(r.step_norm, 0.0);
  EXPECT_GE(r.solve_time_s, 0.0);
}

TEST_F(RootSolverBase, MaxIterationsBelowToleranceBecomesConverged) {
  const Eigen::VectorXd root = problem_.root();
  solver_.script = [root](ResidualFunction&, Eigen::Ref<Eigen::VectorXd> u,
                          SolveReport& r) {
    u = root;
    r.status = SolveStatus::kMaxIterations;
  };
  Eigen::VectorXd u = start_;
  const SolveReport r = solver_.Solve(problem_, u);
  EXPECT_EQ(r.status, SolveStatus::kConverged);
  EXPECT_LE(r.residual_norm, common_.residual_tolerance);
  EXPECT_NEAR(r.step_norm, (root - start_).norm(), 1e-12);
}

TEST_F(RootSolverBase, StalledAndTimeLimitBelowToleranceBecomeConverged) {
  const Eigen::VectorXd root = problem_.root();
  for (SolveStatus claimed : {SolveStatus::kStalled, SolveStatus::kTimeLimit}) {
    solver_.script = [root, claimed](ResidualFunction&,
                                     Eigen::Ref<Eigen::VectorXd> u,
                                     SolveReport& r) {
      u = root;
      r.status = claimed;
    };
    Eigen::VectorXd u = start_;
    EXPECT_EQ(solver_.Solve(problem_, u).status, SolveStatus::kConverged)
        << ToString(claimed);
  }
}

TEST_F(RootSolverBase, SmallResidualIsConvergedWhateverTheLibrarySaid) {
  const Eigen::VectorXd root = problem_.root();
  for (SolveStatus claimed :
       {SolveStatus::kNumericalFailure, SolveStatus::kEvaluationFailed,
        SolveStatus::kMaxIterations}) {
    solver_.script = [root, claimed](ResidualFunction&,
                                     Eigen::Ref<Eigen::VectorXd> u,
                                     SolveReport& r) {
      u = root;
      r.status = claimed;
    };
    Eigen::VectorXd u = start_;
    const SolveReport r = solver_.Solve(problem_, u);
    EXPECT_EQ(r.status, SolveStatus::kConverged) << ToString(claimed);
    EXPECT_LE(r.residual_norm, common_.residual_tolerance);
    EXPECT_EQ(u, root);
  }
}

TEST_F(RootSolverBase, DivergedIterateIsReplacedByTheWarmStart) {
  solver_.script = [](ResidualFunction&, Eigen::Ref<Eigen::VectorXd> u,
                      SolveReport& r) {
    u.array() += 1e6;  // where a restoration phase might end
    r.status = SolveStatus::kDiverged;
    r.native_message = "Infeasible_Problem_Detected";
  };
  Eigen::VectorXd u = start_;
  const SolveReport r = solver_.Solve(problem_, u);
  EXPECT_EQ(r.status, SolveStatus::kDiverged);
  EXPECT_EQ(u, start_);
  EXPECT_EQ(r.step_norm, 0.0);
  EXPECT_EQ(r.stopped_by, StopTest::kFailure);
  EXPECT_EQ(StopLabel(r), "Infeasible_Problem_Detected");
  EXPECT_TRUE(IsHardFailure(r.status));
}

TEST_F(RootSolverBase, StopTestDefaultsFromTheStatus) {
  const Eigen::VectorXd root = problem_.root();
  solver_.script = [root](ResidualFunction&, Eigen::Ref<Eigen::VectorXd> u,
                          SolveReport& r) {
    u = root;
    r.status = SolveStatus::kConverged;
  };
  Eigen::VectorXd u = start_;
  SolveReport r = solver_.Solve(problem_, u);
  EXPECT_EQ(r.stopped_by, StopTest::kResidual);
  EXPECT_EQ(StopLabel(r), "residual");
  solver_.script = [](ResidualFunction&, Eigen::Ref<Eigen::VectorXd>,
                      SolveReport& r) {
    r.status = SolveStatus::kStalled;
    r.stopped_by = StopTest::kLibrary;
    r.native_message = "GRADIENT_TOO_SMALL";
  };
  u = start_;
  r = solver_.Solve(problem_, u);
  EXPECT_EQ(StopLabel(r), "GRADIENT_TOO_SMALL");
}

TEST_F(RootSolverBase, NonFiniteOutputIsRestoredToTheInput) {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    solver_.script = [bad](ResidualFunction&, Eigen::Ref<Eigen::VectorXd> u,
                           SolveReport& r) {
      u[1] = bad;
      r.status = SolveStatus::kConverged;
    };
    Eigen::VectorXd u = start_;
    const SolveReport r = solver_.Solve(problem_, u);
    EXPECT_EQ(r.status, SolveStatus::kNumericalFailure);
    EXPECT_EQ(u, start_);
    EXPECT_TRUE(std::isfinite(r.residual_norm));
    EXPECT_NEAR(r.residual_norm, ResidualNorm(problem_, start_), 1e-14);
    EXPECT_EQ(r.step_norm, 0.0);
  }
}

TEST_F(RootSolverBase, ExceptionFromTheBackendIsCaught) {
  solver_.script = [](ResidualFunction&, Eigen::Ref<Eigen::VectorXd> u,
                      SolveReport& r) {
    r.status = SolveStatus::kConverged;
    u[0] += 0.125;  // a finite partial update before the throw
    throw std::runtime_error("backend bug");
  };
  Eigen::VectorXd u = start_;
  SolveReport r;
  EXPECT_NO_THROW(r = solver_.Solve(problem_, u));
  EXPECT_EQ(r.status, SolveStatus::kNumericalFailure);
  EXPECT_FALSE(r.native_message.empty());
  EXPECT_TRUE(u.allFinite());
  EXPECT_TRUE(std::isfinite(r.residual_norm));
  // A non-standard exception type too.
  solver_.script = [](ResidualFunction&, Eigen::Ref<Eigen::VectorXd>,
                      SolveReport&) { throw 17; };
  EXPECT_NO_THROW(r = solver_.Solve(problem_, u));
  EXPECT_EQ(r.status, SolveStatus::kNumericalFailure);
}

TEST_F(RootSolverBase, CountsTheBackendsEvaluationsOnly) {
  solver_.script = [](ResidualFunction& p, Eigen::Ref<Eigen::VectorXd> u,
                      SolveReport& r) {
    Eigen::VectorXd h(p.num_equations());
    Eigen::MatrixXd J(p.num_equations(), p.num_unknowns());
    p.Evaluate(u.data(), h.data(), nullptr);   // residual only
    p.Evaluate(u.data(), h.data(), nullptr);   // residual only
    p.Evaluate(u.data(), h.data(), J.data());  // both
    p.Evaluate(u.data(), nullptr, J.data());   // Jacobian only
    r.status = SolveStatus::kMaxIterations;
  };
  Eigen::VectorXd u = start_;
  const SolveReport r = solver_.Solve(problem_, u);
  EXPECT_EQ(r.residual_evaluations, 3);
  EXPECT_EQ(r.jacobian_evaluations, 2);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations);
}

TEST_F(RootSolverBase, EvaluationFailureInTheHarnessCheckIsReported) {
  // The backend claims success, but h is NaN at its output.
  testing::FailingProblem nan_problem(3, 3, 1,
                                      testing::FailingProblem::Mode::kNaN);
  solver_.script = [](ResidualFunction&, Eigen::Ref<Eigen::VectorXd>,
                      SolveReport& r) { r.status = SolveStatus::kConverged; };
  Eigen::VectorXd u = start_;
  SolveReport r = solver_.Solve(nan_problem, u);
  EXPECT_EQ(r.status, SolveStatus::kEvaluationFailed);
  EXPECT_TRUE(std::isnan(r.residual_norm));
  EXPECT_EQ(r.residual_evaluations, 0);  // the check is not counted

  testing::FailingProblem false_problem(
      3, 3, 1, testing::FailingProblem::Mode::kReturnFalse);
  r = solver_.Solve(false_problem, u);
  EXPECT_EQ(r.status, SolveStatus::kEvaluationFailed);
  EXPECT_TRUE(std::isnan(r.residual_norm));
}

TEST(RootSolverBaseContract, SurvivesAThrowingEvaluateInItsResidualCheck) {
  FakeSolver solver;
  solver.Setup({2, 2}, CommonOptions{});
  solver.script = [](ResidualFunction&, Eigen::Ref<Eigen::VectorXd>,
                     SolveReport& r) { r.status = SolveStatus::kConverged; };
  ThrowingProblem problem;
  Eigen::VectorXd u = Eigen::VectorXd::Ones(2);
  SolveReport r;
  EXPECT_NO_THROW(r = solver.Solve(problem, u));
  EXPECT_EQ(r.status, SolveStatus::kEvaluationFailed);
  EXPECT_TRUE(std::isnan(r.residual_norm));
  EXPECT_EQ(u, Eigen::VectorXd::Ones(2));

  // Also when the backend itself calls the throwing Evaluate.
  solver.script = [](ResidualFunction& p, Eigen::Ref<Eigen::VectorXd> u,
                     SolveReport&) {
    double h[2];
    p.Evaluate(u.data(), h, nullptr);
  };
  EXPECT_NO_THROW(r = solver.Solve(problem, u));
  EXPECT_EQ(r.status, SolveStatus::kEvaluationFailed);
  EXPECT_EQ(r.residual_evaluations, 1);
}

TEST(RootSolverBaseContract, SizeMismatchIsNotRunAndLeavesUAlone) {
  FakeSolver solver;
  PlantedProblem p33(3, 3, 2), p34(3, 4, 2);
  Eigen::VectorXd u = Eigen::VectorXd::Constant(3, 0.25);

  // Not set up at all.
  SolveReport r = solver.Solve(p33, u);
  EXPECT_EQ(r.status, SolveStatus::kNotRun);
  EXPECT_EQ(solver.solve_calls, 0);

  solver.Setup({2, 2}, CommonOptions{});
  ASSERT_TRUE(solver.is_set_up());
  r = solver.Solve(p33, u);  // problem sizes differ from the setup
  EXPECT_EQ(r.status, SolveStatus::kNotRun);
  EXPECT_EQ(u, Eigen::VectorXd::Constant(3, 0.25));

  solver.Setup({3, 3}, CommonOptions{});
  r = solver.Solve(p34, u);  // m matches, n does not
  EXPECT_EQ(r.status, SolveStatus::kNotRun);
  Eigen::VectorXd short_u = Eigen::VectorXd::Zero(2);
  r = solver.Solve(p33, short_u);  // u has the wrong length
  EXPECT_EQ(r.status, SolveStatus::kNotRun);
  EXPECT_EQ(short_u, Eigen::VectorXd::Zero(2));
  EXPECT_EQ(solver.solve_calls, 0);
  EXPECT_EQ(r.residual_evaluations, 0);

  r = solver.Solve(p33, u);  // the right sizes run
  EXPECT_EQ(solver.solve_calls, 1);
}

TEST(RootSolverBaseContract, SetupValidatesSizesAndOptions) {
  FakeSolver square_only(/*wide=*/false);
  try {
    square_only.Setup({4, 2}, CommonOptions{});
    ADD_FAILURE() << "a wide problem was accepted by a square-only solver";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("square"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(square_only.is_set_up());

  FakeSolver wide;
  EXPECT_NO_THROW(wide.Setup({4, 2}, CommonOptions{}));
  EXPECT_THROW(wide.Setup({2, 4}, CommonOptions{}), std::invalid_argument);
  EXPECT_THROW(wide.Setup({0, 0}, CommonOptions{}), std::invalid_argument);
  EXPECT_FALSE(wide.is_set_up());  // a failed Setup leaves it unusable

  // Backend options: known ones are read, unknown ones are named.
  wide.Setup({2, 2}, CommonOptions{},
             Options({{"knob", "2.5"}}));
  EXPECT_EQ(wide.knob, 2.5);
  try {
    wide.Setup({2, 2}, CommonOptions{}, Options({{"knobb", "1"}}));
    ADD_FAILURE() << "unknown option accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("knobb"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(
      wide.Setup({2, 2}, CommonOptions{}, Options({{"knob", "11"}})),
      std::invalid_argument);

  CommonOptions bad;
  bad.residual_tolerance = 0.0;
  EXPECT_THROW(wide.Setup({2, 2}, bad), std::invalid_argument);
  bad = CommonOptions{};
  bad.max_iterations = 0;
  EXPECT_THROW(wide.Setup({2, 2}, bad), std::invalid_argument);
  bad = CommonOptions{};
  bad.step_tolerance = -1.0;
  EXPECT_THROW(wide.Setup({2, 2}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace herdbench
