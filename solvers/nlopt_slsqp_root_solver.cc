#include "solvers/nlopt_slsqp_root_solver.h"

#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <string>

#include "solvers/backend_factories.h"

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
  return "NLopt " + std::to_string(major) + "." + std::to_string(minor) +
         "." + std::to_string(bugfix);
}

bool AllFinite(const double* values, long count) {
  for (long i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

}  // namespace nlopt_internal

NloptSlsqpRootSolver::NloptSlsqpRootSolver() = default;
NloptSlsqpRootSolver::~NloptSlsqpRootSolver() = default;

std::string NloptSlsqpRootSolver::library_version() const {
  return nlopt_internal::LibraryVersion() + " (LD_SLSQP)";
}

void NloptSlsqpRootSolver::DoSetup(const ProblemSize& size,
                                   const CommonOptions& common,
                                   BackendOptions& options) {
  const int max_evaluations =
      options.GetInt("max_evaluations", 0, 0, 1000000000);
  const int m = size.num_equations;
  const int n = size.num_unknowns;
  // A fresh opt each Setup: nlopt::opt's callback data point at the opt
  // object itself, so it lives behind a pointer and is never copied.
  opt_ = std::make_unique<nlopt::opt>(nlopt::LD_SLSQP, n);
  opt_->set_min_objective(&Objective, this);
  const double tol = common.residual_tolerance / std::sqrt(double(m));
  opt_->add_equality_mconstraint(&Constraints, this,
                                 std::vector<double>(m, tol));
  opt_->set_xtol_abs(common.step_tolerance);
  opt_->set_stopval(common.step_tolerance > 0
                        ? 0.5 * common.step_tolerance * common.step_tolerance
                        : -HUGE_VAL);
  opt_->set_maxeval(max_evaluations > 0 ? max_evaluations
                                        : common.max_iterations);
  opt_->set_maxtime(common.time_limit_s);
  x_.assign(n, 0.0);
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
    ok = !self->evaluation_failed_ &&
         self->problem_->Evaluate(x, result, J) &&
         nlopt_internal::AllFinite(result, m) &&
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
  anchor_ = u;
  last_good_ = u;
  Eigen::Map<Eigen::VectorXd>(x_.data(), u.size()) = u;
  const int code = nlopt_internal::RunOptimize(*opt_, x_);
  problem_ = nullptr;
  const auto verdict = nlopt_internal::MapResult(code, evaluation_failed_);
  report.status = verdict.status;
  report.native_code = code;
  report.native_message = verdict.message;
  report.iterations = opt_->get_numevals();
  const Eigen::Map<const Eigen::VectorXd> x(x_.data(), u.size());
  if (evaluation_failed_ || !x.allFinite()) {
    u = last_good_;
  } else {
    u = x;
  }
}

std::unique_ptr<RootSolver> MakeNloptSlsqpRootSolver() {
  return std::make_unique<NloptSlsqpRootSolver>();
}

}  // namespace herdbench
