#include "solvers/nlopt_slsqp_root_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <nlopt.hpp>

#include "solvers/warm_start_settings.h"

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
std::string NloptSlsqpRootSolver::library_version() const { return NloptSlsqpVersion(); }

void NloptSlsqpRootSolver::DoSetup(const ProblemSize& size,
                                   const CommonOptions& common,
                                   BackendOptions& options) {
  const bool warm = common.profile == SettingsProfile::kWarmStart;
  const int max_evaluations =
      options.GetInt("max_evaluations", 0, 0, 1000000000);
  // warm-start: bounds u_k +- 1 m (SLSQP takes bounds natively) and the
  // step test in units of u; NLopt's defaults have neither.
  box_half_width_ = options.GetDouble("box_half_width", 0.0, 0.0,
                                      1e9);  // no bounds in either profile
  const double xtol = options.GetDouble(
      "xtol_abs", warm ? common.step_tolerance : 0.0, 0.0, 1e9);
  const int m = size.num_equations;
  const int n = size.num_unknowns;
  // A fresh opt each Setup: nlopt::opt's callback data point at the opt
  // object itself, so it lives behind a pointer and is never copied.
  opt_ = std::make_unique<nlopt::opt>(nlopt::LD_SLSQP, n);
  opt_->set_min_objective(&Objective, this);
  // The constraint tolerance is part of the convergence test's mapping:
  // |h_i| <= tol / sqrt(m) for all i implies ||h||_2 <= tol.
  const double tol = common.residual_tolerance / std::sqrt(double(m));
  opt_->add_equality_mconstraint(&Constraints, this,
                                 std::vector<double>(m, tol));
  if (xtol > 0) opt_->set_xtol_abs(xtol);
  if (max_evaluations > 0) opt_->set_maxeval(max_evaluations);
  opt_->set_maxtime(common.time_limit_s);
  tests_.Setup(n, common.residual_tolerance, common.max_iterations);
  x_.assign(n, 0.0);
  lower_.assign(n, -HUGE_VAL);
  upper_.assign(n, HUGE_VAL);
  anchor_.resize(n);
  last_good_.resize(n);
  J_.resize(m, n);
}

double NloptSlsqpRootSolver::Objective(unsigned n, const double* x,
                                       double* grad, void* data) {
  auto* self = static_cast<NloptSlsqpRootSolver*>(data);
  Eigen::Map<const Eigen::VectorXd> xv(x, n);
  if (grad != nullptr) {
    Eigen::Map<Eigen::VectorXd>(grad, n) = xv - self->anchor_;
  }
  return 0.5 * (xv - self->anchor_).squaredNorm();
}

void NloptSlsqpRootSolver::Constraints(unsigned m, double* result, unsigned n,
                                       const double* x, double* grad,
                                       void* data) {
  auto* self = static_cast<NloptSlsqpRootSolver*>(data);
  double* J = grad != nullptr ? self->J_.data() : nullptr;
  bool ok = false;
  try {
    // A residual whose norm overflows counts as failed too: SLSQP's
    // subproblem then loops on infinities without calling back.
    ok = !self->evaluation_failed_ && self->problem_->Evaluate(x, result, J) &&
         nlopt_internal::AllFinite(result, m) &&
         std::isfinite(
             Eigen::Map<const Eigen::VectorXd>(result, m).squaredNorm()) &&
         (J == nullptr || self->J_.allFinite());
  } catch (...) {
    ok = false;
  }
  if (!ok) {
    self->evaluation_failed_ = true;
    self->opt_->force_stop();
    for (unsigned i = 0; i < m; ++i) result[i] = HUGE_VAL;
    return;
  }
  self->last_good_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  if (self->tests_.Check(x, Eigen::Map<const Eigen::VectorXd>(result, m).norm(),
                         grad != nullptr)) {
    self->opt_->force_stop();
  }
  if (grad != nullptr) {
    // NLopt wants grad[i * n + j] = dc_i/dx_j (row-major m x n), which is
    // the memory layout of the column-major n x m matrix J^T.
    Eigen::Map<Eigen::MatrixXd>(grad, n, m) = self->J_.transpose();
  }
}

void NloptSlsqpRootSolver::DoSolve(ResidualFunction& problem,
                                   Eigen::Ref<Eigen::VectorXd> u,
                                   SolveReport& report) {
  problem_ = &problem;
  evaluation_failed_ = false;
  tests_.Begin();
  anchor_ = u;
  last_good_ = u;
  Eigen::Map<Eigen::VectorXd>(x_.data(), u.size()) = u;
  nlopt_internal::SetSolveBox(*opt_, u, box_half_width_, *this, lower_,
                              upper_, bounded_);
  const int code = nlopt_internal::RunOptimize(*opt_, x_);
  problem_ = nullptr;
  nlopt_internal::FinishSolve(code, evaluation_failed_, tests_, x_, last_good_,
                              u, report);
}

const BackendDescriptor& NloptSlsqpBackendDescriptor() {
  static const BackendDescriptor descriptor = WithLibrary<NloptSlsqpRootSolver>(
      kNloptSlsqpIdentity, &NloptSlsqpVersion, &MakeDirectNloptSlsqp);
  return descriptor;
}

}  // namespace herdbench
