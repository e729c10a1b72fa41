#pragma once

// The closed sets of words a scenario file uses that are not a controller's
// own (those are ControllerDesign, ExplicitIntegrator and WarmStart in
// control/, JacobianMethod and EvaderModelKind in models/,
// SiToUnicycleMethod in control/unicycle_mapping.h). Each has one
// ToString, which is the spelling in scenario files and in every output
// (summary.json, Monte Carlo files), and one Parse, its inverse, used only
// where text is read (the scenario reader: sim/scenario/scenario_schema.cc,
// sim/scenario/robot_scenario_file.cc).

#include <array>
#include <optional>
#include <string_view>

#include <herdbench/control/barrier_certificate.h>

namespace herdbench {

/// reference.type: which desired positions a scenario gives.
enum class ReferenceKind {
  kStatic,     ///< one fixed target per evader
  kSinusoid,   ///< a moving track per evader
  kWaypoints,  ///< piecewise-constant targets in time
};
inline constexpr std::array<ReferenceKind, 3> kReferenceKinds = {
    ReferenceKind::kStatic, ReferenceKind::kSinusoid,
    ReferenceKind::kWaypoints};
/// "static" | "sinusoid" | "waypoints".
std::string_view ToString(ReferenceKind kind);
std::optional<ReferenceKind> ParseReferenceKind(std::string_view name);

/// reference.assignment: which evader gets which entry of the reference.
enum class ReferenceAssignment {
  kGiven,      ///< entry j is evader j's, as written
  kHungarian,  ///< a minimum-cost assignment at load time
};
inline constexpr std::array<ReferenceAssignment, 2> kReferenceAssignments = {
    ReferenceAssignment::kGiven, ReferenceAssignment::kHungarian};
/// "given" | "hungarian".
std::string_view ToString(ReferenceAssignment assignment);
std::optional<ReferenceAssignment> ParseReferenceAssignment(
    std::string_view name);

/// robot.model: what every agent is.
enum class RobotModel {
  kSingleIntegrator,  ///< a point whose velocity is applied directly
  kUnicycle,          ///< a differential-drive robot (GRITSBot X)
};
inline constexpr std::array<RobotModel, 2> kRobotModels = {
    RobotModel::kSingleIntegrator, RobotModel::kUnicycle};
/// "single-integrator" | "unicycle".
std::string_view ToString(RobotModel model);
std::optional<RobotModel> ParseRobotModel(std::string_view name);

/// barrier.certificate: which barrier certificates run.
enum class BarrierCertificates {
  kSingleIntegrator,  ///< on the velocities
  kUnicycle,          ///< on the (v, omega) commands (unicycle robots only)
  kBoth,
};
inline constexpr std::array<BarrierCertificates, 3> kBarrierCertificates = {
    BarrierCertificates::kSingleIntegrator, BarrierCertificates::kUnicycle,
    BarrierCertificates::kBoth};
/// "single-integrator" | "unicycle" | "both".
std::string_view ToString(BarrierCertificates certificates);
std::optional<BarrierCertificates> ParseBarrierCertificates(
    std::string_view name);

/// robot.platform: which Robotarium simulator's conventions the emulation
/// follows (sim/scenario/robot_platform.h).
enum class RobotPlatform {
  kRobotariumMatlab,  ///< the MATLAB simulator the authors' scripts ran on
  kRobotariumPython,  ///< the Python simulator 2.x
};
inline constexpr std::array<RobotPlatform, 2> kRobotPlatforms = {
    RobotPlatform::kRobotariumMatlab, RobotPlatform::kRobotariumPython};
/// "robotarium-matlab" | "robotarium-python".
std::string_view ToString(RobotPlatform platform);
std::optional<RobotPlatform> ParseRobotPlatform(std::string_view name);

/// robot.count_collisions, robot.count_outside: how a check failing in a
/// sample is counted.
enum class CheckCounting {
  kPerOccurrence,  ///< once per pair (or robot) that fails it in the sample
  kPerSample,      ///< once per sample in which some pair (or robot) fails it
};
inline constexpr std::array<CheckCounting, 2> kCheckCountings = {
    CheckCounting::kPerOccurrence, CheckCounting::kPerSample};
/// "per-occurrence" | "per-sample".
std::string_view ToString(CheckCounting counting);
std::optional<CheckCounting> ParseCheckCounting(std::string_view name);

/// barrier.speed_limit, barrier.unicycle_speed_limit: how a certificate
/// keeps each robot within magnitude_limit (control/barrier_certificate.h).
inline constexpr std::array<BarrierSpeedLimit, 3> kBarrierSpeedLimits = {
    BarrierSpeedLimit::kNone, BarrierSpeedLimit::kScale,
    BarrierSpeedLimit::kOctagon};
/// "none" | "scale" | "octagon".
std::string_view ToString(BarrierSpeedLimit limit);
std::optional<BarrierSpeedLimit> ParseBarrierSpeedLimit(std::string_view name);

}  // namespace herdbench
