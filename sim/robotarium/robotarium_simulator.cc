#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include <herdbench/control/barrier_certificate.h>
#include <herdbench/control/unicycle_mapping.h>
#include <herdbench/control/waypoint_controller.h>
#include <herdbench/models/dimension.h>
#include <herdbench/models/gritsbot.h>
#include <herdbench/models/saturation.h>
#include <herdbench/sim/closed_loop/trajectory.h>
#include <herdbench/sim/robotarium/robot_noise.h>
#include <herdbench/sim/robotarium/robotarium_simulator.h>
#include <herdbench/sim/scenario/robot_platform.h>

namespace herdbench {
namespace {

static_assert(kDim == 2, "the robots move in the plane");

constexpr double kPi = 3.14159265358979323846;
/// Minimum spacing of the drawn initial poses (the Robotarium's default).
constexpr double kInitialSpacing = 0.3;

GritsbotParameters RobotParameters(const ScenarioRobot& r, double v_max) {
  GritsbotParameters p;
  p.diameter = r.diameter;
  p.wheel_radius = r.wheel_radius;
  p.axle_length = r.axle_length;
  p.max_wheel_speed = r.max_wheel_speed;
  p.max_linear_speed = v_max;
  return p;
}

ArenaBounds Bounds(const ScenarioArena& a) {
  return {-a.half_width, a.half_width, -a.half_height, a.half_height};
}

/// A uniform double in [0, 1) from the generator's bits (the same on every
/// platform, unlike std::uniform_real_distribution).
double Uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// N poses in the clipping box, at least kInitialSpacing apart (up to a
/// bounded number of draws per robot), headings uniform in [-pi, pi).
std::vector<UnicyclePose> DrawInitialPoses(int count,
                                           const ScenarioArena& arena,
                                           std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  const double wx = arena.margin_x - 0.5 * kInitialSpacing;
  const double wy = arena.margin_y - 0.5 * kInitialSpacing;
  std::vector<UnicyclePose> poses;
  for (int i = 0; i < count; ++i) {
    UnicyclePose pose;
    for (int attempt = 0; attempt < 10000; ++attempt) {
      pose.x = (2.0 * Uniform01(rng) - 1.0) * wx;
      pose.y = (2.0 * Uniform01(rng) - 1.0) * wy;
      bool free = true;
      for (const UnicyclePose& other : poses) {
        free = free && std::hypot(pose.x - other.x, pose.y - other.y) >=
                           kInitialSpacing;
      }
      if (free) break;
    }
    pose.theta = (2.0 * Uniform01(rng) - 1.0) * kPi;
    poses.push_back(pose);
  }
  return poses;
}

double MinPairDistance(const std::vector<UnicyclePose>& poses) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    for (std::size_t j = i + 1; j < poses.size(); ++j) {
      best = std::min(
          best, std::hypot(poses[i].x - poses[j].x, poses[i].y - poses[j].y));
    }
  }
  return best;
}

/// The pieces one step of the pipeline needs, built once per run.
class RobotPipeline {
 public:
  RobotPipeline(const Scenario& s, int robots)
      : s_(s),
        params_(RobotParameters(s.robot, s.v_max)),
        arena_(Bounds(s.arena)) {
    const ScenarioBarrier& b = s.barrier;
    if (b.single_integrator()) {
      si_barrier_.emplace(SingleIntegratorOptionsOf(b),
                          MakeQpSolverOrThrow(b.qp_solver));
    }
    if (b.unicycle() && s.robot.unicycle()) {
      uni_barrier_.emplace(UnicycleOptionsOf(b),
                           MakeQpSolverOrThrow(b.qp_solver));
    }
    mapping_ = s.robot.mapping;
    projection_.linear_velocity_gain = s.robot.linear_gain;
    projection_.angular_velocity_limit = s.robot.angular_limit;
    positions_.resize(kDim * robots);
    commands_.resize(robots);
  }

  const GritsbotParameters& params() const { return params_; }

  /// Clips each component of the stacked velocities so the next position
  /// stays within the clipping box.
  void ClipToArena(const std::vector<UnicyclePose>& poses,
                   Eigen::VectorXd& velocity) const {
    if (!s_.arena.enabled) return;
    const double T = s_.T;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const double limits[2] = {s_.arena.margin_x, s_.arena.margin_y};
      const double position[2] = {poses[i].x, poses[i].y};
      for (int c = 0; c < kDim; ++c) {
        double& v = velocity[kDim * i + c];
        v = std::clamp(v, (-limits[c] - position[c]) / T,
                       (limits[c] - position[c]) / T);
      }
    }
  }

  /// Steps 4-5 of the pipeline for the stacked single-integrator velocities:
  /// certificates and mapping computed from the measured poses `seen`,
  /// checks on the true `poses`, saturation (and the wheel noise, when
  /// `noise` is set); moves `poses` one sample. `seen` may be `poses`.
  /// Returns whether a certificate changed the command.
  bool Step(const std::vector<UnicyclePose>& seen,
            std::vector<UnicyclePose>& poses, Eigen::VectorXd& velocity,
            RobotariumChecks& checks, RobotRunReport& report,
            Eigen::VectorXd* applied, RobotNoiseSource* noise) {
    bool changed = false;
    for (std::size_t i = 0; i < seen.size(); ++i) {
      positions_[kDim * i] = seen[i].x;
      positions_[kDim * i + 1] = seen[i].y;
    }
    if (si_barrier_) {
      const BarrierOutcome out = si_barrier_->Apply(positions_, velocity);
      changed |= out.changed;
      if (out.status != QpStatus::kOptimal) ++report.barrier_failures;
    }
    CountPoseChecks(poses, checks);
    if (!s_.robot.unicycle()) {
      for (std::size_t i = 0; i < poses.size(); ++i) {
        poses[i].x += s_.T * velocity[kDim * i];
        poses[i].y += s_.T * velocity[kDim * i + 1];
      }
      return changed;
    }
    for (std::size_t i = 0; i < seen.size(); ++i) {
      const Eigen::Vector2d xi(velocity[kDim * i], velocity[kDim * i + 1]);
      commands_[i] = mapping_ == SiToUnicycleMethod::kProjection
                         ? ProjectionDynamics(xi, seen[i], projection_)
                         : NearIdentityToUnicycle(xi, seen[i].theta,
                                                  s_.robot.projection_distance);
    }
    changed |= CertifyAndMove(seen, poses, checks, report, applied, noise);
    return changed;
  }

  /// The unicycle certificate (on the measured poses `seen`), the wheel
  /// check, saturation, the wheel noise (when `noise` is set) and the step
  /// of the true `poses`, for the commands in commands() (used by the
  /// initialisation too, with `seen` = `poses` and no noise).
  bool CertifyAndMove(const std::vector<UnicyclePose>& seen,
                      std::vector<UnicyclePose>& poses,
                      RobotariumChecks& checks, RobotRunReport& report,
                      Eigen::VectorXd* applied, RobotNoiseSource* noise) {
    bool changed = false;
    if (uni_barrier_) {
      const BarrierOutcome out = uni_barrier_->Apply(seen, &commands_);
      changed = out.changed;
      if (out.status != QpStatus::kOptimal) ++report.barrier_failures;
    }
    if (CountWheelLimitExceeded(commands_, params_) > 0) ++checks.wheel_limit;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      UnicycleCommand command = SaturateWheels(commands_[i], params_).command;
      if (noise != nullptr) command = noise->Actuate(command, params_);
      const WheelSpeeds wheels = ToWheelSpeeds(command, params_);
      report.max_applied_wheel_speed =
          std::max({report.max_applied_wheel_speed, std::abs(wheels.left),
                    std::abs(wheels.right)});
      if (applied != nullptr) {
        (*applied)[2 * i] = command.v;
        (*applied)[2 * i + 1] = command.omega;
      }
      poses[i] = StepUnicycle(poses[i], command, s_.T);
    }
    return changed;
  }

  /// The arena and collision checks of one sample, counted as the
  /// platform counts them (per robot or pair, or per sample).
  void CountPoseChecks(const std::vector<UnicyclePose>& poses,
                       RobotariumChecks& checks) const {
    const auto count = [](CheckCounting how, int occurrences) -> long {
      if (how == CheckCounting::kPerSample) return occurrences > 0 ? 1 : 0;
      return occurrences;
    };
    checks.outside_arena +=
        count(s_.robot.count_outside, CountOutsideArena(poses, arena_));
    checks.too_close +=
        count(s_.robot.count_collisions,
              CountTooClosePairs(poses, s_.robot.collision_distance,
                                 s_.robot.collision_offset));
  }

  std::vector<UnicycleCommand>& commands() { return commands_; }

 private:
  const Scenario& s_;
  GritsbotParameters params_;
  ArenaBounds arena_;
  std::optional<SingleIntegratorBarrierCertificate> si_barrier_;
  std::optional<UnicycleBarrierCertificate> uni_barrier_;
  SiToUnicycleMethod mapping_ = SiToUnicycleMethod::kProjection;
  ProjectionDynamicsOptions projection_;
  Eigen::VectorXd positions_;
  std::vector<UnicycleCommand> commands_;
};

/// Drives the robots from drawn poses to their start poses; returns the
/// simulated time it took.
void Initialise(const Scenario& s, RobotPipeline& pipeline,
                std::vector<UnicyclePose>& poses, RobotRunReport& report) {
  const std::vector<UnicyclePose> targets = poses;
  poses = DrawInitialPoses(static_cast<int>(targets.size()), s.arena, s.seed);
  // The Robotarium's waypoint thresholds (drive to within 0.02 m, turn to
  // within 0.05 rad), tightened with tolerances below the default 0.05:
  // the drive stops at 0.4 x and the turn at 1 x the tolerance.
  WaypointControllerOptions thresholds;
  thresholds.position_error =
      std::min(thresholds.position_error, 0.6 * s.robot.position_tolerance);
  thresholds.position_epsilon =
      std::min(thresholds.position_epsilon, 0.2 * s.robot.position_tolerance);
  thresholds.rotation_error =
      std::min(thresholds.rotation_error, s.robot.heading_tolerance);
  WaypointController waypoint(static_cast<int>(poses.size()), thresholds);
  const long max_steps = std::lround(s.robot.initialisation_timeout / s.T);
  long k = 0;
  auto reached = [&] {
    for (std::size_t i = 0; i < poses.size(); ++i) {
      if (!PoseReached(poses[i], targets[i], s.robot.position_tolerance,
                       s.robot.heading_tolerance)) {
        return false;
      }
    }
    return true;
  };
  for (; k < max_steps && !reached(); ++k) {
    for (std::size_t i = 0; i < poses.size(); ++i) {
      pipeline.commands()[i] =
          waypoint.Command(static_cast<int>(i), poses[i], targets[i]);
    }
    pipeline.CountPoseChecks(poses, report.initialisation_checks);
    pipeline.CertifyAndMove(poses, poses, report.initialisation_checks, report,
                            nullptr, nullptr);
  }
  report.initialisation_time_s = static_cast<double>(k) * s.T;
  report.initialisation_reached = reached();
  double distance = 0.0, heading = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    distance = std::max(distance, std::hypot(poses[i].x - targets[i].x,
                                             poses[i].y - targets[i].y));
    heading = std::max(
        heading,
        std::abs(std::remainder(poses[i].theta - targets[i].theta, 2.0 * kPi)));
  }
  report.initialisation_error_m = distance;
  report.initialisation_heading_error_rad = heading;
}

}  // namespace

std::string FormatRobotLine(const RobotRunReport& r) {
  char line[256];
  std::snprintf(
      line, sizeof line,
      "checks outside=%ld too_close=%ld wheel=%ld barrier=%.1f%% init=%.3gs%s",
      r.checks.outside_arena, r.checks.too_close, r.checks.wheel_limit,
      100.0 * r.barrier_active_fraction, r.initialisation_time_s,
      r.initialisation_reached ? "" : " (timed out)");
  return line;
}

bool NeedsRobotLoop(const Scenario& s) {
  return s.robot.unicycle() || s.arena.enabled || s.barrier.enabled;
}

ClosedLoopOutcome RunRobotLoop(Controller& controller, const Herd& plant,
                               const Reference& reference,
                               const Eigen::VectorXd& x0,
                               const Eigen::VectorXd& u0, const Scenario& s,
                               ClosedLoopObserver& observer,
                               RobotRunReport* report_out) {
  const int m = plant.num_evaders();
  const int n = static_cast<int>(u0.size()) / kDim;
  const int robots = m + n;
  const double T = controller.sample_time();
  if (T != s.T) {
    char message[256];
    std::snprintf(message, sizeof message,
                  "robot loop: the controller's sample time (%.17g s) differs "
                  "from the scenario's T (%.17g s); build the controller from "
                  "the scenario (Experiment::Build)",
                  T, s.T);
    throw std::invalid_argument(message);
  }
  const int steps = s.steps();
  RobotRunReport report;
  report.used = true;
  RobotPipeline pipeline(s, robots);

  std::vector<UnicyclePose> poses(robots);
  for (int r = 0; r < robots; ++r) {
    const double* p = r < m ? x0.data() + kDim * r : u0.data() + kDim * (r - m);
    poses[r] = {p[0], p[1], s.robot.start_heading};
  }
  if (s.robot.unicycle() && s.robot.initialise)
    Initialise(s, pipeline, poses, report);

  ClosedLoopOutcome outcome;
  outcome.steps = steps;
  const bool unicycle = s.robot.unicycle();
  Eigen::VectorXd x(kDim * m), u(kDim * n), v(kDim * n), f(kDim * m),
      r(kDim * m);
  Eigen::VectorXd velocity(kDim * robots), headings(robots),
      applied(2 * robots);
  applied.setZero();
  double min_distance = std::numeric_limits<double>::infinity();
  SampleRootTracking tracking(controller, s.v_max);
  // With robot.noise the controller, the evaders' models, the clipping and
  // the certificates see measured poses (x_seen, u_seen); the run's columns
  // and checks are the true ones.
  std::optional<RobotNoiseSource> noise;
  if (s.robot.noise.any()) noise.emplace(s.robot.noise, s.seed);
  std::vector<UnicyclePose> measured;
  Eigen::VectorXd x_measured, u_measured;
  for (int k = 0;; ++k) {
    for (int a = 0; a < robots; ++a) {
      double* p = a < m ? x.data() + kDim * a : u.data() + kDim * (a - m);
      p[0] = poses[a].x;
      p[1] = poses[a].y;
      headings[a] = poses[a].theta;
    }
    if (noise) {
      noise->Measure(poses, &measured);
      x_measured.resize(kDim * m);
      u_measured.resize(kDim * n);
      for (int a = 0; a < robots; ++a) {
        double* p = a < m ? x_measured.data() + kDim * a
                          : u_measured.data() + kDim * (a - m);
        p[0] = measured[a].x;
        p[1] = measured[a].y;
      }
    }
    const std::vector<UnicyclePose>& seen = noise ? measured : poses;
    const Eigen::VectorXd& x_seen = noise ? x_measured : x;
    const Eigen::VectorXd& u_seen = noise ? u_measured : u;
    ClosedLoopSample sample;
    sample.k = k;
    sample.t = k * T;
    sample.x = &x;
    sample.u = &u;
    sample.reference = &r;
    if (unicycle) sample.headings = &headings;
    reference.Evaluate(sample.t, r.data(), nullptr, nullptr);
    if (k == steps || outcome.non_finite_state) {
      sample.non_finite_end = outcome.non_finite_state;
      observer.OnSample(sample);
      break;
    }
    min_distance = std::min(min_distance, MinPairDistance(poses));
    if (s.stop_at_success && StopsAtSuccess(k, x, r, s.success_radius)) {
      // Herded: the run ends here, this column is its final state.
      outcome.steps = k;
      observer.OnSample(sample);
      break;
    }
    const SolveReport solve = controller.Compute(x_seen, u_seen, sample.t, v);
    plant.Velocities(x_seen.data(), u_seen.data(), n, f.data());
    SaturateAgentVelocities(f.data(), m, s.v_max);
    velocity.head(kDim * m) = f;
    velocity.tail(kDim * n) = v;
    SaturateAgentVelocities(velocity.data() + kDim * m, n, s.v_max);
    pipeline.ClipToArena(seen, velocity);
    if (pipeline.Step(seen, poses, velocity, report.checks, report, &applied,
                      noise ? &*noise : nullptr)) {
      ++report.barrier_active_samples;
    }
    sample.report = &solve;
    sample.command = &v;
    tracking.Observe(u_seen, v, sample);
    if (unicycle) sample.unicycle_command = &applied;
    observer.OnSample(sample);
    for (const UnicyclePose& pose : poses) {
      if (!std::isfinite(pose.x) || !std::isfinite(pose.y) ||
          !std::isfinite(pose.theta)) {
        outcome.non_finite_state = true;
        outcome.steps = k + 1;
      }
    }
  }
  report.barrier_active_fraction =
      outcome.steps > 0
          ? static_cast<double>(report.barrier_active_samples) / outcome.steps
          : 0.0;
  report.min_pair_distance = std::isfinite(min_distance) ? min_distance : 0.0;
  if (report_out != nullptr) *report_out = report;
  return outcome;
}

namespace {

class Recorder : public ClosedLoopObserver {
 public:
  explicit Recorder(Trajectory& traj) : traj_(traj) {}
  void OnSample(const ClosedLoopSample& s) override {
    traj_.t.push_back(s.t);
    evaders_.push_back(*s.x);
    herders_.push_back(*s.u);
    reference_.push_back(*s.reference);
    if (s.report != nullptr) {
      traj_.reports.push_back(*s.report);
      commands_.push_back(*s.command);
    }
    if (s.tracking != nullptr) traj_.tracking.push_back(*s.tracking);
  }
  void Finish() {
    auto pack = [](const std::vector<Eigen::VectorXd>& columns,
                   Eigen::MatrixXd& out, int rows) {
      out.resize(rows, static_cast<Eigen::Index>(columns.size()));
      for (std::size_t k = 0; k < columns.size(); ++k) out.col(k) = columns[k];
    };
    pack(evaders_, traj_.evaders, kDim * traj_.num_evaders);
    pack(herders_, traj_.herders, kDim * traj_.num_herders);
    pack(reference_, traj_.reference, kDim * traj_.num_evaders);
    pack(commands_, traj_.command, kDim * traj_.num_herders);
  }

 private:
  Trajectory& traj_;
  std::vector<Eigen::VectorXd> evaders_, herders_, reference_, commands_;
};

}  // namespace

Trajectory SimulateRobotLoop(Controller& controller, const Herd& plant,
                             const Reference& reference,
                             const Eigen::VectorXd& x0,
                             const Eigen::VectorXd& u0, const Scenario& s,
                             RobotRunReport* report) {
  Trajectory traj;
  traj.num_evaders = plant.num_evaders();
  traj.num_herders = static_cast<int>(u0.size()) / kDim;
  traj.sample_time = controller.sample_time();
  Recorder recorder(traj);
  const ClosedLoopOutcome outcome =
      RunRobotLoop(controller, plant, reference, x0, u0, s, recorder, report);
  recorder.Finish();
  traj.steps = outcome.steps;
  traj.non_finite_state = outcome.non_finite_state;
  return traj;
}

}  // namespace herdbench
