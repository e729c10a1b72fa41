#pragma once

#include <string>

#include <herdbench/control/unicycle_mapping.h>
#include <herdbench/sim/scenario/scenario_choices.h>

namespace herdbench {

/// Sensing and actuation noise of the robot loop (section robot.noise),
/// Gaussian with these standard deviations, drawn from the scenario's seed:
/// on the poses every controller, certificate and mapping computes from
/// (the measured poses), and on each applied wheel speed. The robots move
/// by their true poses. All zero: no noise (the default).
struct RobotNoise {
  double position_sd = 0.0;  ///< m, each coordinate
  double heading_sd = 0.0;   ///< rad
  double wheel_sd = 0.0;     ///< rad/s, each wheel
  bool any() const { return position_sd > 0 || heading_sd > 0 || wheel_sd > 0; }
};

/// The robots the agents are (scenario section `robot`, docs/scenarios.md).
/// The default is the point-mass world of the paper's simulations: every
/// agent a single integrator whose velocity is applied directly.
struct ScenarioRobot {
  RobotModel model = RobotModel::kSingleIntegrator;
  /// Whose conventions the emulation follows; the defaults below are
  /// robotarium-matlab's (sim/scenario/robot_platform.h), and choosing a
  /// platform sets every field it names before the file's own fields.
  RobotPlatform platform = RobotPlatform::kRobotariumMatlab;
  /// unicycle: how a single-integrator velocity becomes (v, omega).
  SiToUnicycleMethod mapping = SiToUnicycleMethod::kProjection;
  double linear_gain = 1.0;                       ///< projection: k_v
  double angular_limit = 3.14159265358979323846;  ///< projection: omega_lim
  double projection_distance = 0.05;              ///< near-identity: d (m)
  /// GRITSBot X (the Robotarium's robot).
  double diameter = 0.11;         ///< m
  double wheel_radius = 0.016;    ///< m
  double axle_length = 0.105;     ///< m (the wheel base)
  double max_wheel_speed = 12.5;  ///< rad/s
  /// The "too close" check: two robots whose points collision_offset ahead
  /// of their axle centres are at most collision_distance apart.
  double collision_distance = 0.11;  ///< m
  double collision_offset = 0.0;     ///< m
  CheckCounting count_collisions = CheckCounting::kPerOccurrence;
  /// The "outside the arena" check, counted per robot or per sample.
  CheckCounting count_outside = CheckCounting::kPerOccurrence;
  RobotNoise noise;
  /// Heading every robot has at its start pose (rad).
  double start_heading = 0.0;
  /// Initialisation: the robots start at seeded random poses in the arena and
  /// are driven to their start poses before the clock starts.
  bool initialise = true;
  double position_tolerance = 0.05;       ///< m
  double heading_tolerance = 0.05;        ///< rad
  double initialisation_timeout = 120.0;  ///< s of simulated time

  bool unicycle() const { return model == RobotModel::kUnicycle; }
};

/// The arena (section `arena`): the area the robots must stay in and the
/// inner box whose velocity clipping keeps them there.
struct ScenarioArena {
  bool enabled = false;
  double half_width = 1.6;   ///< x in [-half_width, half_width] (m)
  double half_height = 1.0;  ///< y in [-half_height, half_height] (m)
  double margin_x = 1.5;  ///< clip so the next x stays in [-margin_x, margin_x]
  double margin_y = 0.9;  ///< likewise for y
};

/// Collision-avoiding barrier certificates (section `barrier`).
struct ScenarioBarrier {
  bool enabled = false;
  /// Which certificates run: the single-integrator one on the velocities,
  /// the unicycle one on the (v, omega) commands (unicycle robots only), or
  /// both.
  BarrierCertificates certificate = BarrierCertificates::kBoth;
  double safety_radius = 0.14;        ///< D_s (m)
  double gain = 30.0;                 ///< gamma_b
  double projection_distance = 0.05;  ///< unicycle certificate: d (m)
  /// The speed limit L the certificates keep (m/s), and how: the
  /// single-integrator certificate (robotarium-matlab: none) and the
  /// unicycle one (robotarium-matlab: scale) each.
  double magnitude_limit = 0.2;
  BarrierSpeedLimit speed_limit = BarrierSpeedLimit::kNone;
  BarrierSpeedLimit unicycle_speed_limit = BarrierSpeedLimit::kScale;
  /// The dense QP backend that solves the certificates (see `herdbench list`).
  std::string qp_solver = "active-set";

  bool single_integrator() const {
    return enabled && (certificate == BarrierCertificates::kSingleIntegrator ||
                       certificate == BarrierCertificates::kBoth);
  }
  bool unicycle() const {
    return enabled && (certificate == BarrierCertificates::kUnicycle ||
                       certificate == BarrierCertificates::kBoth);
  }
};

}  // namespace herdbench
