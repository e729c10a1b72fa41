#pragma once

// The names of the comparison's benchmarks and of the counters that the
// suite writes and the report reads: one definition for both, so the two
// cannot drift apart. Names are a contract (docs/benchmarks.md).

#include <string>

namespace herdbench::bench_names {

/// The settings profiles in report order (solver.profile values).
inline const char* const kProfiles[] = {"warm-start", "library-defaults"};

/// closed_loop/<scenario>/implicit/<solver>/<profile>/T:<ms>: Table II.
inline std::string TableII(const std::string& scenario,
                           const std::string& solver,
                           const std::string& profile, int T_ms) {
  return "closed_loop/" + scenario + "/implicit/" + solver + "/" + profile +
         "/T:" + std::to_string(T_ms);
}

/// replay/<scenario>/<solver>/<profile>.
inline std::string Replay(const std::string& scenario,
                          const std::string& solver,
                          const std::string& profile) {
  return "replay/" + scenario + "/" + solver + "/" + profile;
}

/// qp/barrier/<qp-solver>/N:<n>: one barrier certificate per iteration.
inline std::string QpBarrier(const std::string& qp_solver, int robots) {
  return "qp/barrier/" + qp_solver + "/N:" + std::to_string(robots);
}
/// floor/<path>/m:<m>,n:<n>: one h + J_u evaluation and one dense solve of
/// a herd of m evaders and n herders by one linear-algebra path.
inline std::string Floor(const std::string& path, int m, int n) {
  return "floor/" + path + "/m:" + std::to_string(m) + ",n:" +
         std::to_string(n);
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

/// The explicit design's integrators in report order.
inline const char* const kIntegrators[] = {"euler", "rk4", "adaptive"};
/// testset/<solver>/<profile>: the herd-v1 test set (docs/testset.md).
inline std::string TestSet(const std::string& solver,
                           const std::string& profile) {
  return "testset/" + solver + "/" + profile;
}

/// Counter prefix of the share of solves each stopping test ended
/// ("stopped_by:residual", "stopped_by:KIN_LINESEARCH_NONCONV", ...).
inline const char kStoppedByPrefix[] = "stopped_by:";
/// Counter prefix of the share of solves per uniform status
/// ("status:converged", "status:stalled", ...).
inline const char kStatusPrefix[] = "status:";

/// The Robotarium emulation's experiments (scenarios/robotarium/).
inline const char* const kRobotariumExperiments[] = {"fig5a", "fig5b", "fig5c", "fig5d",
                                                     "fig6-time-varying"};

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

}  // namespace herdbench::bench_names
