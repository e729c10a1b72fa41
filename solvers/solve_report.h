#pragma once

#include <optional>
#include <string_view>

namespace herdbench {

/// Uniform outcome of one RootSolver::Solve, shared by every backend.
///
/// The verdict is the harness's, not the library's: RootSolver::Solve
/// recomputes ||h(u)||_2 at the returned u and reports kConverged exactly when
/// that norm is finite and <= CommonOptions::residual_tolerance. Otherwise the
/// backend's own reason is kept (kStalled when the backend claimed success).
enum class SolveStatus {
  kConverged,         ///< ||h(u_out)||_2 <= residual_tolerance.
  kMaxIterations,     ///< The iteration (or evaluation) budget ran out.
  kTimeLimit,         ///< CommonOptions::time_limit_s ran out.
  kStalled,           ///< Stopped (step or progress too small) above tolerance.
  kNumericalFailure,  ///< Singular/indefinite linear algebra or non-finite u.
  kEvaluationFailed,  ///< The residual function returned false.
  kNotRun,            ///< Solve was not called or the solver is unavailable.
};

/// Stable lower-case name used in trajectory.csv and reports.
std::string_view ToString(SolveStatus status);
/// Inverse of ToString; nullopt for an unknown name.
std::optional<SolveStatus> ParseSolveStatus(std::string_view name);

/// Everything one solve produced, besides u itself.
struct SolveReport {
  SolveStatus status = SolveStatus::kNotRun;
  /// The library's own return code and message, unchanged (for reports).
  /// The message points to static or solver-owned storage valid until the
  /// next call on the same solver.
  int native_code = 0;
  std::string_view native_message;
  /// Iterations as the backend counts them (for `lm`: updates applied).
  int iterations = 0;
  /// Calls to ResidualFunction::Evaluate with h (resp. J) requested, counted
  /// by the harness around the backend. The harness's own residual check is
  /// not included.
  int residual_evaluations = 0;
  int jacobian_evaluations = 0;
  /// ||h(u_out)||_2, recomputed by the harness (eta in the paper).
  double residual_norm = 0.0;
  /// ||u_out - u_in||_2.
  double step_norm = 0.0;
  /// Wall time of the backend call, steady clock, seconds (tau).
  double solve_time_s = 0.0;
};

}  // namespace herdbench
