#pragma once

// The closed sets of words that choose how a controller works. Each enum has
// one ToString — the spelling in scenario files and in every output
// (summary.json, Monte Carlo files, benchmark labels) — and one Parse, its
// inverse, used only where text is read (the scenario reader:
// sim/scenario/scenario_schema.cc, sim/scenario/robot_scenario_file.cc).

#include <array>
#include <optional>
#include <string_view>

namespace herdbench {

/// The two controller designs (docs/mathematics.md §4-§5).
enum class ControllerDesign {
  kImplicit,  ///< a root solve of h(x, u, t) = 0 per sample
  kExplicit,  ///< the action dynamics du/dt, integrated over the sample
};
inline constexpr std::array<ControllerDesign, 2> kControllerDesigns = {
    ControllerDesign::kImplicit, ControllerDesign::kExplicit};
/// "implicit" | "explicit".
std::string_view ToString(ControllerDesign design);
/// Inverse of ToString; nullopt for any other text.
std::optional<ControllerDesign> ParseControllerDesign(std::string_view name);

/// Integrator of the explicit design's action dynamics over one sample.
enum class ExplicitIntegrator {
  kEuler,     ///< v_k = du/dt at (x_k, u_k, t_k): the reference protocol
  kRk4,       ///< classic RK4 of the controller's model of (x, u) over [t, t+T]
  kAdaptive,  ///< Dormand-Prince 5(4), error-controlled (Boost.Odeint)
};
inline constexpr std::array<ExplicitIntegrator, 3> kExplicitIntegrators = {
    ExplicitIntegrator::kEuler, ExplicitIntegrator::kRk4,
    ExplicitIntegrator::kAdaptive};
/// "euler" | "rk4" | "adaptive".
std::string_view ToString(ExplicitIntegrator integrator);
/// Inverse of ToString; nullopt for any other text.
std::optional<ExplicitIntegrator> ParseExplicitIntegrator(
    std::string_view name);

/// Where each implicit solve starts: a prediction of the sample's root from
/// the roots accepted so far (control/implicit_controller.h,
/// docs/mathematics.md "Predictors").
enum class Predictor {
  kHerders,    ///< u_k, the current herder positions (reference protocol)
  kPrevious,   ///< the last accepted root (differs when saturation bites)
  kLinear,     ///< Lagrange extrapolation of the last 2 accepted roots
  kQuadratic,  ///< ... of the last 3
  kTangent,    ///< the last root moved along the root path's tangent
  kNearest,    ///< a reference: the root nearest u_k of a multi-start
};
inline constexpr std::array<Predictor, 6> kPredictors = {
    Predictor::kHerders,   Predictor::kPrevious, Predictor::kLinear,
    Predictor::kQuadratic, Predictor::kTangent,  Predictor::kNearest};
/// "herders" | "previous" | "linear" | "quadratic" | "tangent" | "nearest".
std::string_view ToString(Predictor predictor);
/// Inverse of ToString; nullopt for any other text.
std::optional<Predictor> ParsePredictor(std::string_view name);

/// How far one implicit solve may move the herders (control/
/// implicit_controller.h, docs/mathematics.md "Reachable steps").
enum class StepLimit {
  kNone,          ///< any root (reference protocol)
  kReachableBox,  ///< |u_i - u_k,i| <= kappa v_max T per coordinate
  kPenalty,       ///< least squares on [h; sqrt(mu) (u - u_pred)]
};
inline constexpr std::array<StepLimit, 3> kStepLimits = {
    StepLimit::kNone, StepLimit::kReachableBox, StepLimit::kPenalty};
/// "none" | "reachable-box" | "penalty".
std::string_view ToString(StepLimit limit);
/// Inverse of ToString; nullopt for any other text.
std::optional<StepLimit> ParseStepLimit(std::string_view name);

}  // namespace herdbench
