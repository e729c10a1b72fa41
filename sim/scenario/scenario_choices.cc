#include <herdbench/control/named_choice.h>
#include <herdbench/sim/scenario/scenario_choices.h>

namespace herdbench {

std::string_view ToString(ReferenceKind kind) {
  switch (kind) {
    case ReferenceKind::kStatic:
      return "static";
    case ReferenceKind::kSinusoid:
      return "sinusoid";
    case ReferenceKind::kWaypoints:
      return "waypoints";
  }
  return "unknown";
}

std::optional<ReferenceKind> ParseReferenceKind(std::string_view name) {
  return ParseByName(kReferenceKinds, name);
}

std::string_view ToString(ReferenceAssignment assignment) {
  switch (assignment) {
    case ReferenceAssignment::kGiven:
      return "given";
    case ReferenceAssignment::kHungarian:
      return "hungarian";
  }
  return "unknown";
}

std::optional<ReferenceAssignment> ParseReferenceAssignment(
    std::string_view name) {
  return ParseByName(kReferenceAssignments, name);
}

std::string_view ToString(RobotModel model) {
  switch (model) {
    case RobotModel::kSingleIntegrator:
      return "single-integrator";
    case RobotModel::kUnicycle:
      return "unicycle";
  }
  return "unknown";
}

std::optional<RobotModel> ParseRobotModel(std::string_view name) {
  return ParseByName(kRobotModels, name);
}

std::string_view ToString(BarrierCertificates certificates) {
  switch (certificates) {
    case BarrierCertificates::kSingleIntegrator:
      return "single-integrator";
    case BarrierCertificates::kUnicycle:
      return "unicycle";
    case BarrierCertificates::kBoth:
      return "both";
  }
  return "unknown";
}

std::optional<BarrierCertificates> ParseBarrierCertificates(
    std::string_view name) {
  return ParseByName(kBarrierCertificates, name);
}

std::string_view ToString(RobotPlatform platform) {
  switch (platform) {
    case RobotPlatform::kRobotariumMatlab:
      return "robotarium-matlab";
    case RobotPlatform::kRobotariumPython:
      return "robotarium-python";
  }
  return "unknown";
}

std::optional<RobotPlatform> ParseRobotPlatform(std::string_view name) {
  return ParseByName(kRobotPlatforms, name);
}

std::string_view ToString(CheckCounting counting) {
  switch (counting) {
    case CheckCounting::kPerOccurrence:
      return "per-occurrence";
    case CheckCounting::kPerSample:
      return "per-sample";
  }
  return "unknown";
}

std::optional<CheckCounting> ParseCheckCounting(std::string_view name) {
  return ParseByName(kCheckCountings, name);
}

std::string_view ToString(BarrierSpeedLimit limit) {
  switch (limit) {
    case BarrierSpeedLimit::kNone:
      return "none";
    case BarrierSpeedLimit::kScale:
      return "scale";
    case BarrierSpeedLimit::kOctagon:
      return "octagon";
  }
  return "unknown";
}

std::optional<BarrierSpeedLimit> ParseBarrierSpeedLimit(std::string_view name) {
  return ParseByName(kBarrierSpeedLimits, name);
}

}  // namespace herdbench
