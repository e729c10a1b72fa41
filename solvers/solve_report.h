#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <herdbench/solvers/native_message.h>

namespace herdbench {

/// Uniform outcome of one RootSolver::Solve, shared by every backend.
///
/// The verdict is the harness's, not the library's: RootSolver::Solve
/// recomputes ||h(u)||_2 at the returned u and reports kConverged exactly when
/// that norm is finite and <= CommonOptions::residual_tolerance, whatever the
/// library said. Otherwise the backend's own reason is kept (kStalled when
/// the backend claimed success).
enum class SolveStatus {
  kConverged,         ///< ||h(u_out)||_2 <= residual_tolerance.
  kMaxIterations,     ///< The iteration budget (k_max) ran out.
  kTimeLimit,         ///< CommonOptions::time_limit_s ran out.
  kStalled,           ///< Stopped (step or progress too small) above tolerance.
  kNumericalFailure,  ///< Singular/indefinite linear algebra or non-finite u.
  kEvaluationFailed,  ///< The residual function returned false.
  kNotRun,            ///< Solve was not called or the solver is unavailable.
  /// The library itself flagged its iterate as infeasible or diverging
  /// (Ipopt's Infeasible_Problem_Detected, KINSOL's MXNEWT_5X under the
  /// library-defaults profile, ...): u is reset to the warm start, the
  /// iterate is never used as a root.
  kDiverged,
};

/// True for the statuses after which a controller must not use u as a root
/// (it holds its last command instead): numerical failure, evaluation
/// failure, not run, diverged.
bool IsHardFailure(SolveStatus status);

/// Which stopping test ended a solve (reported per solve and counted in
/// summary.json and the benchmark counters as `stopped_by`).
enum class StopTest {
  kNone,           ///< Not run.
  kResidual,       ///< ||h(u)||_2 <= residual_tolerance: the one convergence
                   ///< test every backend is given.
  kStep,           ///< A step-size test (the paper's epsilon and the
                   ///< libraries' step/parameter tolerances).
  kMaxIterations,  ///< k_max iterations.
  kTimeLimit,      ///< The wall-time budget.
  kLibrary,        ///< Another test of the library (gradient, cost change,
                   ///< line-search failure, ...): named by native_message.
  kFailure,        ///< A numerical or evaluation failure, or divergence:
                   ///< named by native_message.
};

/// Stable lower-case name used in trajectory.csv and reports.
std::string_view ToString(SolveStatus status);
/// Inverse of ToString; nullopt for an unknown name.
std::optional<SolveStatus> ParseSolveStatus(std::string_view name);

/// Everything one solve produced, besides u itself.
struct SolveReport {
  SolveStatus status = SolveStatus::kNotRun;
  /// The library's own return code and message (for reports). The message
  /// is a copy the report owns (at most NativeMessage::kCapacity
  /// characters), valid for as long as the report.
  int native_code = 0;
  NativeMessage native_message;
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
  /// The test that stopped the backend (set by the backend; the base fills
  /// it from the status when a backend leaves kNone).
  StopTest stopped_by = StopTest::kNone;
};

/// The `stopped_by` label of a solve: "residual", "step", "max_iterations",
/// "time_limit", "not_run", or for kLibrary / kFailure the library's native
/// message (e.g. "GRADIENT_TOO_SMALL", "KIN_LINESEARCH_NONCONV"). Stable
/// text, used as a key in summary.json and in benchmark counter names.
std::string StopLabel(const SolveReport& report);

}  // namespace herdbench
