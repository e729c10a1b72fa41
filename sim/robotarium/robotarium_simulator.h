#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include <herdbench/control/controller.h>
#include <herdbench/models/herd.h>
#include <herdbench/models/reference.h>
#include <herdbench/sim/closed_loop/closed_loop_simulator.h>
#include <herdbench/sim/closed_loop/trajectory.h>
#include <herdbench/sim/scenario/scenario.h>

namespace herdbench {

/// The Robotarium's checks that failed (counted, not raised), as the
/// platform counts them (robot.count_outside, robot.count_collisions: per
/// robot or pair in each sample, or per sample).
struct RobotariumChecks {
  long outside_arena = 0;  ///< robots (or samples) outside the arena
  /// pairs (or samples) at most robot.collision_distance apart
  long too_close = 0;
  long wheel_limit =
      0;  ///< some wheel command above its limit (before saturation)
};

/// What a robot experiment adds to the run's metrics (summary.json).
struct RobotRunReport {
  bool used = false;        ///< the run went through RunRobotLoop
  RobotariumChecks checks;  ///< samples 0..steps-1 of the experiment
  RobotariumChecks
      initialisation_checks;  ///< samples of the initialisation phase
  /// Share of experiment samples in which a barrier certificate changed the
  /// command (0 when no certificate runs).
  double barrier_active_fraction = 0.0;
  long barrier_active_samples = 0;
  long barrier_failures = 0;  ///< samples with a certificate QP not solved
  double initialisation_time_s =
      0.0;  ///< simulated time to reach the start poses
  bool initialisation_reached = true;  ///< false: timed out
  /// How far the initialisation left the robots from their start poses:
  /// the largest distance (m) and the largest heading error (rad, wrapped)
  /// over the robots; empty without an initialisation (the robots then
  /// start exactly there). Tightened by robot.position_tolerance and
  /// robot.heading_tolerance.
  std::optional<double> initialisation_error_m;
  std::optional<double> initialisation_heading_error_rad;
  /// Largest |wheel speed| applied (after saturation), rad/s; 0 for points.
  double max_applied_wheel_speed = 0.0;
  /// Smallest distance between two robots over the experiment's samples (m).
  double min_pair_distance = 0.0;
};

/// "checks outside=.. too_close=.. wheel=.. barrier=..% init=..s" for the
/// one-line summary.
std::string FormatRobotLine(const RobotRunReport& report);

/// True when a scenario needs RunRobotLoop (unicycle robots, an arena or a
/// barrier certificate); the others run the reference protocol's loop.
bool NeedsRobotLoop(const Scenario& scenario);

/// The Robotarium emulation's closed loop (docs/robotarium_emulation.md).
/// Every agent is a robot, evaders 0..m-1 then herders. Initialisation
/// (unicycle robots with robot.initialise): the robots start at poses drawn
/// from the scenario's seed and are driven to their start poses (x0, u0,
/// heading robot.start_heading) by the waypoint controller, through the
/// certificates; the experiment clock starts when all are there (or at the
/// timeout). Then at sample k:
///   1. read poses -> x_k, u_k; herders v = controller(x_k, u_k, t_k);
///   2. evaders f = sat(f_plant(x_k, u_k)), herders sat(v), both at v_max;
///   3. arena on: clip each velocity component so the next position stays
///      within +-margin_x, +-margin_y;
///   4. single-integrator certificate on all robots;
///   5. unicycle robots: single-integrator -> unicycle mapping, unicycle
///      certificate, the checks, wheel saturation, one Euler step at T;
///      point robots: the checks (no wheels), position += T velocity.
/// The observer gets every sample with headings and applied (v, omega)
/// (unicycle robots). T is the controller's (Controller::sample_time()),
/// which must equal scenario.T (the scenario also sets the number of
/// samples and the initialisation's steps). Throws std::invalid_argument
/// when they differ or when a certificate cannot be built.
ClosedLoopOutcome RunRobotLoop(Controller& controller, const Herd& plant,
                               const Reference& reference,
                               const Eigen::VectorXd& x0,
                               const Eigen::VectorXd& u0,
                               const Scenario& scenario,
                               ClosedLoopObserver& observer,
                               RobotRunReport* report);

/// The same, recording the whole trajectory in memory (headings and
/// unicycle commands are not kept).
Trajectory SimulateRobotLoop(Controller& controller, const Herd& plant,
                             const Reference& reference,
                             const Eigen::VectorXd& x0,
                             const Eigen::VectorXd& u0,
                             const Scenario& scenario, RobotRunReport* report);

}  // namespace herdbench
