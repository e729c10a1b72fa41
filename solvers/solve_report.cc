#include "solvers/solve_report.h"

#include <array>
#include <utility>

namespace herdbench {
namespace {

constexpr std::array<std::pair<SolveStatus, std::string_view>, 7> kNames = {{
    {SolveStatus::kConverged, "converged"},
    {SolveStatus::kMaxIterations, "max_iterations"},
    {SolveStatus::kTimeLimit, "time_limit"},
    {SolveStatus::kStalled, "stalled"},
    {SolveStatus::kNumericalFailure, "numerical_failure"},
    {SolveStatus::kEvaluationFailed, "evaluation_failed"},
    {SolveStatus::kNotRun, "not_run"},
}};

}  // namespace

std::string_view ToString(SolveStatus status) {
  for (const auto& [value, name] : kNames) {
    if (value == status) return name;
  }
  return "unknown";
}

std::optional<SolveStatus> ParseSolveStatus(std::string_view name) {
  for (const auto& [value, text] : kNames) {
    if (text == name) return value;
  }
  return std::nullopt;
}

}  // namespace herdbench
