#include <herdbench/solvers/solve_report.h>

#include <array>
#include <utility>

namespace herdbench {
namespace {

constexpr std::array<std::pair<SolveStatus, std::string_view>, 8> kNames = {{
    {SolveStatus::kConverged, "converged"},
    {SolveStatus::kMaxIterations, "max_iterations"},
    {SolveStatus::kTimeLimit, "time_limit"},
    {SolveStatus::kStalled, "stalled"},
    {SolveStatus::kNumericalFailure, "numerical_failure"},
    {SolveStatus::kEvaluationFailed, "evaluation_failed"},
    {SolveStatus::kNotRun, "not_run"},
    {SolveStatus::kDiverged, "diverged"},
}};

}  // namespace

std::string_view ToString(SolveStatus status) {
  for (const auto& [value, name] : kNames) {
    if (value == status) return name;
  }
  return "unknown";
}

bool IsHardFailure(SolveStatus status) {
  return status == SolveStatus::kNumericalFailure ||
         status == SolveStatus::kEvaluationFailed ||
         status == SolveStatus::kNotRun || status == SolveStatus::kDiverged;
}

std::string StopLabel(const SolveReport& report) {
  switch (report.stopped_by) {
    case StopTest::kNone:
      return "not_run";
    case StopTest::kResidual:
      return "residual";
    case StopTest::kStep:
      return "step";
    case StopTest::kMaxIterations:
      return "max_iterations";
    case StopTest::kTimeLimit:
      return "time_limit";
    case StopTest::kLibrary:
    case StopTest::kFailure:
      break;
  }
  std::string label(report.native_message);
  // Keep labels usable as JSON keys and counter names: one token.
  for (char& c : label) {
    const bool word = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                      (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!word) c = '_';
  }
  if (label.empty()) label = ToString(report.status);
  return label;
}

std::optional<SolveStatus> ParseSolveStatus(std::string_view name) {
  for (const auto& [value, text] : kNames) {
    if (text == name) return value;
  }
  return std::nullopt;
}

}  // namespace herdbench
