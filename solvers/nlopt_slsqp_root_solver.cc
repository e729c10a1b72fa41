#include <herdbench/solvers/nlopt_slsqp_root_solver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <nlopt.hpp>

#include <herdbench/solvers/nlopt_backend_workspace.h>

namespace herdbench {
namespace nlopt_internal {

Verdict MapResult(int code, bool callback_failed) {
  // A failed evaluation decides the verdict whatever code follows: NLopt's
  // Fortran-derived codes (LBFGS, TNEWTON) ignore force_stop and end with
  // FAILURE or a line-search code instead of FORCED_STOP.
  if (callback_failed) {
    return {SolveStatus::kEvaluationFailed,
            code == nlopt::FORCED_STOP
                ? "NLOPT_FORCED_STOP (residual evaluation failed)"
                : "residual evaluation failed"};
  }
  switch (code) {
    case nlopt::SUCCESS:
      return {SolveStatus::kConverged, "NLOPT_SUCCESS"};
    case nlopt::STOPVAL_REACHED:
      return {SolveStatus::kConverged, "NLOPT_STOPVAL_REACHED"};
    case nlopt::FTOL_REACHED:
      return {SolveStatus::kConverged, "NLOPT_FTOL_REACHED"};
    case nlopt::XTOL_REACHED:
      return {SolveStatus::kConverged, "NLOPT_XTOL_REACHED"};
    case nlopt::MAXEVAL_REACHED:
      return {SolveStatus::kMaxIterations, "NLOPT_MAXEVAL_REACHED"};
    case nlopt::MAXTIME_REACHED:
      return {SolveStatus::kTimeLimit, "NLOPT_MAXTIME_REACHED"};
    case nlopt::ROUNDOFF_LIMITED:
      return {SolveStatus::kStalled, "NLOPT_ROUNDOFF_LIMITED"};
    case nlopt::FORCED_STOP:
      return {SolveStatus::kNumericalFailure, "NLOPT_FORCED_STOP"};
    case nlopt::INVALID_ARGS:
      return {SolveStatus::kNumericalFailure, "NLOPT_INVALID_ARGS"};
    case nlopt::OUT_OF_MEMORY:
      return {SolveStatus::kNumericalFailure, "NLOPT_OUT_OF_MEMORY"};
    case nlopt::FAILURE:
      return {SolveStatus::kNumericalFailure, "NLOPT_FAILURE"};
    default:
      return {SolveStatus::kNumericalFailure, "unknown nlopt_result"};
  }
}

int RunOptimize(nlopt::opt& opt, std::vector<double>& x) noexcept {
  double f = 0.0;
  try {
    return opt.optimize(x, f);
  } catch (...) {
    // Every negative code throws; last_optimize_result() keeps it. If the
    // throw came from the dimension check, the result is still FAILURE.
  }
  try {
    return opt.last_optimize_result();
  } catch (...) {
    return nlopt::FAILURE;
  }
}

std::string LibraryVersion() {
  int major = 0, minor = 0, bugfix = 0;
  nlopt::version(major, minor, bugfix);
  return "NLopt " + std::to_string(major) + "." + std::to_string(minor) + "." +
         std::to_string(bugfix);
}

bool AllFinite(const double* values, long count) {
  for (long i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

void SetSolveBox(nlopt::opt& opt, const Eigen::Ref<const Eigen::VectorXd>& u,
                 double half_width, const RootSolver& solver,
                 std::vector<double>& lower, std::vector<double>& upper,
                 bool& bounded) {
  const bool around = half_width > 0;
  if (!around && !solver.has_bounds() && !bounded) return;
  for (int j = 0; j < u.size(); ++j) {
    lower[j] = around ? u[j] - half_width : -HUGE_VAL;
    upper[j] = around ? u[j] + half_width : HUGE_VAL;
    if (solver.has_bounds()) {
      lower[j] = std::max(lower[j], solver.lower_bounds()[j]);
      upper[j] = std::min(upper[j], solver.upper_bounds()[j]);
    }
  }
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  bounded = around || solver.has_bounds();
}

void FinishSolve(int code, bool evaluation_failed, const CallbackTests& tests,
                 const std::vector<double>& x_out,
                 const Eigen::VectorXd& last_good,
                 Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) {
  report.native_code = code;
  report.iterations = tests.iterations();
  const Eigen::Map<const Eigen::VectorXd> x(x_out.data(), u.size());
  if (evaluation_failed) {
    const Verdict verdict = MapResult(code, true);
    report.status = verdict.status;
    report.native_message = verdict.message;
    report.stopped_by = StopTest::kFailure;
    u = last_good;
  } else if (tests.residual_reached() || tests.budget_reached()) {
    const bool residual = tests.residual_reached();
    report.status =
        residual ? SolveStatus::kConverged : SolveStatus::kMaxIterations;
    report.stopped_by =
        residual ? StopTest::kResidual : StopTest::kMaxIterations;
    report.native_message =
        residual ? "residual below tolerance" : "k_max iterations";
    u = tests.stop_point();
  } else if (tests.looping()) {
    report.status = SolveStatus::kStalled;
    report.stopped_by = StopTest::kLibrary;
    report.native_message = "line_search_without_progress";
    u = tests.stop_point();
  } else {
    const Verdict verdict = MapResult(code, false);
    report.status = verdict.status;
    report.native_message = verdict.message;
    switch (code) {
      case nlopt::XTOL_REACHED:
        report.stopped_by = StopTest::kStep;
        break;
      case nlopt::MAXTIME_REACHED:
        report.stopped_by = StopTest::kTimeLimit;
        break;
      case nlopt::MAXEVAL_REACHED:
        report.stopped_by = StopTest::kMaxIterations;
        break;
      case nlopt::SUCCESS:
      case nlopt::STOPVAL_REACHED:
      case nlopt::FTOL_REACHED:
      case nlopt::ROUNDOFF_LIMITED:
        report.stopped_by = StopTest::kLibrary;
        break;
      default:
        report.stopped_by = StopTest::kFailure;
        break;
    }
    u = x.allFinite() ? Eigen::VectorXd(x) : last_good;
  }
}

}  // namespace nlopt_internal

NloptSlsqpRootSolver::NloptSlsqpRootSolver() = default;
NloptSlsqpRootSolver::~NloptSlsqpRootSolver() = default;

static std::string NloptSlsqpVersion() {
  return nlopt_internal::LibraryVersion() + " (LD_SLSQP)";
}
std::string NloptSlsqpRootSolver::library_version() const {
  return NloptSlsqpVersion();
}

void NloptSlsqpRootSolver::DoSetup(const ProblemSize& size,
                                   const CommonOptions& common,
                                   BackendOptions& options) {
  const bool warm = common.profile == SettingsProfile::kWarmStart;
  const int max_evaluations =
      options.GetInt("max_evaluations", 0, 0, 1000000000);
  // warm-start: bounds u_k +- 1 m (SLSQP takes bounds natively) and the
  // step test in units of u; NLopt's defaults have neither.
  const double box_half_width =
      options.GetDouble("box_half_width", 0.0, 0.0,
                        1e9);  // no bounds in either profile
  const double xtol = options.GetDouble(
      "xtol_abs", warm ? common.step_tolerance : 0.0, 0.0, 1e9);
  nlopt_internal::Settings settings;
  settings.xtol_abs = xtol;
  settings.max_evaluations = max_evaluations;
  // A fresh adapter each Setup (NLopt's callback data point into it).
  ws_ = std::make_unique<nlopt_internal::Workspace>(
      nlopt_internal::Formulation::kClosestRoot, size.num_equations,
      size.num_unknowns, common, settings, box_half_width);
}

void NloptSlsqpRootSolver::DoSolve(ResidualFunction& problem,
                                   Eigen::Ref<Eigen::VectorXd> u,
                                   SolveReport& report) {
  ws_->Solve(*this, problem, u, report);
}

const BackendDescriptor& NloptSlsqpBackendDescriptor() {
  static const BackendDescriptor descriptor = WithLibrary<NloptSlsqpRootSolver>(
      kNloptSlsqpIdentity, &NloptSlsqpVersion, &MakeDirectNloptSlsqp);
  return descriptor;
}

}  // namespace herdbench
