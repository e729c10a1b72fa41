// Conformance of every registered root-solver backend to the RootSolver
// contract (docs/solvers.md): one parameterised suite, one
// instance per registry name. Each case checks the harness's recomputed
// residual_norm against the tolerance, the uniform status, that u stays
// finite and that the evaluation counts are sensible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/herding_residual.h"
#include "models/herding_problem.h"
#include "sim/experiment.h"
#include "sim/scenario_file.h"
#include "solvers/penalized_residual.h"
#include "solvers/solver_registry.h"
#include "tests/support/planted_problems.h"
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

using testing::FailingProblem;
using testing::NearSingularProblem;
using testing::PlantedProblem;
using testing::SingularAtRootProblem;
using testing::UnreachableRootProblem;

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// The refusal's prose, or "" when the solver takes the size.
std::string Refusal(const RootSolver& solver, const ProblemSize& size) {
  const auto refusal = solver.CannotSolve(size);
  return refusal ? refusal->Message() : "";
}

bool IsOneOf(SolveStatus s, std::initializer_list<SolveStatus> allowed) {
  return std::find(allowed.begin(), allowed.end(), s) != allowed.end();
}

/// The recorded closed loop of one scenario, run once per process with `lm`.
struct RecordedRun {
  Scenario scenario;
  Trajectory trajectory;
};

const RecordedRun& Recorded(const std::string& relative_path) {
  static std::map<std::string, std::unique_ptr<RecordedRun>> cache;
  auto& slot = cache[relative_path];
  if (!slot) {
    slot = std::make_unique<RecordedRun>();
    slot->scenario = LoadScenario(testing::SourcePath(relative_path));
    slot->trajectory = RunExperiment(slot->scenario).trajectory;
  }
  return *slot;
}

class Conformance : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    solver_ = MakeRootSolver(GetParam());
    ASSERT_NE(solver_, nullptr) << GetParam();
    if (!solver_->available()) {
      GTEST_SKIP() << GetParam()
                   << " not available: " << solver_->library_version();
    }
  }

  const std::string& name() const { return GetParam(); }
  bool IsNlopt() const { return name().rfind("nlopt-", 0) == 0; }
  bool Wide() const { return solver_->capabilities().Has(Capability::kWideSystems); }

  /// Backend options of a generous budget: none any more, since every
  /// backend counts iterations (not evaluations) against max_iterations.
  BackendOptions Generous(int /*max_iterations*/) const { return {}; }

  /// The tolerance the planted tests ask for. nlopt-lsq minimises ||h||^2,
  /// which squares J's conditioning; its documentation measured failures
  /// at 1e-10 on warm 40x40 sequences and none at 1e-8, so it gets 1e-8.
  double PlantedTolerance() const {
    return name() == "nlopt-lsq" ? 1e-8 : 1e-10;
  }

  /// Checks every solve must pass, whatever its status.
  void CheckReport(const SolveReport& r, ResidualFunction& problem,
                   const Eigen::VectorXd& u, double tolerance) {
    EXPECT_TRUE(u.allFinite()) << u.transpose();
    EXPECT_NE(r.status, SolveStatus::kNotRun);
    EXPECT_GT(r.residual_evaluations, 0) << "the backend never evaluated h";
    EXPECT_GE(r.jacobian_evaluations, 0);
    EXPECT_GE(r.iterations, 0);
    EXPECT_GE(r.solve_time_s, 0.0);
    EXPECT_TRUE(std::isfinite(r.step_norm));
    // The harness's residual, recomputed here independently.
    Eigen::VectorXd h(problem.num_equations());
    const bool ok =
        problem.Evaluate(u.data(), h.data(), nullptr) && h.allFinite();
    if (ok) {
      EXPECT_NEAR(r.residual_norm, h.norm(), 1e-15 + 1e-12 * h.norm());
    } else {
      EXPECT_EQ(r.status, SolveStatus::kEvaluationFailed);
    }
    if (r.status == SolveStatus::kConverged) {
      EXPECT_LE(r.residual_norm, tolerance);
    } else if (ok) {
      // Never a non-converged verdict while ||h|| meets the target, whatever
      // the library said.
      EXPECT_GT(r.residual_norm, tolerance) << ToString(r.status);
    }
    EXPECT_NE(r.stopped_by, StopTest::kNone);
    if (r.status == SolveStatus::kDiverged) {
      EXPECT_EQ(r.step_norm, 0.0) << "a diverged iterate was returned";
    }
  }

  void ExpectSetupRejectsWide(const ProblemSize& size) {
    try {
      solver_->Setup(size, CommonOptions{});
      ADD_FAILURE() << name() << " accepted a wide " << size.num_equations
                    << "x" << size.num_unknowns << " problem";
    } catch (const std::invalid_argument& e) {
      EXPECT_TRUE(Contains(e.what(), "square")) << e.what();
    }
  }

  /// Planted root, m x n: a cold solve from distance 1, then warm-started
  /// solves while the root drifts, then a solve that starts at the solution.
  void RunPlanted(int m, int n) {
    if (m < n && !Wide()) {
      ExpectSetupRejectsWide({n, m});
      return;
    }
    PlantedProblem problem(m, n, /*seed=*/1000u + 17u * m + n);
    CommonOptions common;
    common.residual_tolerance = PlantedTolerance();
    common.step_tolerance = 1e-14;
    common.max_iterations = 200;
    ASSERT_NO_THROW(solver_->Setup({n, m}, common, Generous(200)));

    Eigen::VectorXd u = problem.StartAtDistance(1.0, 7);
    std::mt19937 rng(99);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int solve = 0; solve < 5; ++solve) {
      SCOPED_TRACE("solve " + std::to_string(solve));
      if (solve >= 1 && solve <= 3) {
        Eigen::VectorXd drift(n);
        for (int i = 0; i < n; ++i) drift[i] = normal(rng);
        problem.MoveRoot(0.02 * drift / drift.norm());
      }
      const SolveReport r = solver_->Solve(problem, u);
      CheckReport(r, problem, u, common.residual_tolerance);
      EXPECT_EQ(r.status, SolveStatus::kConverged)
          << ToString(r.status) << " native " << r.native_code << " '"
          << r.native_message << "' ||h|| = " << r.residual_norm << " after "
          << r.iterations << " iterations";
      if (m == n) {
        // sigma_min(J) >= ~0.4 near the root, so ||u - u*|| <= ~3 ||h||.
        EXPECT_LT((u - problem.root()).norm(),
                  10.0 * common.residual_tolerance + 1e-12);
      }
      if (solve == 4 && r.status == SolveStatus::kConverged) {
        EXPECT_LT(r.step_norm, 1e-6);  // started at the solution
      }
      if (r.status == SolveStatus::kConverged && solve == 0 &&
          solver_->capabilities().Has(Capability::kNeedsJacobian)) {
        EXPECT_GT(r.jacobian_evaluations, 0);
      }
    }
  }

  std::unique_ptr<RootSolver> solver_;
};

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

// ---- Herding snapshots ------------------------------------------------------

// The paper's scenarios (and the wide one), recorded once with `lm`. For 36
// samples spread over each run, h(x_k, u, t_k) = 0 is solved to 1e-8.
//
// Not every recorded sample has a root a local method can reach: early in
// the runs the herders are far from the action that realises f* (the
// recorded `lm` run is still saturated at v_max there), and the Exponential
// model switches its gain when a herder crosses the scare radius, so h is
// discontinuous in u and near the switch h = 0 may have no solution at all
// (every backend stalls at the same ||h|| there). So the samples are first
// *certified*: a root with ||h|| <= 1e-10 is searched with lm-adaptive and
// eigen-hybrid (2000 iterations) from the previous certified root and from
// the recorded herders. The backend under test must converge on (nearly)
// every certified sample; on the others it only has to fail cleanly.
struct SnapshotSample {
  int k = 0;
  bool certified = false;
  Eigen::VectorXd root;  // valid when certified
};

std::unique_ptr<HerdingProblem> MakeHerdingProblem(const Scenario& s) {
  return std::make_unique<HerdingProblem>(MakeModelHerd(s), s.num_herders(),
                                          MakeReference(s), s.controller.k_f,
                                          s.controller.jacobian);
}

constexpr int kSnapshotSamples = 36;

const std::vector<SnapshotSample>& CertifiedSamples(const std::string& path) {
  static std::map<std::string, std::vector<SnapshotSample>> cache;
  auto it = cache.find(path);
  if (it != cache.end()) return it->second;
  const RecordedRun& run = Recorded(path);
  const Trajectory& tr = run.trajectory;
  auto problem = MakeHerdingProblem(run.scenario);
  HerdingResidual residual(*problem);
  CommonOptions common;
  common.residual_tolerance = 1e-10;
  common.step_tolerance = 0.0;
  common.max_iterations = 2000;
  std::vector<std::unique_ptr<RootSolver>> certifiers;
  for (const char* name : {"lm-adaptive", "eigen-hybrid"}) {
    auto solver = MakeRootSolverOrThrow(name);
    if (residual.num_equations() < residual.num_unknowns() &&
        !solver->capabilities().Has(Capability::kWideSystems)) {
      continue;
    }
    solver->Setup({residual.num_unknowns(), residual.num_equations()}, common);
    certifiers.push_back(std::move(solver));
  }
  std::vector<SnapshotSample> samples;
  Eigen::VectorXd previous_root;
  for (int j = 0; j < kSnapshotSamples; ++j) {
    SnapshotSample sample;
    sample.k = j * (tr.steps - 1) / (kSnapshotSamples - 1);
    problem->SetSample(tr.evaders.col(sample.k), tr.t[sample.k]);
    std::vector<Eigen::VectorXd> starts = {tr.herders.col(sample.k)};
    if (previous_root.size() > 0) starts.insert(starts.begin(), previous_root);
    for (auto& solver : certifiers) {
      for (const Eigen::VectorXd& start : starts) {
        if (sample.certified) break;
        Eigen::VectorXd u = start;
        if (solver->Solve(residual, u).status == SolveStatus::kConverged) {
          sample.certified = true;
          sample.root = u;
        }
      }
    }
    if (sample.certified) previous_root = sample.root;
    samples.push_back(sample);
  }
  return cache[path] = std::move(samples);
}

TEST_P(Conformance, HerdingSnapshots) {
  const std::vector<std::string> scenarios = {
      "scenarios/paper/table1-inverse.yaml",
      "scenarios/paper/table1-exponential.yaml",
      "scenarios/heterogeneous/wide-6v4.yaml"};
  for (const std::string& path : scenarios) {
    SCOPED_TRACE(path);
    const RecordedRun& run = Recorded(path);
    const Scenario& s = run.scenario;
    if (s.num_herders() > s.num_evaders() && !Wide()) {
      ExpectSetupRejectsWide({2 * s.num_herders(), 2 * s.num_evaders()});
      continue;
    }
    const std::vector<SnapshotSample>& samples = CertifiedSamples(path);
    int certified = 0;
    for (const auto& sample : samples) certified += sample.certified ? 1 : 0;
    // The certification must leave enough samples to mean something.
    ASSERT_GE(certified, kSnapshotSamples / 2) << "certified " << certified;

    auto problem = MakeHerdingProblem(s);
    HerdingResidual residual(*problem);
    CommonOptions common;
    common.residual_tolerance = 1e-8;
    common.step_tolerance = 1e-14;
    common.max_iterations = 200;
    BackendOptions options = Generous(200);
    // `lm` keeps its damping fixed (no step rejection): with the paper's
    // lambda = 0.1 and sigma_min(J_u) ~ 1e-2 here it contracts the error by
    // only lambda / (sigma^2 + lambda) per update and cannot reach 1e-8 in
    // 200 updates; a small lambda makes it the (undamped) Newton method
    // that the warm-started chain needs.
    if (name() == "lm") options.Set("lambda", "1e-6");
    solver_->Setup({problem->action_size(), problem->state_size()}, common,
                   std::move(options));

    int converged = 0, cold_starts = 0;
    std::string misses;
    const Trajectory& tr = run.trajectory;
    Eigen::VectorXd u = tr.herders.col(0);  // the first solve starts cold
    bool previous_ok = true;
    for (std::size_t j = 0; j < samples.size(); ++j) {
      const SnapshotSample& sample = samples[j];
      problem->SetSample(tr.evaders.col(sample.k), tr.t[sample.k]);
      bool cold = j == 0;
      if (!previous_ok && j > 0) {
        // Restart the warm chain from the previous sample's certified root
        // (or, cold, from the recorded herders) so one miss does not cascade.
        cold = !samples[j - 1].certified;
        u = cold ? Eigen::VectorXd(tr.herders.col(sample.k))
                 : samples[j - 1].root;
      }
      if (sample.certified && cold) ++cold_starts;
      const SolveReport r = solver_->Solve(residual, u);
      CheckReport(r, residual, u, common.residual_tolerance);
      previous_ok = r.status == SolveStatus::kConverged;
      if (!sample.certified) continue;  // only a clean failure is required
      if (previous_ok) {
        ++converged;
      } else {
        misses += " k=" + std::to_string(sample.k) + ":" +
                  std::string(ToString(r.status)) + "(" +
                  std::to_string(r.residual_norm) + ")";
      }
    }
    const std::string tag = path.substr(path.rfind('/') + 1);
    RecordProperty(tag, std::to_string(converged) + "/" +
                            std::to_string(certified) + " certified (" +
                            std::to_string(kSnapshotSamples) + " samples, " +
                            std::to_string(cold_starts) + " cold)");
    // (Nearly) every certified sample: a miss is allowed at each cold start
    // (local methods without globalisation, e.g. kinsol, lm with a small
    // lambda, may not reach the root from the recorded herder positions)
    // plus one more: between two samples 0.57 s apart the Exponential
    // model's root can jump across the scare-radius switch, so a warm start
    // from the previous root is not always in the new root's basin.
    EXPECT_GE(converged, certified - cold_starts - 1)
        << name() << ": " << converged << "/" << certified
        << " certified samples converged (" << cold_starts
        << " cold starts); misses:" << misses;
  }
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
TEST_P(Conformance, TableOneExponentialFromThreeMetres) {
  const Scenario s = LoadScenario(
      testing::SourcePath("scenarios/paper/table1-exponential.yaml"));
  auto problem = MakeHerdingProblem(s);
  HerdingResidual residual(*problem);
  Eigen::VectorXd x(2 * s.num_evaders()), u0(2 * s.num_herders());
  for (int j = 0; j < s.num_evaders(); ++j) {
    x[2 * j] = s.evaders[j].position[0];
    x[2 * j + 1] = s.evaders[j].position[1];
  }
  for (int i = 0; i < s.num_herders(); ++i) {
    u0[2 * i] = s.herders[i][0];
    u0[2 * i + 1] = s.herders[i][1];
  }
  problem->SetSample(x, 0.0);
  CommonOptions common;
  common.residual_tolerance = 1e-3;
  common.step_tolerance = 1e-6;
  common.max_iterations = 1000;
  common.profile = SettingsProfile::kWarmStart;
  BackendOptions options;
  if (name() == "lm") options.Set("lambda", "0.1");
  solver_->Setup({residual.num_unknowns(), residual.num_equations()}, common,
                 options);
  Eigen::VectorXd u = u0;
  const SolveReport r = solver_->Solve(residual, u);
  CheckReport(r, residual, u, common.residual_tolerance);
  RecordProperty("table1_exponential_t0",
                 std::string(ToString(r.status)) + " " + StopLabel(r) +
                     " |h|=" + std::to_string(r.residual_norm) +
                     " moved=" + std::to_string((u - u0).norm()));
  // Every herder stays within the herd's neighbourhood (the evaders span
  // about 4 m): no iterate from the plateau is ever returned.
  for (int i = 0; i < s.num_herders(); ++i) {
    EXPECT_LT((u.segment<2>(2 * i) - u0.segment<2>(2 * i)).norm(), 6.0)
        << "herder " << i << " sent to " << u.segment<2>(2 * i).transpose();
  }
  Eigen::VectorXd h0(residual.num_equations());
  ASSERT_TRUE(residual.Evaluate(u0.data(), h0.data(), nullptr));
  EXPECT_LE(r.residual_norm, h0.norm() + 1e-12)
      << ToString(r.status) << " '" << r.native_message << "'";
}

// An iterate the library itself flags as infeasible or diverging is never
// returned (Ipopt's restoration phase ends far away on a problem without a
// root; the controller must not chase that point). Under warm-start Ipopt's
// box u_k +- 1 m bounds that point, which is then a best effort (stalled).
TEST_P(Conformance, FlaggedIterateIsNeverReturned) {
  UnreachableRootProblem problem(3);
  for (SettingsProfile profile :
       {SettingsProfile::kLibraryDefaults, SettingsProfile::kWarmStart}) {
    CommonOptions common;
    common.max_iterations = 200;
    common.profile = profile;
    solver_->Setup({3, 3}, common);
    const Eigen::VectorXd start = problem.Start(8);
    Eigen::VectorXd u = start;
    const SolveReport r = solver_->Solve(problem, u);
    CheckReport(r, problem, u, common.residual_tolerance);
    if (name() == "ipopt" && profile == SettingsProfile::kLibraryDefaults) {
      EXPECT_EQ(r.status, SolveStatus::kDiverged)
          << ToString(r.status) << " '" << r.native_message << "'";
    }
    if (name() == "ipopt" && profile == SettingsProfile::kWarmStart) {
      EXPECT_LE((u - start).lpNorm<Eigen::Infinity>(), 1.0 + 1e-9);
    }
    if (r.status == SolveStatus::kDiverged) {
      EXPECT_EQ(u, start);
    }
  }
}

// KINSOL: five steps at the step bound in a row (MXNEWT_5X) leave an
// improved iterate; `improved_iterate` (the default of both profiles) uses
// it, `failure` treats it as KINSOL documents it (an error: not used).
TEST_P(Conformance, KinsolMaxNewtonStepFiveTimes) {
  if (name() != "kinsol") GTEST_SKIP() << "KINSOL only";
  PlantedProblem problem(6, 6, 54);
  const Eigen::VectorXd start = problem.StartAtDistance(20.0, 11);
  for (const char* handling : {"improved_iterate", "failure"}) {
    SCOPED_TRACE(handling);
    CommonOptions common;
    common.residual_tolerance = 1e-8;
    common.max_iterations = 200;
    BackendOptions options;
    options.Set("max_newton_step", "1");
    options.Set("max_newton_5x", handling);
    solver_->Setup({6, 6}, common, options);
    Eigen::VectorXd u = start;
    const SolveReport r = solver_->Solve(problem, u);
    CheckReport(r, problem, u, common.residual_tolerance);
    ASSERT_EQ(std::string(r.native_message), "KIN_MXNEWT_5X_EXCEEDED");
    Eigen::VectorXd h0(6);
    ASSERT_TRUE(problem.Evaluate(start.data(), h0.data(), nullptr));
    if (std::string(handling) == "improved_iterate") {
      EXPECT_EQ(r.status, SolveStatus::kStalled);
      EXPECT_LT(r.residual_norm, h0.norm());
      EXPECT_GT(r.step_norm, 4.0);  // five steps of length <= 1 were taken
    } else {
      EXPECT_EQ(r.status, SolveStatus::kDiverged);
      EXPECT_EQ(u, start);
    }
  }
}

// A profile changes library settings only, never the problem: no backend
// is bounded under either profile, so a root 3 m from the warm start is
// reachable by the backends that take bounds (they had u_k +- 1 m under
// warm-start once) exactly as by the others.
TEST_P(Conformance, NoProfileBoundsTheUnknowns) {
  if (name() != "nlopt-slsqp" && name() != "nlopt-lsq" && name() != "ipopt") {
    GTEST_SKIP() << "only the backends with a box option";
  }
  PlantedProblem problem(4, 4, 56);
  for (SettingsProfile profile :
       {SettingsProfile::kLibraryDefaults, SettingsProfile::kWarmStart}) {
    SCOPED_TRACE(ToString(profile));
    CommonOptions common;
    common.residual_tolerance = 1e-8;
    common.max_iterations = 200;
    common.profile = profile;
    BackendOptions none;
    solver_->Setup({4, 4}, common, none);
    Eigen::VectorXd u = problem.StartAtDistance(3.0, 13);
    const SolveReport r = solver_->Solve(problem, u);
    CheckReport(r, problem, u, common.residual_tolerance);
    EXPECT_EQ(r.status, SolveStatus::kConverged) << StopLabel(r);
    EXPECT_GT(r.step_norm, 2.0);
  }
}

// KINSOL's MXNEWT_5X iterate is handled by one rule under both profiles.
TEST_P(Conformance, KinsolFiveMaxStepsSameRuleInBothProfiles) {
  if (name() != "kinsol") GTEST_SKIP() << "KINSOL only";
  PlantedProblem problem(6, 6, 54);
  const Eigen::VectorXd start = problem.StartAtDistance(20.0, 11);
  for (SettingsProfile profile :
       {SettingsProfile::kLibraryDefaults, SettingsProfile::kWarmStart}) {
    SCOPED_TRACE(ToString(profile));
    CommonOptions common;
    common.residual_tolerance = 1e-8;
    common.max_iterations = 200;
    common.profile = profile;
    BackendOptions options;
    options.Set("max_newton_step", "1");
    options.Set("max_setup_calls", "1");
    solver_->Setup({6, 6}, common, options);
    Eigen::VectorXd u = start;
    const SolveReport r = solver_->Solve(problem, u);
    CheckReport(r, problem, u, common.residual_tolerance);
    ASSERT_EQ(std::string(r.native_message), "KIN_MXNEWT_5X_EXCEEDED");
    EXPECT_EQ(r.status, SolveStatus::kStalled);
    EXPECT_NE(u, start);
  }
}

// Both profiles set up; every option the warm-start settings use can be set
// explicitly (a scenario may override any of them).
TEST_P(Conformance, ProfilesAndTheirOptions) {
  const std::map<std::string, std::map<std::string, std::string>> knobs = {
      {"ceres",
       {{"initial_trust_region_radius", "1"},
        {"linear_solver", "dense_qr"},
        {"function_tolerance", "1e-15"},
        {"gradient_tolerance", "1e-16"}}},
      {"ceres-tiny",
       {{"initial_trust_region_radius", "1"}, {"function_tolerance", "0"}}},
      {"eigen-hybrid", {{"factor", "0.1"}}},
      {"kinsol",
       {{"max_newton_step", "1"},
        {"max_newton_5x", "improved_iterate"},
        {"max_setup_calls", "1"}}},
      {"ipopt",
       {{"box_half_width", "1"},
        {"mumps_mem_percent", "100"},
        {"nlp_scaling_method", "none"},
        {"infeasible_point", "use_if_bounded"}}},
      {"nlopt-slsqp", {{"box_half_width", "1"}, {"xtol_abs", "1e-6"}}},
      {"nlopt-lsq", {{"box_half_width", "1"}, {"xtol_abs", "1e-6"}}},
      {"lm", {{"stop_on_residual", "true"}}},
  };
  PlantedProblem problem(4, 4, 55);
  for (SettingsProfile profile :
       {SettingsProfile::kLibraryDefaults, SettingsProfile::kWarmStart}) {
    SCOPED_TRACE(ToString(profile));
    CommonOptions common;
    common.residual_tolerance = 1e-8;
    common.max_iterations = 200;
    common.profile = profile;
    BackendOptions options;
    const auto it = knobs.find(name());
    if (it != knobs.end()) {
      for (const auto& [key, value] : it->second) options.Set(key, value);
    }
    ASSERT_NO_THROW(solver_->Setup({4, 4}, common, options));
    Eigen::VectorXd u = problem.StartAtDistance(0.3, 12);
    const SolveReport r = solver_->Solve(problem, u);
    CheckReport(r, problem, u, common.residual_tolerance);
    EXPECT_EQ(r.status, SolveStatus::kConverged) << StopLabel(r);
  }
}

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

TEST_P(Conformance, CapabilitiesAreHonest) {
  EXPECT_EQ(solver_->name(), name());
  EXPECT_FALSE(solver_->library_version().empty());
  const CapabilitySet caps = solver_->capabilities();
  // Only Ipopt (+ MUMPS) is documented as not thread safe.
  EXPECT_EQ(caps.Has(Capability::kThreadSafe), name() != "ipopt");
  // KINSOL and Eigen's hybrj port are square only.
  EXPECT_EQ(caps.Has(Capability::kWideSystems), name() != "kinsol" && name() != "eigen-hybrid");
  if (name() == "lm" || name() == "lm-adaptive") {
    EXPECT_TRUE(caps.Has(Capability::kAllocationFree));
  }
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
  // Documented: bounds for the projected LMs, Ceres, NLopt and Ipopt;
  // least squares for the LMs, both Ceres backends and nlopt-lsq.
  const std::set<std::string> bounded = {"lm",          "lm-adaptive", "ceres",
                                         "nlopt-slsqp", "nlopt-lsq",   "ipopt"};
  const std::set<std::string> tall = {"lm", "lm-adaptive", "ceres",
                                      "ceres-tiny", "nlopt-lsq"};
  EXPECT_EQ(caps.Has(Capability::kBounds), bounded.count(name()) == 1);
  EXPECT_EQ(caps.Has(Capability::kTallSystems), tall.count(name()) == 1);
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

std::string TestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string out = info.param;
  std::replace(out.begin(), out.end(), '-', '_');
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllBackends, Conformance,
                         ::testing::ValuesIn(RegisteredSolverNames()),
                         TestName);

// ---- Registry ---------------------------------------------------------------

TEST(SolverRegistry, EveryNameCreatesASolverOfThatName) {
  ASSERT_FALSE(RegisteredSolverNames().empty());
  for (const std::string& n : RegisteredSolverNames()) {
    auto solver = MakeRootSolver(n);
    ASSERT_NE(solver, nullptr) << n;
    EXPECT_EQ(solver->name(), n);
    EXPECT_FALSE(solver->is_set_up());
    auto again = MakeRootSolverOrThrow(n);
    ASSERT_NE(again, nullptr);
    EXPECT_NE(again.get(), solver.get());  // a fresh instance each time
  }
  for (const char* expected :
       {"lm", "lm-adaptive", "ceres-tiny", "ceres", "nlopt-slsqp", "nlopt-lsq",
        "ipopt", "kinsol", "eigen-hybrid"}) {
    const auto& names = RegisteredSolverNames();
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end())
        << expected;
  }
}

TEST(SolverRegistry, UnknownNameIsRefused) {
  EXPECT_EQ(MakeRootSolver("no-such-solver"), nullptr);
  EXPECT_EQ(MakeRootSolver(""), nullptr);
  try {
    MakeRootSolverOrThrow("no-such-solver");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_TRUE(Contains(what, "no-such-solver")) << what;
    for (const std::string& n : RegisteredSolverNames()) {
      EXPECT_TRUE(Contains(what, n)) << n << " missing from: " << what;
    }
  }
}

}  // namespace
}  // namespace herdbench
