// Solve() must not touch the heap for the backends documented as
// allocation-free (lm, lm-adaptive, ceres-tiny at its compile-time sizes),
// neither on planted problems nor on herding snapshots; and the allocation
// counter itself must see allocations (also inside shared libraries), so
// these tests can fail.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <herdbench/control/herding_residual.h>
#include <herdbench/models/herding_problem.h>
#include <herdbench/models/static_reference.h>
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/solvers/solver_registry.h>
#include "tests/support/allocation_counter.h"
#include <herdbench/tests/support/planted_problems.h>
#include "tests/support/test_paths.h"

namespace herdbench {
namespace {

using testing::AllocationCounter;
using testing::AllocationCountingAvailable;
using testing::PlantedProblem;

// Escapes pointers so the compiler cannot elide a new/delete pair.
void* volatile g_sink = nullptr;

#define SKIP_WITHOUT_COUNTING()                                          \
  do {                                                                   \
    if (!AllocationCountingAvailable()) {                                \
      GTEST_SKIP() << "allocation counting is off (sanitizer build)";    \
    }                                                                    \
  } while (false)

TEST(AllocationCounter, SeesAllocations) {
  SKIP_WITHOUT_COUNTING();
  long empty = -1, vector = -1, eigen = -1, c_heap = -1;
  {
    AllocationCounter counter;
    counter.Stop();
    empty = counter.count();
  }
  {
    AllocationCounter counter;
    auto* v = new std::vector<double>(100);
    g_sink = v->data();
    delete v;
    counter.Stop();
    vector = counter.count();
  }
  {
    AllocationCounter counter;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(64);
    g_sink = x.data();
    counter.Stop();
    eigen = counter.count();
  }
  {
    AllocationCounter counter;
    // strdup allocates inside libc.so, calloc/realloc through our wrappers.
    char* s = strdup("herdbench");
    g_sink = s;
    void* c = std::calloc(4, 8);
    g_sink = c;
    c = std::realloc(c, 64);
    g_sink = c;
    counter.Stop();
    c_heap = counter.count();
    std::free(c);
    std::free(s);
  }
  EXPECT_EQ(empty, 0);
  EXPECT_EQ(vector, 2);  // the vector object and its buffer
  EXPECT_EQ(eigen, 1);
  EXPECT_EQ(c_heap, 3);
  // Outside a scope nothing is counted, and a new scope starts from zero.
  AllocationCounter after;
  EXPECT_EQ(after.count(), 0);
}

/// Solves once uncounted (warm-up: first-touch effects, the warm start), then
/// `counted` more times with the root drifting and counts allocations.
struct CountedSolves {
  long allocations = 0;
  int converged = 0;
  int evaluations = 0;
};

CountedSolves SolvePlanted(RootSolver& solver, PlantedProblem& problem,
                           int counted) {
  CountedSolves out;
  Eigen::VectorXd u = problem.StartAtDistance(0.5, 3);
  solver.Solve(problem, u);
  const Eigen::VectorXd drift =
      0.01 * PlantedProblem(problem.num_equations(), problem.num_unknowns(), 5)
                 .root()
                 .normalized();
  for (int i = 0; i < counted; ++i) {
    problem.MoveRoot(drift);
    AllocationCounter counter;
    const SolveReport r = solver.Solve(problem, u);
    counter.Stop();
    out.allocations += counter.count();
    out.converged += r.status == SolveStatus::kConverged ? 1 : 0;
    out.evaluations += r.residual_evaluations;
  }
  return out;
}

std::unique_ptr<RootSolver> SetUpSolver(const std::string& name, int m, int n,
                                        int max_iterations = 100) {
  auto solver = MakeRootSolverOrThrow(name);
  if (!solver->available()) return nullptr;
  CommonOptions common;
  common.residual_tolerance = 1e-10;
  common.step_tolerance = 1e-14;
  common.max_iterations = max_iterations;
  solver->Setup({n, m}, common);
  return solver;
}

struct Size {
  int m, n;
};

void ExpectAllocationFreePlanted(const std::string& name,
                                 std::vector<Size> sizes) {
  for (const Size& size : sizes) {
    SCOPED_TRACE(name + " " + std::to_string(size.m) + "x" +
                 std::to_string(size.n));
    auto solver = SetUpSolver(name, size.m, size.n);
    ASSERT_NE(solver, nullptr);
    EXPECT_TRUE(solver->capabilities().Has(Capability::kAllocationFree));
    PlantedProblem problem(size.m, size.n, 77u + size.n);
    const CountedSolves c = SolvePlanted(*solver, problem, 3);
    EXPECT_EQ(c.allocations, 0);
    EXPECT_EQ(c.converged, 3);
    EXPECT_GT(c.evaluations, 0);
  }
}

TEST(AllocationFree, LmPlanted) {
  SKIP_WITHOUT_COUNTING();
  ExpectAllocationFreePlanted("lm", {{10, 10}, {6, 6}, {100, 100}, {10, 20}});
}

TEST(AllocationFree, LmAdaptivePlanted) {
  SKIP_WITHOUT_COUNTING();
  ExpectAllocationFreePlanted("lm-adaptive",
                              {{10, 10}, {6, 6}, {100, 100}, {10, 20}});
}

TEST(AllocationFree, CeresTinyPlantedAtThePapersSizes) {
  SKIP_WITHOUT_COUNTING();
  auto probe = MakeRootSolverOrThrow("ceres-tiny");
  if (!probe->available()) GTEST_SKIP() << probe->library_version();
  // 10x10 (5 vs 5, Table I) and 6x6 (3 vs 3): compile-time-size TinySolvers.
  ExpectAllocationFreePlanted("ceres-tiny", {{10, 10}, {6, 6}});
}

TEST(AllocationFree, CeresTinyDynamicSizesSayTheyAllocate) {
  auto solver = SetUpSolver("ceres-tiny", 12, 12);
  if (!solver) GTEST_SKIP() << "ceres-tiny not available";
  EXPECT_FALSE(solver->capabilities().Has(Capability::kAllocationFree));
}

// ---- Herding snapshots ------------------------------------------------------

/// Herding problem of a scenario at its initial state, plus a second sample
/// with the evaders moved a little (the next control sample).
struct HerdingSnapshot {
  std::unique_ptr<HerdingProblem> problem;
  Eigen::VectorXd x0, x1, u0;
};

HerdingSnapshot FromScenario(const std::string& relative_path) {
  const Scenario s = LoadScenario(testing::SourcePath(relative_path));
  HerdingSnapshot snap;
  snap.problem = std::make_unique<HerdingProblem>(
      MakeModelHerd(s), s.num_herders(), MakeReference(s), s.controller.k_f,
      s.controller.jacobian);
  const Experiment e = Experiment::Build(s);
  snap.x0 = e.x0;
  snap.u0 = e.u0;
  snap.x1 = e.x0 + Eigen::VectorXd::Constant(e.x0.size(), 0.002);
  return snap;
}

/// 3 Inverse evaders vs 3 herders (6x6), built by hand.
HerdingSnapshot ThreeVersusThree() {
  HerdingSnapshot snap;
  auto reference = std::make_shared<StaticReference>(
      std::vector<double>{1.3, 0.5, -1.5, -0.9, -0.8, 1.1});
  snap.problem = std::make_unique<HerdingProblem>(
      Herd({EvaderParameters{}, EvaderParameters{}, EvaderParameters{}}), 3,
      reference, 0.25);
  snap.x0.resize(6);
  snap.x0 << 2.1, 0.7, -0.8, -1.4, -1.3, 1.8;
  snap.u0.resize(6);
  snap.u0 << -3.0, 0.0, 0.0, -3.0, 3.0, 0.0;
  snap.x1 = snap.x0 + Eigen::VectorXd::Constant(6, 0.002);
  return snap;
}

void ExpectAllocationFreeHerding(const std::string& name,
                                 HerdingSnapshot snap) {
  SCOPED_TRACE(name);
  HerdingProblem& problem = *snap.problem;
  HerdingResidual residual(problem);
  auto solver = MakeRootSolverOrThrow(name);
  if (!solver->available()) GTEST_SKIP() << solver->library_version();
  CommonOptions common;
  common.residual_tolerance = 1e-8;
  common.step_tolerance = 1e-14;
  common.max_iterations = 100;
  solver->Setup({problem.action_size(), problem.state_size()}, common);
  EXPECT_TRUE(solver->capabilities().Has(Capability::kAllocationFree));

  // The residual adapter itself.
  Eigen::VectorXd h(problem.state_size());
  Eigen::MatrixXd J(problem.state_size(), problem.action_size());
  problem.SetSample(snap.x0, 0.0);
  long adapter = 0;
  {
    AllocationCounter counter;
    residual.Evaluate(snap.u0.data(), h.data(), J.data());
    residual.Evaluate(snap.u0.data(), nullptr, J.data());
    residual.Evaluate(snap.u0.data(), h.data(), nullptr);
    counter.Stop();
    adapter = counter.count();
  }
  EXPECT_EQ(adapter, 0) << "HerdingResidual::Evaluate allocates";

  Eigen::VectorXd u = snap.u0;
  solver->Solve(residual, u);  // warm-up, uncounted
  problem.SetSample(snap.x1, 0.01);
  AllocationCounter counter;
  const SolveReport r = solver->Solve(residual, u);
  counter.Stop();
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(r.residual_evaluations, 0);
  EXPECT_TRUE(u.allFinite());
}

TEST(AllocationFree, LmHerding) {
  SKIP_WITHOUT_COUNTING();
  ExpectAllocationFreeHerding("lm",
                              FromScenario("scenarios/paper/table1-inverse.yaml"));
  ExpectAllocationFreeHerding("lm", ThreeVersusThree());
  ExpectAllocationFreeHerding(
      "lm", FromScenario("scenarios/heterogeneous/wide-6v4.yaml"));
}

TEST(AllocationFree, LmAdaptiveHerding) {
  SKIP_WITHOUT_COUNTING();
  ExpectAllocationFreeHerding("lm-adaptive",
                              FromScenario("scenarios/paper/table1-inverse.yaml"));
  ExpectAllocationFreeHerding(
      "lm-adaptive", FromScenario("scenarios/paper/table1-exponential.yaml"));
  ExpectAllocationFreeHerding(
      "lm-adaptive", FromScenario("scenarios/heterogeneous/wide-6v4.yaml"));
}

TEST(AllocationFree, CeresTinyHerding) {
  SKIP_WITHOUT_COUNTING();
  ExpectAllocationFreeHerding("ceres-tiny",
                              FromScenario("scenarios/paper/table1-inverse.yaml"));
  ExpectAllocationFreeHerding(
      "ceres-tiny", FromScenario("scenarios/paper/table1-exponential.yaml"));
  ExpectAllocationFreeHerding("ceres-tiny", ThreeVersusThree());
}

// The counter sees allocations made inside a shared library: ceres::Solve
// (libceres.so) is documented to allocate on every solve.
TEST(AllocationCounter, SeesAllocationsInsideSharedLibraries) {
  SKIP_WITHOUT_COUNTING();
  auto solver = SetUpSolver("ceres", 10, 10);
  if (!solver) GTEST_SKIP() << "ceres not available";
  EXPECT_FALSE(solver->capabilities().Has(Capability::kAllocationFree));
  PlantedProblem problem(10, 10, 5);
  const CountedSolves c = SolvePlanted(*solver, problem, 2);
  EXPECT_GT(c.allocations, 10);
  EXPECT_EQ(c.converged, 2);
}

}  // namespace
}  // namespace herdbench
