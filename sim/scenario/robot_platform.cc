#include <herdbench/sim/scenario/robot_platform.h>

namespace herdbench {

void ApplyRobotPlatform(RobotPlatform platform, ScenarioRobot& robot,
                        ScenarioBarrier& barrier) {
  robot.platform = platform;
  barrier.magnitude_limit = 0.2;
  barrier.projection_distance = 0.05;
  robot.count_collisions = CheckCounting::kPerOccurrence;
  switch (platform) {
    case RobotPlatform::kRobotariumMatlab:
      barrier.safety_radius = 0.14;
      barrier.gain = 30.0;
      barrier.speed_limit = BarrierSpeedLimit::kNone;
      barrier.unicycle_speed_limit = BarrierSpeedLimit::kScale;
      robot.axle_length = 0.105;
      robot.collision_distance = 0.11;
      robot.collision_offset = 0.0;
      robot.count_outside = CheckCounting::kPerOccurrence;
      return;
    case RobotPlatform::kRobotariumPython:
      barrier.safety_radius = 0.15;
      barrier.gain = 100.0;
      barrier.speed_limit = BarrierSpeedLimit::kOctagon;
      barrier.unicycle_speed_limit = BarrierSpeedLimit::kOctagon;
      robot.axle_length = 0.11;
      robot.collision_distance = 0.135;
      robot.collision_offset = 0.025;
      robot.count_outside = CheckCounting::kPerSample;
      return;
  }
}

SingleIntegratorBarrierOptions SingleIntegratorOptionsOf(
    const ScenarioBarrier& b) {
  SingleIntegratorBarrierOptions o;
  o.safety_radius = b.safety_radius;
  o.barrier_gain = b.gain;
  o.magnitude_limit = b.magnitude_limit;
  o.speed_limit = b.speed_limit;
  return o;
}

UnicycleBarrierOptions UnicycleOptionsOf(const ScenarioBarrier& b) {
  UnicycleBarrierOptions o;
  o.safety_radius = b.safety_radius;
  o.barrier_gain = b.gain;
  o.projection_distance = b.projection_distance;
  o.magnitude_limit = b.magnitude_limit;
  o.speed_limit = b.unicycle_speed_limit;
  return o;
}

}  // namespace herdbench
