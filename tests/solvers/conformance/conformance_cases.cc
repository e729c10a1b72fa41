// The conformance cases of tests/solvers/conformance/conformance.h.
#include <set>
#include <vector>

#include <herdbench/solvers/penalized_residual.h>
#include <herdbench/tests/solvers/conformance/conformance.h>

namespace herdbench::conformance {

int LinkConformanceCases() {
  return 0;
}

namespace {

// ---- Planted roots ----------------------------------------------------------

TEST_P(Conformance, PlantedSquare2x2) {
  RunPlanted(2, 2);
}
TEST_P(Conformance, PlantedSquare10x10) {
  RunPlanted(10, 10);
}
TEST_P(Conformance, PlantedSquare40x40) {
  RunPlanted(40, 40);
}
TEST_P(Conformance, PlantedSquare100x100) {
  RunPlanted(100, 100);
}
TEST_P(Conformance, PlantedWide4x8) {
  RunPlanted(4, 8);
}
TEST_P(Conformance, PlantedWide10x20) {
  RunPlanted(10, 20);
}
TEST_P(Conformance, PlantedWide50x100) {
  RunPlanted(50, 100);
}

// ---- Singular and near-singular Jacobians -----------------------------------

TEST_P(Conformance, SingularJacobianAtTheRoot) {
  SingularAtRootProblem problem(6, 21);
  CommonOptions common;
  common.max_iterations = 200;
  solver_->Setup({6, 6}, common, Generous(200));
  Eigen::VectorXd u = problem.StartAtDistance(0.5, 3);
  const SolveReport r = solver_->Solve(problem, u);
  CheckReport(r, problem, u, common.residual_tolerance);
  EXPECT_TRUE(IsOneOf(
      r.status, {SolveStatus::kConverged, SolveStatus::kStalled,
                 SolveStatus::kMaxIterations, SolveStatus::kNumericalFailure}))
      << ToString(r.status);
}

TEST_P(Conformance, NearSingularJacobian) {
  NearSingularProblem problem(8, 22, 1e10);
  CommonOptions common;
  common.max_iterations = 200;
  solver_->Setup({8, 8}, common, Generous(200));
  Eigen::VectorXd u = problem.StartAtDistance(0.1, 4);
  const SolveReport r = solver_->Solve(problem, u);
  CheckReport(r, problem, u, common.residual_tolerance);
  EXPECT_TRUE(IsOneOf(
      r.status, {SolveStatus::kConverged, SolveStatus::kStalled,
                 SolveStatus::kMaxIterations, SolveStatus::kNumericalFailure}))
      << ToString(r.status);
}

// ---- Failing evaluations ----------------------------------------------------

void RunFailing(RootSolver& solver, FailingProblem::Mode mode,
                int fail_from_call, BackendOptions options) {
  FailingProblem problem(4, 4, 31, mode, fail_from_call);
  CommonOptions common;
  common.max_iterations = 50;
  solver.Setup({4, 4}, common, std::move(options));
  const Eigen::VectorXd start = problem.planted().StartAtDistance(1.0, 5);
  Eigen::VectorXd u = start;
  const SolveReport r = solver.Solve(problem, u);
  EXPECT_EQ(r.status, SolveStatus::kEvaluationFailed)
      << ToString(r.status) << " native " << r.native_code << " '"
      << r.native_message << "'";
  EXPECT_TRUE(u.allFinite()) << u.transpose();
  EXPECT_TRUE(std::isnan(r.residual_norm));  // the harness's check failed too
  EXPECT_GT(r.residual_evaluations + r.jacobian_evaluations, 0);
  if (fail_from_call == 1) {
    // No evaluation ever succeeded: the only finite iterate is the input.
    EXPECT_EQ(u, start) << "moved to " << u.transpose();
  }
}

TEST_P(Conformance, EvaluationReturnsNaN) {
  RunFailing(*solver_, FailingProblem::Mode::kNaN, 1, Generous(50));
}
TEST_P(Conformance, EvaluationReturnsFalse) {
  RunFailing(*solver_, FailingProblem::Mode::kReturnFalse, 1, Generous(50));
}
TEST_P(Conformance, EvaluationReturnsNaNMidSolve) {
  RunFailing(*solver_, FailingProblem::Mode::kNaN, 3, Generous(50));
}
TEST_P(Conformance, EvaluationReturnsFalseMidSolve) {
  RunFailing(*solver_, FailingProblem::Mode::kReturnFalse, 3, Generous(50));
}
// A residual that throws is a failed evaluation: the exception never
// reaches the caller (nor passes through a library's C code).
TEST_P(Conformance, EvaluationThrows) {
  RunFailing(*solver_, FailingProblem::Mode::kThrow, 1, Generous(50));
}
TEST_P(Conformance, EvaluationThrowsMidSolve) {
  RunFailing(*solver_, FailingProblem::Mode::kThrow, 3, Generous(50));
}

// ---- No root ----------------------------------------------------------------

TEST_P(Conformance, UnreachableRoot) {
  UnreachableRootProblem problem(3);
  CommonOptions common;
  common.max_iterations = 200;
  solver_->Setup({3, 3}, common, Generous(200));
  Eigen::VectorXd u = problem.Start(8);
  const SolveReport r = solver_->Solve(problem, u);
  CheckReport(r, problem, u, common.residual_tolerance);
  EXPECT_NE(r.status, SolveStatus::kConverged);
  EXPECT_GE(r.residual_norm, std::sqrt(3.0) - 1e-12);  // ||h|| >= sqrt(n)
}

// ---- Iteration budget -------------------------------------------------------

TEST_P(Conformance, OneIterationIsNotEnough) {
  PlantedProblem problem(10, 10, 41);
  CommonOptions common;
  common.residual_tolerance = 1e-10;
  common.max_iterations = 1;
  solver_->Setup({10, 10}, common);
  Eigen::VectorXd u = problem.StartAtDistance(1.0, 6);
  const SolveReport r = solver_->Solve(problem, u);
  CheckReport(r, problem, u, common.residual_tolerance);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations)
      << ToString(r.status) << " native " << r.native_code << " '"
      << r.native_message << "' ||h|| = " << r.residual_norm;
  EXPECT_LE(r.iterations, 1);
}

// ---- One convergence test, k_max in iterations (the fair comparison) -------

/// Forwards to a problem and records every point where h was evaluated.
class RecordingProblem final : public ResidualFunction {
 public:
  explicit RecordingProblem(ResidualFunction& inner) : inner_(inner) {}
  int num_unknowns() const override { return inner_.num_unknowns(); }
  int num_equations() const override { return inner_.num_equations(); }
  bool Evaluate(const double* u, double* h, double* J) override {
    const bool ok = inner_.Evaluate(u, h, J);
    if (ok && h != nullptr) {
      const Eigen::Map<const Eigen::VectorXd> x(u, num_unknowns());
      points.emplace_back(x);
      norms.push_back(
          Eigen::Map<const Eigen::VectorXd>(h, num_equations()).norm());
    }
    return ok;
  }
  std::vector<Eigen::VectorXd> points;
  std::vector<double> norms;

 private:
  ResidualFunction& inner_;
};

// Every backend stops at the first point it evaluates (or, for libraries
// that test accepted iterates only, accepts) with ||h||_2 <= tol, returns
// that point, and evaluates h at no other point afterwards: the one
// convergence test binds for all, not each library's own rules.
void ExpectStopsAtFirstPointMeetingTest(RootSolver& solver,
                                        SettingsProfile profile) {
  PlantedProblem planted(10, 10, 51);
  CommonOptions common;
  common.residual_tolerance = 1e-3;
  common.step_tolerance = 1e-6;
  common.max_iterations = 200;
  common.profile = profile;
  solver.Setup({10, 10}, common);
  const Eigen::VectorXd start = planted.StartAtDistance(1.0, 8);
  Eigen::VectorXd u = start;
  RecordingProblem problem(planted);
  const SolveReport r = solver.Solve(problem, u);
  ASSERT_EQ(r.status, SolveStatus::kConverged)
      << ToString(r.status) << " '" << r.native_message << "'";
  EXPECT_EQ(r.stopped_by, StopTest::kResidual) << StopLabel(r);
  // The last entry is the harness's own check of u.
  ASSERT_GE(problem.points.size(), 2u);
  std::size_t first = 0;
  while (first < problem.points.size() && problem.norms[first] > 1e-3) ++first;
  ASSERT_LT(first, problem.points.size() - 1);
  EXPECT_GT(problem.norms[first], 1e-6)
      << "the test fired late: the first point meeting it is far below tol";
  for (std::size_t k = first + 1; k < problem.points.size(); ++k) {
    EXPECT_EQ(problem.points[k], problem.points[first])
        << "h evaluated at another point after the test was met (evaluation "
        << k << " of " << problem.points.size() << ", first meeting at "
        << first << ")";
  }
  EXPECT_EQ(u, problem.points[first]);
}

TEST_P(Conformance, StopsAtFirstPointMeetingResidualTestWarmStart) {
  ExpectStopsAtFirstPointMeetingTest(*solver_, SettingsProfile::kWarmStart);
}

TEST_P(Conformance, StopsAtFirstPointMeetingResidualTestLibraryDefaults) {
  ExpectStopsAtFirstPointMeetingTest(*solver_,
                                     SettingsProfile::kLibraryDefaults);
}

// A warm start that already solves h = 0 costs no iteration.
TEST_P(Conformance, SolvedWarmStartCostsNoIteration) {
  PlantedProblem problem(6, 6, 52);
  CommonOptions common;
  common.residual_tolerance = 1e-3;
  common.max_iterations = 50;
  solver_->Setup({6, 6}, common);
  Eigen::VectorXd u = problem.StartAtDistance(1e-6, 9);
  const SolveReport r = solver_->Solve(problem, u);
  EXPECT_EQ(r.status, SolveStatus::kConverged);
  EXPECT_EQ(r.iterations, 0) << StopLabel(r);
  EXPECT_EQ(r.step_norm, 0.0);
}

// k_max counts iterations (accepted or trial steps, one linear solve each),
// never evaluations: a solve that needs more ends after exactly k_max.
TEST_P(Conformance, IterationBudgetCountsIterations) {
  PlantedProblem problem(10, 10, 53);
  CommonOptions common;
  common.residual_tolerance = 1e-12;
  common.step_tolerance = 0.0;
  common.max_iterations = 3;
  solver_->Setup({10, 10}, common);
  Eigen::VectorXd u = problem.StartAtDistance(2.0, 10);
  const SolveReport r = solver_->Solve(problem, u);
  CheckReport(r, problem, u, common.residual_tolerance);
  ASSERT_EQ(r.status, SolveStatus::kMaxIterations)
      << ToString(r.status) << " '" << r.native_message << "'";
  EXPECT_EQ(r.stopped_by, StopTest::kMaxIterations);
  EXPECT_EQ(r.iterations, 3);
  if (IsNlopt()) {
    // One gradient at the start, one per iteration; line-search trials
    // evaluate h only and are not iterations.
    EXPECT_EQ(r.jacobian_evaluations, r.iterations + 1);
  }
}

// The paper's Table I, Exponential, at t = 0: the herders start 3 m away
// and 1/2 ||h||^2 has a plateau at infinity (h -> -f* as the herders leave)
// lower than at the start. With the warm-start settings no backend may walk
// onto the plateau: whatever it returns stays near the herd and is no worse
// than the start. (No backend reaches 1e-3 here: lm-adaptive, ceres and
// ceres-tiny all stop at the same local minimum, ||h|| = 0.0165, where the
// scared switch makes h discontinuous; the closed loop gets past it as the
// herd moves.)

// ---- Options ----------------------------------------------------------------

TEST_P(Conformance, UnknownBackendOptionIsNamed) {
  BackendOptions options;
  options.Set("no_such_option_xyz", "1");
  try {
    solver_->Setup({4, 4}, CommonOptions{}, options);
    ADD_FAILURE() << "unknown option accepted";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.option(), "no_such_option_xyz");
    EXPECT_FALSE(e.is_common());
    EXPECT_TRUE(Contains(e.what(), "no_such_option_xyz")) << e.what();
  }
  EXPECT_FALSE(solver_->is_set_up());
}

TEST_P(Conformance, CommonOptionsOutOfRangeThrow) {
  CommonOptions zero_tolerance;
  zero_tolerance.residual_tolerance = 0.0;
  try {
    solver_->Setup({4, 4}, zero_tolerance);
    ADD_FAILURE() << "residual_tolerance = 0 accepted";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.option(), "residual_tolerance");
    EXPECT_TRUE(e.is_common());
  }
  CommonOptions zero_iterations;
  zero_iterations.max_iterations = 0;
  try {
    solver_->Setup({4, 4}, zero_iterations);
    ADD_FAILURE() << "max_iterations = 0 accepted";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.option(), "max_iterations");
  }
}

// ---- Capabilities -----------------------------------------------------------

// What the backend declares is what Setup and CannotSolve do.
TEST_P(Conformance, DeclaredCapabilitiesAreWhatSetupAccepts) {
  EXPECT_EQ(solver_->name(), name());
  EXPECT_FALSE(solver_->library_version().empty());
  const CapabilitySet caps = solver_->capabilities();
  if (caps.Has(Capability::kWideSystems)) {
    EXPECT_FALSE(solver_->CannotSolve({8, 4}));
    EXPECT_NO_THROW(solver_->Setup({8, 4}, CommonOptions{}, Generous(100)));
  } else {
    EXPECT_TRUE(Contains(Refusal(*solver_, {8, 4}), "square systems only"));
    ExpectSetupRejectsWide({8, 4});
  }
  EXPECT_FALSE(solver_->CannotSolve({4, 4}));
  if (caps.Has(Capability::kTallSystems)) {
    EXPECT_FALSE(solver_->CannotSolve({4, 8}));
  } else {
    EXPECT_TRUE(Contains(Refusal(*solver_, {4, 8}), "overdetermined"));
  }
  EXPECT_TRUE(Contains(Refusal(*solver_, {0, 0}), "positive"));
}

// ---- Bounds (reachable steps) -----------------------------------------------

/// Every returned point in [lower, upper], coordinate by coordinate, exactly.
void ExpectInside(const Eigen::VectorXd& u, const Eigen::VectorXd& lower,
                  const Eigen::VectorXd& upper) {
  for (int j = 0; j < u.size(); ++j) {
    EXPECT_GE(u[j], lower[j]) << "coordinate " << j;
    EXPECT_LE(u[j], upper[j]) << "coordinate " << j;
  }
}

TEST_P(Conformance, BoundedSolveNeverLeavesTheBox) {
  const int n = 10;
  PlantedProblem problem(n, n, /*seed=*/4242u);
  CommonOptions common;
  common.residual_tolerance = PlantedTolerance();
  common.step_tolerance = 1e-14;
  common.max_iterations = 200;
  ASSERT_NO_THROW(solver_->Setup({n, n}, common, Generous(200)));
  const Eigen::VectorXd root = problem.root();
  if (!solver_->capabilities().Has(Capability::kBounds)) {
    EXPECT_THROW(solver_->SetBounds(root, root), std::invalid_argument);
    return;
  }
  // Bad bounds are refused and leave none set.
  EXPECT_THROW(solver_->SetBounds(root.array() + 1.0, root),
               std::invalid_argument);
  EXPECT_THROW(solver_->SetBounds(root.head(3), root.head(3)),
               std::invalid_argument);
  EXPECT_FALSE(solver_->has_bounds());

  // (a) The root inside a box the start lies outside: the start is
  // projected, the root found, the point inside.
  Eigen::VectorXd lower = root.array() - 0.3, upper = root.array() + 0.5;
  solver_->SetBounds(lower, upper);
  Eigen::VectorXd u = problem.StartAtDistance(1.0, 3);
  SolveReport r = solver_->Solve(problem, u);
  CheckReport(r, problem, u, common.residual_tolerance);
  ExpectInside(u, lower, upper);
  EXPECT_EQ(r.status, SolveStatus::kConverged)
      << ToString(r.status) << " '" << r.native_message << "' ||h|| "
      << r.residual_norm;

  // (b) A small box around a start 1 away from the root: no root inside,
  // so no convergence, and the best point found stays inside (the box of
  // the reachable-box step limit: the herders' reach in one sample).
  const Eigen::VectorXd start = problem.StartAtDistance(1.0, 5);
  lower = start.array() - 0.05;
  upper = start.array() + 0.05;
  solver_->SetBounds(lower, upper);
  u = start;
  r = solver_->Solve(problem, u);
  CheckReport(r, problem, u, common.residual_tolerance);
  ExpectInside(u, lower, upper);
  EXPECT_NE(r.status, SolveStatus::kConverged);
  // It moved towards the root: ||h|| below the start's.
  Eigen::VectorXd h0(n);
  ASSERT_TRUE(problem.Evaluate(start.data(), h0.data(), nullptr));
  if (!IsHardFailure(r.status)) {
    EXPECT_LT(r.residual_norm, h0.norm());
  }

  // (c) Cleared: the same start reaches the root.
  solver_->ClearBounds();
  u = start;
  r = solver_->Solve(problem, u);
  EXPECT_EQ(r.status, SolveStatus::kConverged) << ToString(r.status);
}

// ---- Tall systems (the penalty step limit) ----------------------------------

TEST_P(Conformance, PenaltyWithVanishingWeightReturnsThePlainRoot) {
  const int n = 10;
  PlantedProblem problem(n, n, /*seed=*/777u);
  if (!solver_->capabilities().Has(Capability::kTallSystems)) {
    try {
      solver_->Setup({n, 2 * n}, CommonOptions{});
      ADD_FAILURE() << name() << " accepted a tall system";
    } catch (const CannotSolveError& e) {
      EXPECT_TRUE(Contains(e.what(), "overdetermined")) << e.what();
    }
    return;
  }
  CommonOptions common;
  common.residual_tolerance = PlantedTolerance();
  common.step_tolerance = 1e-14;
  common.max_iterations = 500;
  const Eigen::VectorXd start = problem.StartAtDistance(0.5, 11);
  // The plain solve from the start.
  ASSERT_NO_THROW(solver_->Setup({n, n}, common, Generous(500)));
  Eigen::VectorXd plain = start;
  ASSERT_EQ(solver_->Solve(problem, plain).status, SolveStatus::kConverged);
  // The penalised one, mu -> 0: the minimiser of ||h||^2 + mu ||u - a||^2
  // moves from the root by O(mu ||root - a|| / sigma_min(J)^2).
  auto tall = MakeRootSolver(name());
  ASSERT_NO_THROW(tall->Setup({n, 2 * n}, common, Generous(500)));
  double previous_distance = 1e9;
  for (const double mu : {1e-2, 1e-6, 1e-12}) {
    SCOPED_TRACE("mu = " + std::to_string(mu));
    PenalizedResidual penalized(problem, mu);
    penalized.SetAnchor(start);
    Eigen::VectorXd u = start;
    const SolveReport r = tall->Solve(penalized, u);
    EXPECT_FALSE(IsHardFailure(r.status)) << ToString(r.status);
    const double distance = (u - plain).norm();
    EXPECT_LT(distance, previous_distance);
    previous_distance = distance;
    if (mu == 1e-2) {
      EXPECT_GT(distance, 1e-6);  // a real compromise
    }
  }
  EXPECT_LT(previous_distance, 1e-6);
}

}  // namespace
}  // namespace herdbench::conformance
