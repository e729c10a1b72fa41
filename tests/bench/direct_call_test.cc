// The wrapper-overhead family compares the same algorithm doing the same
// work (bench/suite/direct_call.h): for every library backend built in, the
// direct half (the library called directly) and the wrapped half
// (RootSolver::Solve) solve the family's workload (every 10th sample of
// table1-inverse's reference run, in order, warm-started from the recorded
// u) and must take the same iterations and evaluations per solve and end at
// the same u. A direct adapter whose configuration drifts from its
// backend's (an option, a stopping rule, the iteration count) fails here.

#include "bench/suite/direct_call.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bench/suite/benchmark_suite.h"
#include "bench/suite/direct_call_workload.h"
#include <herdbench/control/herding_residual.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::bench {

// gtest prints the parameter by its name (found by argument-dependent
// lookup).
void PrintTo(const DirectCallBackend& backend, std::ostream* os) {
  *os << backend.name;
}

namespace {

/// Largest componentwise difference allowed between the two halves' u (m).
/// Both run the same floating-point operations in the same order; the
/// bound only leaves room for a compiler that contracts differently in the
/// two translation units. The solves' own resolution is the residual
/// tolerance (1e-3 m/s) and epsilon (1e-6 m), orders of magnitude coarser.
constexpr double kUTolerance = 1e-12;

/// Per-solve record of one half.
struct Solve {
  int iterations = 0;
  int residual_evaluations = 0;
  int jacobian_evaluations = 0;
  Eigen::VectorXd u;
};

/// Solves of the workload's first `count` samples; Ipopt's solves (exact
/// Hessian by differences, a factorization per iteration) are the slowest,
/// so it gets a shorter prefix.
int SampleCount(const std::string& backend, const DirectCallWorkload& w) {
  const int count = backend == "ipopt" ? 20 : 200;
  return std::min<int>(count, static_cast<int>(w.samples.size()));
}

std::vector<Solve> RunWrapped(RootSolver& solver, DirectCallWorkload& w,
                              int count) {
  HerdingResidual residual(*w.problem);
  solver.ResetWarmState();
  std::vector<Solve> solves;
  for (int k = 0; k < count; ++k) {
    const RecordedSample& s = *w.samples[k];
    w.problem->SetSample(s.x, s.t);
    Solve solve;
    solve.u = s.u;
    const SolveReport report = solver.Solve(residual, solve.u);
    solve.iterations = report.iterations;
    solve.residual_evaluations = report.residual_evaluations;
    solve.jacobian_evaluations = report.jacobian_evaluations;
    solves.push_back(solve);
  }
  return solves;
}

std::vector<Solve> RunDirect(DirectCall& direct, DirectCallWorkload& w,
                             int count) {
  std::vector<Solve> solves;
  for (int k = 0; k < count; ++k) {
    const RecordedSample& s = *w.samples[k];
    w.problem->SetSample(s.x, s.t);
    Solve solve;
    solve.u = s.u;
    SolveReport report;
    direct.Solve(solve.u, report);
    solve.iterations = report.iterations;
    solve.residual_evaluations = report.residual_evaluations;
    solve.jacobian_evaluations = report.jacobian_evaluations;
    solves.push_back(solve);
  }
  return solves;
}

class DirectCallTest : public ::testing::TestWithParam<DirectCallBackend> {};

TEST_P(DirectCallTest, DirectAndWrappedDoTheSameWork) {
  const DirectCallBackend& backend = GetParam();
  const std::unique_ptr<RootSolver> solver =
      MakeRootSolverOrThrow(backend.name);
  DirectCallWorkload w = LoadDirectCallWorkload(SuiteConfig{}.iteration_cap);
  HerdingResidual residual(*w.problem);
  const std::unique_ptr<DirectCall> direct =
      DirectCall::Make(*backend.descriptor, residual, w.common);
  // The direct half exists exactly when the backend is built in.
  ASSERT_EQ(direct != nullptr, solver->available()) << backend.name;
  if (!direct) GTEST_SKIP() << backend.name << " is not built in";
  ASSERT_EQ(w.common.profile, SettingsProfile::kWarmStart);
  solver->Setup({w.problem->action_size(), w.problem->state_size()}, w.common,
                BackendOptions());

  const int count = SampleCount(backend.name, w);
  const std::vector<Solve> wrapped = RunWrapped(*solver, w, count);
  const std::vector<Solve> direct_solves = RunDirect(*direct, w, count);
  ASSERT_EQ(wrapped.size(), direct_solves.size());
  int total_iterations = 0;
  double max_du = 0;
  for (int k = 0; k < count; ++k) {
    const Solve& a = wrapped[k];
    const Solve& b = direct_solves[k];
    SCOPED_TRACE(std::string(backend.name) + ", solve " + std::to_string(k));
    EXPECT_EQ(b.iterations, a.iterations);
    EXPECT_EQ(b.residual_evaluations, a.residual_evaluations);
    EXPECT_EQ(b.jacobian_evaluations, a.jacobian_evaluations);
    const double du = (b.u - a.u).lpNorm<Eigen::Infinity>();
    EXPECT_LE(du, kUTolerance);
    max_du = std::max(max_du, du);
    total_iterations += a.iterations;
  }
  // A workload that needs no iteration would compare nothing.
  EXPECT_GE(total_iterations, count);
  RecordProperty("solves", count);
  RecordProperty("iterations", total_iterations);
  char max_du_text[32];
  std::snprintf(max_du_text, sizeof max_du_text, "%.3g", max_du);
  RecordProperty("max_du", max_du_text);
}

INSTANTIATE_TEST_SUITE_P(
    LibraryBackends, DirectCallTest, ::testing::ValuesIn(DirectCallBackends()),
    [](const ::testing::TestParamInfo<DirectCallBackend>& info) {
      std::string name = info.param.name;
      std::replace(name.begin(), name.end(), '-', '_');
      return name;
    });

}  // namespace
}  // namespace herdbench::bench
