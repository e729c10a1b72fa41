#pragma once

#include <optional>
#include <string_view>

namespace herdbench {

/// How the herd's Jacobians are computed.
enum class JacobianMethod {
  kAnalytic,           ///< Closed form (default; models.md gives the formulas).
  kCentralDifference,  ///< Central differences, as the paper's MATLAB did.
  kAutoDiff,           ///< Forward-mode automatic differentiation (Ceres Jets).
};

/// "analytic", "numeric", "autodiff".
std::string_view ToString(JacobianMethod method);
std::optional<JacobianMethod> ParseJacobianMethod(std::string_view name);

/// False for kAutoDiff when the build has HERDBENCH_WITH_CERES=OFF.
bool IsJacobianMethodAvailable(JacobianMethod method);

}  // namespace herdbench
