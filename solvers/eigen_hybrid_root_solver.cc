// This translation unit includes <unsupported/Eigen/NonLinearOptimization>
// only: it cannot share a TU with <unsupported/Eigen/LevenbergMarquardt>
// (both define Eigen::LevenbergMarquardtSpace::Status).
#include "solvers/eigen_hybrid_root_solver.h"

#include <unsupported/Eigen/NonLinearOptimization>

#include <chrono>

#include "solvers/backend_descriptor.h"
#include "solvers/warm_start_settings.h"

namespace herdbench {
namespace eigen_hybrid_detail {

/// hybrj's functor: forwards to the ResidualFunction of the current solve
/// and applies the comparison's tests after every single evaluation (hybrj
/// runs several Broyden steps inside one solveOneStep call, so testing
/// between calls would miss them). A negative return aborts hybrj
/// (UserAsked); the reason is recorded.
///  - residual test: a point with ||h||_2 <= residual_tolerance is recorded
///    in `converged_x` and ends the solve;
///  - iteration budget: the (max_trials + 1)-th trial evaluation is refused,
///    so hybrj ends at its last accepted iterate.
struct Functor {
  ResidualFunction* problem = nullptr;
  double residual_tolerance = 0.0;
  long max_trials = 0;
  long evaluations = 0;  // calls of operator(): 1 initial + trials
  bool evaluation_failed = false;
  bool nonfinite_point = false;
  bool residual_reached = false;
  bool budget_reached = false;
  Eigen::VectorXd converged_x;

  void Begin(ResidualFunction& p, double tolerance, long trials) {
    problem = &p;
    residual_tolerance = tolerance;
    max_trials = trials;
    evaluations = 0;
    evaluation_failed = nonfinite_point = false;
    residual_reached = budget_reached = false;
  }
  long trials() const { return evaluations > 0 ? evaluations - 1 : 0; }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& fvec) {
    if (evaluations > max_trials) {  // would be trial max_trials + 1
      budget_reached = true;
      return -1;
    }
    ++evaluations;
    const int code = Check(x, problem->Evaluate(x.data(), fvec.data(), nullptr) &&
                                  fvec.allFinite());
    if (code == 0 && fvec.norm() <= residual_tolerance) {
      converged_x = x;
      residual_reached = true;
      return -1;
    }
    return code;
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
  explicit Workspace(int n) : solver(functor), x(n) { functor.converged_x.resize(n); }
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

struct Verdict {
  SolveStatus status;
  StopTest test;
};

Verdict MapStatus(HStatus status) {
  switch (status) {
    case Eigen::HybridNonLinearSolverSpace::RelativeErrorTooSmall:
      return {SolveStatus::kConverged, StopTest::kStep};
    case Eigen::HybridNonLinearSolverSpace::TooManyFunctionEvaluation:
      return {SolveStatus::kMaxIterations, StopTest::kMaxIterations};
    case Eigen::HybridNonLinearSolverSpace::TolTooSmall:
    case Eigen::HybridNonLinearSolverSpace::NotMakingProgressJacobian:
    case Eigen::HybridNonLinearSolverSpace::NotMakingProgressIterations:
      return {SolveStatus::kStalled, StopTest::kLibrary};
    default:  // ImproperInputParameters (Setup validates), Running
      return {SolveStatus::kNumericalFailure, StopTest::kFailure};
  }
}

}  // namespace

EigenHybridRootSolver::EigenHybridRootSolver() = default;
EigenHybridRootSolver::~EigenHybridRootSolver() = default;

namespace {
std::string EigenHybridVersion() {
  return "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
         std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION) +
         " unsupported/NonLinearOptimization (MINPACK hybrj port)";
}
}  // namespace

std::string EigenHybridRootSolver::library_version() const { return EigenHybridVersion(); }

void EigenHybridRootSolver::DoSetup(const ProblemSize& size,
                                    const CommonOptions& common,
                                    BackendOptions& options) {
  const bool warm = common.profile == SettingsProfile::kWarmStart;
  const Eigen::HybridNonLinearSolver<eigen_hybrid_detail::Functor>::Parameters
      defaults;
  // warm-start: a first trust region of 0.1 ||D u_in|| instead of 100
  // ||D u_in|| (MINPACK's documentation suggests 0.1-100 and a smaller value
  // when the start is close: here it is the last sample's root), and the
  // step test in units of u.
  const double factor =
      options.GetDouble(
      "factor", warm ? EigenHybridWarmStart::kFactor : defaults.factor, 1e-6,
      1e6);
  relative_xtol_ = warm ? -1.0 : defaults.xtol;
  if (options.Has("xtol")) relative_xtol_ = options.GetDouble("xtol", 0, 0, 1);
  auto ws = std::make_unique<eigen_hybrid_detail::Workspace>(size.num_unknowns);
  auto& p = ws->solver.parameters;
  p.factor = factor;
  // Never fires first: the functor stops after max_iterations trials.
  p.maxfev = static_cast<Eigen::DenseIndex>(common.max_iterations) + 2;
  ws_ = std::move(ws);
}

void EigenHybridRootSolver::DoSolve(ResidualFunction& problem,
                                    Eigen::Ref<Eigen::VectorXd> u,
                                    SolveReport& report) {
  using Clock = std::chrono::steady_clock;
  const CommonOptions& opt = common_options();
  const auto start = Clock::now();
  auto& ws = *ws_;
  // hybrj stops when its trust region delta <= xtol ||D x||: with xtol =
  // epsilon / (||u_in|| + 1) that is a region of about epsilon in units of u.
  ws.solver.parameters.xtol =
      relative_xtol_ >= 0 ? relative_xtol_
                          : opt.step_tolerance / (u.norm() + 1.0);
  ws.functor.Begin(problem, opt.residual_tolerance, opt.max_iterations);
  ws.x = u;
  HStatus status = ws.solver.solveInit(ws.x);
  bool time_out = false;
  while (status == Eigen::HybridNonLinearSolverSpace::Running) {
    if (opt.time_limit_s > 0 &&
        std::chrono::duration<double>(Clock::now() - start).count() >
            opt.time_limit_s) {
      time_out = true;
      break;
    }
    status = ws.solver.solveOneStep(ws.x);
  }
  const auto& f = ws.functor;
  report.iterations = static_cast<int>(f.trials());
  report.native_code = static_cast<int>(status);
  report.native_message = StatusName(status);
  if (f.residual_reached) {
    u = f.converged_x;
    report.status = SolveStatus::kConverged;
    report.stopped_by = StopTest::kResidual;
    report.native_message = "residual below tolerance";
    return;
  }
  u = ws.x;  // hybrj moves x only on successful steps: always finite
  if (time_out) {
    report.status = SolveStatus::kTimeLimit;
    report.stopped_by = StopTest::kTimeLimit;
  } else if (f.budget_reached) {
    report.status = SolveStatus::kMaxIterations;
    report.stopped_by = StopTest::kMaxIterations;
  } else if (f.nonfinite_point || f.evaluation_failed) {
    report.status = f.nonfinite_point ? SolveStatus::kNumericalFailure
                                      : SolveStatus::kEvaluationFailed;
    report.stopped_by = StopTest::kFailure;
    report.native_message =
        f.nonfinite_point ? "nonfinite_trial_point" : "evaluation_failed";
  } else {
    const Verdict v = MapStatus(status);
    report.status = v.status;
    report.stopped_by = v.test;
  }
}

namespace {
constexpr OptionSpec kEigenHybridOptions[] = {
    {"factor", "double", "[1e-6, 1e6]", "0.1", "100", "1"},
    {"xtol", "double", "[0, 1]", "", "", "1e-10"},
};
}  // namespace

const BackendDescriptor& EigenHybridBackendDescriptor() {
  static const BackendDescriptor descriptor{
      "eigen-hybrid", "Eigen (unsupported NonLinearOptimization)", "",
      {Capability::kNeedsJacobian, Capability::kThreadSafe},
      &EigenHybridVersion,
      &MakeSolverOf<EigenHybridRootSolver>,
      OptionSchema::Of(kEigenHybridOptions), &MakeDirectEigenHybrid};
  return descriptor;
}

std::string_view EigenHybridRootSolver::name() const {
  return EigenHybridBackendDescriptor().name;
}

CapabilitySet EigenHybridRootSolver::capabilities() const {
  return EigenHybridBackendDescriptor().capabilities;
}

}  // namespace herdbench
