#include <herdbench/solvers/solver_errors.h>

#include <utility>

namespace herdbench {

OptionError::OptionError(std::string option, const std::string& message)
    : std::invalid_argument(message), option_(std::move(option)) {}

bool OptionError::is_common() const noexcept {
  return option_ == "residual_tolerance" || option_ == "step_tolerance" ||
         option_ == "max_iterations" || option_ == "time_limit_s";
}

}  // namespace herdbench
