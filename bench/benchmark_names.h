#pragma once

// The names of the comparison's benchmarks and of the counters that the
// suite writes and the report reads: one definition for both, so the two
// cannot drift apart. Names are a contract (docs/benchmarks.md).

#include <string>

namespace herdbench::bench_names {

/// The settings profiles in report order (solver.profile values).
inline const char* const kProfiles[] = {"warm-start", "library-defaults"};

/// The family prefixes, for readers that select a family by name.
inline constexpr char kClosedLoopFamily[] = "closed_loop/";
inline constexpr char kRobotariumFamily[] = "closed_loop/robotarium/";
inline constexpr char kReplayFamily[] = "replay/";
inline constexpr char kJacobianFamily[] = "jacobian/";
inline constexpr char kScalingFamily[] = "scaling/";
inline constexpr char kDirectFamily[] = "direct/";
inline constexpr char kWrappedFamily[] = "wrapped/";
inline constexpr char kQpBarrierFamily[] = "qp/barrier/";
inline constexpr char kFloorFamily[] = "floor/";
inline constexpr char kMonteCarloFamily[] = "montecarlo/";
inline constexpr char kTestSetFamily[] = "testset/";
inline constexpr char kTrackingFamily[] = "tracking/";

/// tracking/<scenario>/implicit/<solver>/<predictor>/<step_limit>: a Monte
/// Carlo row of the root-tracking grid (the scenario file as written, with
/// the solver, controller.predictor and controller.step_limit set).
inline std::string TrackingImplicit(const std::string& scenario,
                                    const std::string& solver,
                                    const std::string& predictor,
                                    const std::string& step_limit) {
  return kTrackingFamily + scenario + "/implicit/" + solver + "/" + predictor +
         "/" + step_limit;
}
/// tracking/<scenario>/explicit/<integrator>: the explicit anchor, same N.
inline std::string TrackingExplicit(const std::string& scenario,
                                    const std::string& integrator) {
  return kTrackingFamily + scenario + "/explicit/" + integrator;
}
/// tracking/<scenario>/closed_loop/<solver>/<predictor>/<step_limit>: one
/// unperturbed closed loop (Table II's experiment at the file's T) of a
/// grid configuration.
inline std::string TrackingClosedLoop(const std::string& scenario,
                                      const std::string& solver,
                                      const std::string& predictor,
                                      const std::string& step_limit) {
  return kTrackingFamily + scenario + "/closed_loop/" + solver + "/" +
         predictor + "/" + step_limit;
}
/// tracking/robotarium/<experiment>/<solver>/recommended: a Robotarium
/// experiment with the recommended tracked configuration (SuiteConfig),
/// whose backend is <solver>.
inline std::string TrackingRobotarium(const std::string& experiment,
                                      const std::string& solver) {
  return std::string(kTrackingFamily) + "robotarium/" + experiment + "/" +
         solver + "/recommended";
}
/// tracking/replay/<scenario>/<solver>/<step_limit>: the replay's recorded
/// sequence (mid level, warm-start) with every solve under a step limit.
inline std::string TrackingReplay(const std::string& scenario,
                                  const std::string& solver,
                                  const std::string& step_limit) {
  return std::string(kTrackingFamily) + "replay/" + scenario + "/" + solver +
         "/" + step_limit;
}
/// tracking/<scenario>/recommended: scenarios/tracking/<scenario>.yaml.
inline std::string TrackingRecommended(const std::string& scenario) {
  return kTrackingFamily + scenario + "/recommended";
}

/// closed_loop/<scenario>/explicit/<integrator>/T:<ms>.
inline std::string ClosedLoopExplicit(const std::string& scenario,
                                      const std::string& integrator, int T_ms) {
  return kClosedLoopFamily + scenario + "/explicit/" + integrator +
         "/T:" + std::to_string(T_ms);
}

/// closed_loop/<scenario>/implicit/<solver>/T:<ms>: an implicit closed loop
/// outside the comparison, without a profile (Fig. 4's time-varying run).
inline std::string ClosedLoopImplicit(const std::string& scenario,
                                      const std::string& solver, int T_ms) {
  return kClosedLoopFamily + scenario + "/implicit/" + solver +
         "/T:" + std::to_string(T_ms);
}

/// jacobian/<model>/<method>/m:<m>,n:<n>.
inline std::string Jacobian(const std::string& model, const std::string& method,
                            int m, int n) {
  return kJacobianFamily + model + "/" + method + "/m:" + std::to_string(m) +
         ",n:" + std::to_string(n);
}

/// scaling/<solver>/m:<m>,n:<n>.
inline std::string Scaling(const std::string& solver, int m, int n) {
  return kScalingFamily + solver + "/m:" + std::to_string(m) +
         ",n:" + std::to_string(n);
}

/// direct/<backend>/<scenario> and wrapped/<backend>/<scenario>: the same
/// solves through the library itself and through herdbench's wrapper.
inline std::string DirectCall(const std::string& backend,
                              const std::string& scenario) {
  return kDirectFamily + backend + "/" + scenario;
}
inline std::string WrappedCall(const std::string& backend,
                               const std::string& scenario) {
  return kWrappedFamily + backend + "/" + scenario;
}

/// closed_loop/<scenario>/implicit/<solver>/<profile>/T:<ms>: Table II.
inline std::string TableII(const std::string& scenario,
                           const std::string& solver,
                           const std::string& profile, int T_ms) {
  return "closed_loop/" + scenario + "/implicit/" + solver + "/" + profile +
         "/T:" + std::to_string(T_ms);
}

/// replay/<scenario>/<solver>/<profile>/<level> (kAccuracyLevels); an
/// empty level gives the name of files written before the levels.
inline std::string Replay(const std::string& scenario,
                          const std::string& solver,
                          const std::string& profile,
                          const std::string& level) {
  return "replay/" + scenario + "/" + solver + "/" + profile +
         (level.empty() ? "" : "/" + level);
}

/// qp/barrier/<qp-solver>/N:<n>: one barrier certificate per iteration.
inline std::string QpBarrier(const std::string& qp_solver, int robots) {
  return "qp/barrier/" + qp_solver + "/N:" + std::to_string(robots);
}
/// floor/<path>/m:<m>,n:<n>: one h + J_u evaluation and one dense solve of
/// a herd of m evaders and n herders by one linear-algebra path.
inline std::string Floor(const std::string& path, int m, int n) {
  return "floor/" + path + "/m:" + std::to_string(m) +
         ",n:" + std::to_string(n);
}
/// The floor path that only evaluates (no solve): never the floor itself.
inline const char kFloorEvaluationPath[] = "evaluation";
/// montecarlo/<scenario>/implicit/<solver>/<profile>: Monte Carlo closed
/// loops with the comparison's protocol at T = 10 ms.
inline std::string MonteCarloImplicit(const std::string& scenario,
                                      const std::string& solver,
                                      const std::string& profile) {
  return "montecarlo/" + scenario + "/implicit/" + solver + "/" + profile;
}

/// montecarlo/<scenario>/explicit/<integrator>.
inline std::string MonteCarloExplicit(const std::string& scenario,
                                      const std::string& integrator) {
  return "montecarlo/" + scenario + "/explicit/" + integrator;
}

/// A Monte Carlo row at another perturbation radius than the family's
/// default: the row's name + "/perturb:<radius in m>" (e.g. "perturb:0.05").
inline std::string AtPerturbation(const std::string& row_name,
                                  const std::string& radius_text) {
  return row_name + "/perturb:" + radius_text;
}

/// The explicit design's integrators in report order.
inline const char* const kIntegrators[] = {"euler", "rk4", "adaptive"};
/// The accuracy levels of the test set: the convergence test ||h||_2 <=
/// residual_tolerance (m/s) with the step tolerance (m) that keeps it the
/// binding test. "mid" is the comparison's protocol of every other family.
struct AccuracyLevel {
  const char* name;
  double residual_tolerance;
  double step_tolerance;
};
inline constexpr AccuracyLevel kAccuracyLevels[] = {
    {"low", 1e-2, 1e-4}, {"mid", 1e-3, 1e-6}, {"high", 1e-6, 1e-9}};
inline constexpr char kDefaultLevel[] = "mid";

/// testset/<solver>/<profile>/<level>: the herd-v1 test set
/// (docs/testset.md) at one accuracy level.
inline std::string TestSet(const std::string& solver,
                           const std::string& profile,
                           const std::string& level = kDefaultLevel) {
  return "testset/" + solver + "/" + profile + "/" + level;
}

/// Counter prefix of the share of solves each stopping test ended
/// ("stopped_by:residual", "stopped_by:KIN_LINESEARCH_NONCONV", ...).
inline const char kStoppedByPrefix[] = "stopped_by:";
/// Counter prefix of the share of solves per uniform status
/// ("status:converged", "status:stalled", ...).
inline const char kStatusPrefix[] = "status:";

/// The Robotarium emulation's experiments (scenarios/robotarium/).
inline const char* const kRobotariumExperiments[] = {
    "fig5a", "fig5b", "fig5c", "fig5d", "fig6-time-varying"};

/// closed_loop/robotarium/<exp>/explicit/euler/T:33.
inline std::string RobotariumExplicit(const std::string& experiment) {
  return "closed_loop/robotarium/" + experiment + "/explicit/euler/T:33";
}

/// closed_loop/robotarium/<exp>/implicit/<solver>/<profile>/T:33.
inline std::string RobotariumImplicit(const std::string& experiment,
                                      const std::string& solver,
                                      const std::string& profile) {
  return "closed_loop/robotarium/" + experiment + "/implicit/" + solver + "/" +
         profile + "/T:33";
}

/// Context keys "settings:<backend>:<profile>" with "option=value;..."
/// (the backend options each profile runs with).
inline constexpr char kSettingsContextPrefix[] = "settings:";

/// The counters the suite writes and the report reads (docs/benchmarks.md
/// gives their meaning per family); the gate's instruction entries carry
/// kInstructions.
namespace counter {
inline constexpr char kActive[] = "active";
inline constexpr char kApplicable[] = "applicable";
inline constexpr char kBarrierActiveFraction[] = "barrier_active_fraction";
inline constexpr char kChanged[] = "changed";
inline constexpr char kConstraints[] = "constraints";
inline constexpr char kCpuLimitedRuns[] = "cpu_limited_runs";
inline constexpr char kCpuTimePerRun[] = "cpu_time_per_run";
inline constexpr char kDeadlineMisses[] = "deadline_misses";
inline constexpr char kEtaMean[] = "eta_mean";
inline constexpr char kEtaStd[] = "eta_std";
inline constexpr char kFailures[] = "failures";
inline constexpr char kFinalErrorMax[] = "final_error_max";
inline constexpr char kInitialisationTime[] = "initialisation_time";
inline constexpr char kInstructions[] = "instructions";
inline constexpr char kJacobianEvals[] = "jacobian_evals";
inline constexpr char kKMean[] = "k_mean";
inline constexpr char kKStd[] = "k_std";
inline constexpr char kMaxError[] = "max_error";
inline constexpr char kMedianFinalErrorMax[] = "median_final_error_max";
inline constexpr char kMedianKMean[] = "median_k_mean";
inline constexpr char kMedianSettlingTime[] = "median_settling_time";
inline constexpr char kMedianTauMean[] = "median_tau_mean";
/// Root tracking of the implicit design (sim/closed_loop/root_tracking.h): per closed
/// loop and, as medians over the runs, per Monte Carlo row.
inline constexpr char kRootJumpP95[] = "root_jump_p95_m";
inline constexpr char kSaturatedShare[] = "saturated_share";
inline constexpr char kBranchSwitches[] = "branch_switches";
inline constexpr char kMedianRootJumpP95[] = "median_root_jump_p95_m";
inline constexpr char kMedianSaturatedShare[] = "median_saturated_share";
inline constexpr char kMedianBranchSwitches[] = "median_branch_switches";
/// Quality of the returned points (test set and replay): the medians over
/// the unsolved problems of ||h||_2 and ||J_u^T h||_2, over all of
/// ||u - u_start||_2, and the SGM of ||h||_2 (shift 1e-6 m/s).
inline constexpr char kMedianResidualUnsolved[] = "median_residual_unsolved";
inline constexpr char kMedianStationarityUnsolved[] =
    "median_stationarity_unsolved";
inline constexpr char kMedianStepFromStart[] = "median_step_from_start";
inline constexpr char kResidualSgm[] = "residual_sgm";
/// The solves whose quality was measured (replay: one pass) and of them the
/// unconverged.
inline constexpr char kQualitySolves[] = "quality_solves";
inline constexpr char kQualityUnsolved[] = "quality_unsolved";
inline constexpr char kNotApplicable[] = "not_applicable";
inline constexpr char kOutsideArena[] = "outside_arena";
inline constexpr char kQpIterations[] = "qp_iterations";
inline constexpr char kResidualEvals[] = "residual_evals";
inline constexpr char kRuns[] = "runs";
inline constexpr char kSettlingTime[] = "settling_time";
inline constexpr char kSgmIterations[] = "sgm_iterations";
inline constexpr char kTimeLimited[] = "time_limited";
inline constexpr char kSgmTimeS[] = "sgm_time_s";
inline constexpr char kSgmTimeSolvedS[] = "sgm_time_solved_s";
inline constexpr char kSolved[] = "solved";
inline constexpr char kSolverIterations[] = "solver_iterations";
inline constexpr char kSuccess[] = "success";
inline constexpr char kSuccessCiHigh[] = "success_ci_high";
inline constexpr char kSuccessCiLow[] = "success_ci_low";
inline constexpr char kSuccessRate[] = "success_rate";
inline constexpr char kSuccesses[] = "successes";
inline constexpr char kStayedSuccesses[] = "stayed_successes";
inline constexpr char kStayedSuccessRate[] = "stayed_success_rate";
inline constexpr char kStayedCiLow[] = "stayed_ci_low";
inline constexpr char kStayedCiHigh[] = "stayed_ci_high";
/// Monte Carlo runs per failure class: this prefix + the class's name
/// (runs_near_miss, runs_lost_herd, ...; sim/closed_loop/failure_class.h).
inline constexpr char kRunsOfClassPrefix[] = "runs_";
inline constexpr char kTauMean[] = "tau_mean";
inline constexpr char kTauMedian[] = "tau_median";
inline constexpr char kTauSgm[] = "tau_sgm";
inline constexpr char kTooClose[] = "too_close";
inline constexpr char kWheelLimit[] = "wheel_limit";
}  // namespace counter

}  // namespace herdbench::bench_names
