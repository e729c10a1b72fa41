#include <herdbench/control/controller_choices.h>

#include <herdbench/control/named_choice.h>

namespace herdbench {

std::string_view ToString(ControllerDesign design) {
  switch (design) {
    case ControllerDesign::kImplicit:
      return "implicit";
    case ControllerDesign::kExplicit:
      return "explicit";
  }
  return "unknown";
}

std::optional<ControllerDesign> ParseControllerDesign(std::string_view name) {
  return ParseByName(kControllerDesigns, name);
}

std::string_view ToString(ExplicitIntegrator integrator) {
  switch (integrator) {
    case ExplicitIntegrator::kEuler:
      return "euler";
    case ExplicitIntegrator::kRk4:
      return "rk4";
    case ExplicitIntegrator::kAdaptive:
      return "adaptive";
  }
  return "unknown";
}

std::optional<ExplicitIntegrator> ParseExplicitIntegrator(
    std::string_view name) {
  return ParseByName(kExplicitIntegrators, name);
}

std::string_view ToString(Predictor predictor) {
  switch (predictor) {
    case Predictor::kHerders:
      return "herders";
    case Predictor::kPrevious:
      return "previous";
    case Predictor::kLinear:
      return "linear";
    case Predictor::kQuadratic:
      return "quadratic";
    case Predictor::kTangent:
      return "tangent";
    case Predictor::kNearest:
      return "nearest";
  }
  return "unknown";
}

std::optional<Predictor> ParsePredictor(std::string_view name) {
  return ParseByName(kPredictors, name);
}

std::string_view ToString(StepLimit limit) {
  switch (limit) {
    case StepLimit::kNone:
      return "none";
    case StepLimit::kReachableBox:
      return "reachable-box";
    case StepLimit::kPenalty:
      return "penalty";
  }
  return "unknown";
}

std::optional<StepLimit> ParseStepLimit(std::string_view name) {
  return ParseByName(kStepLimits, name);
}

}  // namespace herdbench
