// The conformance suite (tests/solvers/conformance/) for every registered
// backend, plus the cases that need herdbench's scenarios and recorded runs
// or that check what docs/solvers.md documents about named backends.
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

#include <herdbench/control/herding_residual.h>
#include <herdbench/models/herding_problem.h>
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/solvers/penalized_residual.h>
#include <herdbench/solvers/solver_registry.h>
#include <herdbench/tests/solvers/conformance/conformance.h>
#include <herdbench/tests/support/planted_problems.h>
#include "tests/support/test_paths.h"

namespace herdbench {
namespace conformance {
namespace {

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

// ---- Capabilities -----------------------------------------------------------

// What docs/solvers.md says of the built-in backends (the generic check,
// DeclaredCapabilitiesAreWhatSetupAccepts, is in the library).
TEST_P(Conformance, CapabilitiesAreHonest) {
  const CapabilitySet caps = solver_->capabilities();
  // Only Ipopt (+ MUMPS) is documented as not thread safe.
  EXPECT_EQ(caps.Has(Capability::kThreadSafe), name() != "ipopt");
  // KINSOL and Eigen's hybrj port are square only.
  EXPECT_EQ(caps.Has(Capability::kWideSystems), name() != "kinsol" && name() != "eigen-hybrid");
  if (name() == "lm" || name() == "lm-adaptive") {
    EXPECT_TRUE(caps.Has(Capability::kAllocationFree));
  }
  // Documented: bounds for the projected LMs, Ceres, NLopt and Ipopt;
  // least squares for the LMs, both Ceres backends and nlopt-lsq.
  const std::set<std::string> bounded = {"lm",          "lm-adaptive", "ceres",
                                         "nlopt-slsqp", "nlopt-lsq",   "ipopt"};
  const std::set<std::string> tall = {"lm", "lm-adaptive", "ceres",
                                      "ceres-tiny", "nlopt-lsq"};
  EXPECT_EQ(caps.Has(Capability::kBounds), bounded.count(name()) == 1);
  EXPECT_EQ(caps.Has(Capability::kTallSystems), tall.count(name()) == 1);
}

}  // namespace
}  // namespace conformance
}  // namespace herdbench

HERDBENCH_INSTANTIATE_CONFORMANCE(AllBackends, RegisteredSolverNames());

namespace herdbench {
namespace {

using conformance::Contains;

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
