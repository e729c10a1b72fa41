#include <cmath>

#include <herdbench/sim/robotarium/robot_noise.h>

namespace herdbench {
namespace {

/// A stream apart from the initial poses' (robotarium_simulator.cc).
constexpr std::uint64_t kNoiseStream = 0x6a09e667f3bcc909ULL;

}  // namespace

RobotNoiseSource::RobotNoiseSource(const RobotNoise& noise, std::uint64_t seed)
    : noise_(noise), engine_(seed ^ kNoiseStream) {}

double RobotNoiseSource::Gaussian() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // u1 in (0, 1] so the logarithm is finite.
  const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 6.283185307179586 * u2;
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

void RobotNoiseSource::Measure(const std::vector<UnicyclePose>& truth,
                               std::vector<UnicyclePose>* measured) {
  measured->resize(truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    UnicyclePose& m = (*measured)[i];
    m = truth[i];
    if (noise_.position_sd > 0) {
      m.x += noise_.position_sd * Gaussian();
      m.y += noise_.position_sd * Gaussian();
    }
    if (noise_.heading_sd > 0) {
      m.theta = WrapAngle(m.theta + noise_.heading_sd * Gaussian());
    }
  }
}

UnicycleCommand RobotNoiseSource::Actuate(const UnicycleCommand& command,
                                          const GritsbotParameters& params) {
  if (!(noise_.wheel_sd > 0)) return command;
  WheelSpeeds wheels = ToWheelSpeeds(command, params);
  wheels.left += noise_.wheel_sd * Gaussian();
  wheels.right += noise_.wheel_sd * Gaussian();
  return FromWheelSpeeds(wheels, params);
}

}  // namespace herdbench
