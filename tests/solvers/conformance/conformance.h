#pragma once

// The RootSolver conformance cases (docs/solvers.md), as a GoogleTest
// library any backend can be run through: herdbench's own suite instantiates
// them for every registered backend (tests/solvers/conformance_test.cc), a
// project using the installed package for its own (herdbench::conformance;
// tests/install/consumer). Each case checks the harness's recomputed
// residual_norm against the tolerance, the uniform status, that u stays
// finite and that the evaluation counts are sensible, on planted-root and
// pathological problems (tests/support/planted_problems.h) only.
//
// Use: after registering the backend (RegisterRootSolver),
//   HERDBENCH_INSTANTIATE_CONFORMANCE(MyBackends,
//                                     std::vector<std::string>{"my-newton"});
// in one test source linked with herdbench::conformance and GTest's main.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include <herdbench/solvers/solver_registry.h>
#include <herdbench/tests/support/planted_problems.h>

namespace herdbench::conformance {

using herdbench::testing::FailingProblem;
using herdbench::testing::NearSingularProblem;
using herdbench::testing::PlantedProblem;
using herdbench::testing::SingularAtRootProblem;
using herdbench::testing::UnreachableRootProblem;

inline bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// The refusal's prose, or "" when the solver takes the size.
inline std::string Refusal(const RootSolver& solver, const ProblemSize& size) {
  const auto refusal = solver.CannotSolve(size);
  return refusal ? refusal->Message() : "";
}

inline bool IsOneOf(SolveStatus s, std::initializer_list<SolveStatus> allowed) {
  return std::find(allowed.begin(), allowed.end(), s) != allowed.end();
}

/// The fixture: one registered backend per parameter (its registry name).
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
  bool Wide() const {
    return solver_->capabilities().Has(Capability::kWideSystems);
  }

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

/// The parameter's name as a test name ("lm-adaptive" -> "lm_adaptive").
inline std::string TestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string out = info.param;
  std::replace(out.begin(), out.end(), '-', '_');
  return out;
}

/// Defined with the cases: referencing it links them into the test binary
/// (a static library's object is only linked when something uses it).
int LinkConformanceCases();

}  // namespace herdbench::conformance

/// Runs every conformance case on each registry name in `names` (a
/// container of std::string, evaluated when the tests are listed), as
/// <prefix>/Conformance.<case>/<name>. Use at global namespace scope.
#define HERDBENCH_INSTANTIATE_CONFORMANCE(prefix, names)                      \
  namespace herdbench::conformance {                                          \
  INSTANTIATE_TEST_SUITE_P(prefix, Conformance, ::testing::ValuesIn(names),   \
                           TestName);                                         \
  [[maybe_unused]] static const int linked_##prefix = LinkConformanceCases(); \
  }                                                                           \
  static_assert(true, "")
