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

}  // namespace herdbench
