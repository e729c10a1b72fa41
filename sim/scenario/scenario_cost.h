#pragma once

// What one run of a scenario may cost (docs/scenarios.md, "Limits"): the
// checks that refuse, before anything runs, a scenario whose every field is
// within its own range but whose run could not end in reasonable time or
// memory. Internal to the scenario reader (sim/scenario/scenario_file.h is the public
// API).

#include <string>

#include <herdbench/sim/scenario/scenario.h>

namespace herdbench::scenario_reading {

/// The most samples a run may have, the Robotarium initialisation's steps
/// included.
inline constexpr double kMaxSamples = 1e8;
/// The most robots (evaders + herders) a barrier certificate may cover: its
/// dense QP has N (N - 1) / 2 constraints on 2 N velocities per sample.
inline constexpr int kMaxBarrierRobots = 64;
/// Estimated arithmetic operations of one sample, and of the whole run
/// (EstimatedSampleWork); refused above these.
inline constexpr double kMaxSampleWork = 1e10;
inline constexpr double kMaxRunWork = 1e13;

/// Samples the run steps through: duration / T, plus round(
/// robot.initialisation_timeout / T) for unicycle robots with
/// robot.initialise (the initialisation may take that many steps).
double TotalSteps(const Scenario& s);

/// An upper estimate of the arithmetic operations of one sample, with
/// m evaders, n herders and N = m + n robots: the implicit design
/// k_max (2n)^2 (2m + 2n) (k_max iterations, each a dense 2m x 2n Jacobian
/// product and a 2n x 2n solve), the explicit design E (2m)^2 (2m + 2n)
/// (E = 1 for euler, 4 for rk4, 6 for one adaptive step); a barrier
/// certificate adds 2 N^3 (N - 1) (its dense QP).
double EstimatedSampleWork(const Scenario& s);

/// Throws ScenarioError (file `source`) when TotalSteps exceeds kMaxSamples
/// (field robot.initialisation_timeout; duration / T alone is checked with
/// `duration`), a certificate covers more than kMaxBarrierRobots robots
/// (field barrier), or the estimated work of one sample or of the run is
/// above its limit (field solver.k_max for the implicit design, duration
/// for the explicit one).
void CheckRunCost(const Scenario& s, const std::string& source);

}  // namespace herdbench::scenario_reading
