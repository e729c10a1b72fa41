#pragma once

// The inputs the per-solve benchmark families share, built once and cached:
// the recorded sequence of a reference closed-loop run (replay, direct/
// wrapped) and seeded random herds with a known root (scaling).

#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <herdbench/models/herding_problem.h>
#include <herdbench/sim/scenario/scenario.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/solvers/root_solver.h>
#include <herdbench/solvers/solver_options.h>

namespace herdbench::bench {

/// One control sample of a recorded run: the state, the herder positions
/// the controller started from (the warm start) and the time.
struct RecordedSample {
  Eigen::VectorXd x, u;
  double t = 0.0;
};

/// The reference run of a scenario: implicit `lm` exactly as the scenario
/// file says (the paper's protocol, k_max = 20), recorded sample by sample.
struct ReferenceSequence {
  Scenario scenario;
  std::vector<RecordedSample> samples;
};

/// Loads scenarios/paper/<stem>.yaml, runs the reference closed loop once
/// and caches the result (not thread safe; the suite runs single threaded).
/// Throws ScenarioError when the file does not load.
const ReferenceSequence& GetReferenceSequence(const std::string& stem);

/// The controller's model of the scenario as a HerdingProblem (plant model,
/// reference and K_f as in the file, analytic Jacobian).
std::unique_ptr<HerdingProblem> MakeScenarioProblem(const Scenario& scenario);

/// Solver options of the per-solve families: the scenario's tolerances and
/// epsilon, the iteration budget replaced by `iteration_cap` (k_max removed).
CommonOptions PerSolveOptions(const Scenario& scenario, int iteration_cap);

/// Why `solver` cannot run a herd of m evaders and n herders
/// (RootSolver::CannotSolve for that herd's system), or "" when it can. The
/// families report a non-empty reason with SkipWithError.
/// The scenario at `path` (scenarios/ name or file) with `overrides`, ready
/// to run as one benchmark: nullopt after state.SkipWithError when it does
/// not load or its implicit solver cannot take the herd (CannotRunReason).
std::optional<Scenario> LoadRunnableScenario(
    benchmark::State& state, const std::string& path,
    const std::vector<ScenarioOverride>& overrides);

std::string CannotRunReason(const RootSolver& solver, int num_evaders,
                            int num_herders);

/// A seeded random herd whose root u* is known by construction.
///
/// m Inverse evaders (gamma = 1) on a jittered grid of 3 m spacing; n
/// herders, herder i 0.8-1.2 m from evader (i mod m) (the extra herders of a
/// wide herd on the far side of the same evader): that is u*. The static reference is
/// x* = x + f(x, u*) / K_f (K_f = 0.25), so f*(x) = f(x, u*) and
/// h(x, u*) = 0. The start is u* + 0.1 m * (random unit vector per herder):
/// a root exists near the start, at 0.1 sqrt(n) m in ||.||_2.
struct RandomHerdProblem {
  std::unique_ptr<HerdingProblem> problem;  ///< SetSample already done
  Eigen::VectorXd root, start;
};

RandomHerdProblem MakeRandomHerdProblem(int num_evaders, int num_herders,
                                        std::uint32_t seed);

}  // namespace herdbench::bench
