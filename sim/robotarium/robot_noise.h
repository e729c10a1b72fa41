#pragma once

// The robot loop's sensing and actuation noise (robot.noise): Gaussian
// draws from one seeded stream, the same on every platform (the standard
// library's normal distribution is not specified bit for bit).

#include <cstdint>
#include <random>
#include <vector>

#include <herdbench/models/gritsbot.h>
#include <herdbench/sim/scenario/robot_scenario.h>

namespace herdbench {

class RobotNoiseSource {
 public:
  /// `seed`: the scenario's (a Monte Carlo run's own seed).
  RobotNoiseSource(const RobotNoise& noise, std::uint64_t seed);

  /// The measured poses: each true position coordinate plus N(0,
  /// position_sd^2), each heading plus N(0, heading_sd^2), wrapped.
  void Measure(const std::vector<UnicyclePose>& truth,
               std::vector<UnicyclePose>* measured);
  /// The command the wheels carry out: each wheel speed of `command` plus
  /// N(0, wheel_sd^2).
  UnicycleCommand Actuate(const UnicycleCommand& command,
                          const GritsbotParameters& params);

 private:
  double Gaussian();  ///< N(0, 1), Box-Muller on the engine's own bits

  RobotNoise noise_;
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace herdbench
