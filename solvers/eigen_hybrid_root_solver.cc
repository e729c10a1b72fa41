// This translation unit includes <unsupported/Eigen/NonLinearOptimization>
// only: it cannot share a TU with <unsupported/Eigen/LevenbergMarquardt>
// (both define Eigen::LevenbergMarquardtSpace::Status).
#include "solvers/eigen_hybrid_root_solver.h"

#include <unsupported/Eigen/NonLinearOptimization>

#include <chrono>

#include "solvers/backend_factories.h"

namespace herdbench {
namespace eigen_hybrid_detail {

/// hybrj's functor: forwards to the ResidualFunction of the current solve.
/// A negative return aborts hybrj (UserAsked); the reason is recorded.
struct Functor {
  ResidualFunction* problem = nullptr;
  bool evaluation_failed = false;
  bool nonfinite_point = false;

  void Begin(ResidualFunction& p) {
    problem = &p;
    evaluation_failed = false;
    nonfinite_point = false;
  }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& fvec) {
    return Check(x, problem->Evaluate(x.data(), fvec.data(), nullptr) &&
                        fvec.allFinite());
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& fjac) {
    return Check(x, problem->Evaluate(x.data(), nullptr, fjac.data()) &&
                        fjac.allFinite());
  }

 private:
  /// 0 when the call succeeded, -1 (abort) otherwise; a non-finite x is
  /// reported as a numerical failure, not an evaluation failure.
  int Check(const Eigen::VectorXd& x, bool evaluated) {
    if (!x.allFinite()) {
      nonfinite_point = true;
      return -1;
    }
    if (!evaluated) {
      evaluation_failed = true;
      return -1;
    }
    return 0;
  }
};

/// The functor, the solver that references it, and the iterate buffer.
struct Workspace {
  explicit Workspace(int n) : solver(functor), x(n) {}
  Functor functor;
  Eigen::HybridNonLinearSolver<Functor> solver;
  Eigen::VectorXd x;
};

}  // namespace eigen_hybrid_detail

namespace {

using HStatus = Eigen::HybridNonLinearSolverSpace::Status;

const char* StatusName(HStatus status) {
  switch (status) {
    case Eigen::HybridNonLinearSolverSpace::Running:
      return "Running";
    case Eigen::HybridNonLinearSolverSpace::ImproperInputParameters:
      return "ImproperInputParameters";
    case Eigen::HybridNonLinearSolverSpace::RelativeErrorTooSmall:
      return "RelativeErrorTooSmall";
    case Eigen::HybridNonLinearSolverSpace::TooManyFunctionEvaluation:
      return "TooManyFunctionEvaluation";
    case Eigen::HybridNonLinearSolverSpace::TolTooSmall:
      return "TolTooSmall";
    case Eigen::HybridNonLinearSolverSpace::NotMakingProgressJacobian:
      return "NotMakingProgressJacobian";
    case Eigen::HybridNonLinearSolverSpace::NotMakingProgressIterations:
      return "NotMakingProgressIterations";
    case Eigen::HybridNonLinearSolverSpace::UserAsked:
      return "UserAsked";
  }
  return "unknown status";
}

SolveStatus MapStatus(HStatus status,
                      const eigen_hybrid_detail::Functor& functor) {
  switch (status) {
    case Eigen::HybridNonLinearSolverSpace::RelativeErrorTooSmall:
      return SolveStatus::kConverged;
    case Eigen::HybridNonLinearSolverSpace::TooManyFunctionEvaluation:
      return SolveStatus::kMaxIterations;
    case Eigen::HybridNonLinearSolverSpace::TolTooSmall:
    case Eigen::HybridNonLinearSolverSpace::NotMakingProgressJacobian:
    case Eigen::HybridNonLinearSolverSpace::NotMakingProgressIterations:
      return SolveStatus::kStalled;
    case Eigen::HybridNonLinearSolverSpace::UserAsked:
      return functor.nonfinite_point ? SolveStatus::kNumericalFailure
                                     : SolveStatus::kEvaluationFailed;
    default:  // ImproperInputParameters (Setup validates), Running
      return SolveStatus::kNumericalFailure;
  }
}

}  // namespace

EigenHybridRootSolver::EigenHybridRootSolver() = default;
EigenHybridRootSolver::~EigenHybridRootSolver() = default;

std::string EigenHybridRootSolver::library_version() const {
  return "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
         std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION) +
         " unsupported/NonLinearOptimization (MINPACK hybrj port)";
}

void EigenHybridRootSolver::DoSetup(const ProblemSize& size,
                                    const CommonOptions& common,
                                    BackendOptions& options) {
  const double factor = options.GetDouble("factor", 100.0, 1e-6, 1e6);
  auto ws = std::make_unique<eigen_hybrid_detail::Workspace>(size.num_unknowns);
  auto& p = ws->solver.parameters;
  p.factor = factor;
  p.xtol = common.step_tolerance;
  p.maxfev = static_cast<Eigen::DenseIndex>(common.max_iterations) + 1;
  ws_ = std::move(ws);
}

void EigenHybridRootSolver::DoSolve(ResidualFunction& problem,
                                    Eigen::Ref<Eigen::VectorXd> u,
                                    SolveReport& report) {
  using Clock = std::chrono::steady_clock;
  const CommonOptions& opt = common_options();
  const auto start = Clock::now();
  auto& ws = *ws_;
  ws.functor.Begin(problem);
  ws.x = u;
  HStatus status = ws.solver.solveInit(ws.x);
  bool time_out = false;
  const auto small = [&] { return ws.solver.fnorm <= opt.residual_tolerance; };
  while (status == Eigen::HybridNonLinearSolverSpace::Running && !small()) {
    if (opt.time_limit_s > 0 &&
        std::chrono::duration<double>(Clock::now() - start).count() >
            opt.time_limit_s) {
      time_out = true;
      break;
    }
    status = ws.solver.solveOneStep(ws.x);
  }
  u = ws.x;  // hybrj moves x only on successful steps: always finite
  report.iterations = static_cast<int>(ws.solver.nfev) - 1;
  if (report.iterations < 0) report.iterations = 0;
  report.native_code = static_cast<int>(status);
  if (status == Eigen::HybridNonLinearSolverSpace::Running) {
    report.status = time_out ? SolveStatus::kTimeLimit : SolveStatus::kConverged;
    report.native_message = time_out
                                ? "Running (stopped: time limit)"
                                : "Running (stopped: residual below tolerance)";
    return;
  }
  report.status = MapStatus(status, ws.functor);
  report.native_message = StatusName(status);
}

std::unique_ptr<RootSolver> MakeEigenHybridRootSolver() {
  return std::make_unique<EigenHybridRootSolver>();
}

}  // namespace herdbench
