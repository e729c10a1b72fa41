// This translation unit includes <unsupported/Eigen/NonLinearOptimization>
// only: it cannot share a TU with <unsupported/Eigen/LevenbergMarquardt>
// (both define Eigen::LevenbergMarquardtSpace::Status).
#include <herdbench/solvers/eigen_hybrid_root_solver.h>

#include <chrono>

#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/checked_residual.h>
#include <herdbench/solvers/eigen_hybrid_adapter.h>
#include <herdbench/solvers/warm_start_settings.h>

namespace herdbench {
namespace eigen_hybrid_detail {

/// The backend's residual for the adapter: the ResidualFunction of the
/// current solve with the wrapper's checks. A failed or non-finite
/// evaluation returns false (aborting hybrj) and is recorded; a non-finite
/// point is reported as a numerical failure, not an evaluation failure.
struct CheckedResidual {
  ResidualFunction* problem = nullptr;
  int m = 0, n = 0;
  bool evaluation_failed = false;
  bool nonfinite_point = false;

  bool operator()(const double* x, double* h, double* J) {
    const bool evaluated =
        checked_residual::EvaluateChecked(*problem, m, n, x, h, J);
    if (!checked_residual::PointIsFinite(x, n)) {
      nonfinite_point = true;
      return false;
    }
    if (!evaluated) {
      evaluation_failed = true;
      return false;
    }
    return true;
  }
};

/// The checked residual and the adapter, built in Setup.
struct Workspace {
  Workspace(int n, double factor, long max_iterations)
      : adapter(n, factor, max_iterations) {
    checked.m = checked.n = n;
  }
  CheckedResidual checked;
  Adapter<CheckedResidual> adapter;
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

std::string EigenHybridRootSolver::library_version() const {
  return EigenHybridVersion();
}

void EigenHybridRootSolver::DoSetup(const ProblemSize& size,
                                    const CommonOptions& common,
                                    BackendOptions& options) {
  const bool warm = common.profile == SettingsProfile::kWarmStart;
  const Eigen::HybridNonLinearSolver<eigen_hybrid_detail::Functor<
      eigen_hybrid_detail::CheckedResidual>>::Parameters defaults;
  // warm-start: a first trust region of 0.1 ||D u_in|| instead of 100
  // ||D u_in|| (MINPACK's documentation suggests 0.1-100 and a smaller value
  // when the start is close: here it is the last sample's root), and the
  // step test in units of u.
  const double factor = options.GetDouble(
      "factor", warm ? EigenHybridWarmStart::kFactor : defaults.factor, 1e-6,
      1e6);
  relative_xtol_ = warm ? -1.0 : defaults.xtol;
  if (options.Has("xtol")) relative_xtol_ = options.GetDouble("xtol", 0, 0, 1);
  ws_ = std::make_unique<eigen_hybrid_detail::Workspace>(
      size.num_unknowns, factor, common.max_iterations);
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
  const double xtol = relative_xtol_ >= 0
                          ? relative_xtol_
                          : opt.step_tolerance / (u.norm() + 1.0);
  ws.checked.problem = &problem;
  ws.checked.evaluation_failed = ws.checked.nonfinite_point = false;
  bool time_out = false;
  const HStatus status =
      ws.adapter.Solve(ws.checked, u, xtol, opt.residual_tolerance, [&] {
        time_out = opt.time_limit_s > 0 &&
                   std::chrono::duration<double>(Clock::now() - start).count() >
                       opt.time_limit_s;
        return !time_out;
      });
  const auto& f = ws.adapter.functor();
  const auto& c = ws.checked;
  report.iterations = static_cast<int>(f.trials());
  report.native_code = static_cast<int>(status);
  report.native_message = StatusName(status);
  if (f.residual_reached) {
    report.status = SolveStatus::kConverged;
    report.stopped_by = StopTest::kResidual;
    report.native_message = "residual below tolerance";
    return;
  }
  if (time_out) {
    report.status = SolveStatus::kTimeLimit;
    report.stopped_by = StopTest::kTimeLimit;
  } else if (f.budget_reached) {
    report.status = SolveStatus::kMaxIterations;
    report.stopped_by = StopTest::kMaxIterations;
  } else if (c.nonfinite_point || c.evaluation_failed) {
    report.status = c.nonfinite_point ? SolveStatus::kNumericalFailure
                                      : SolveStatus::kEvaluationFailed;
    report.stopped_by = StopTest::kFailure;
    report.native_message =
        c.nonfinite_point ? "nonfinite_trial_point" : "evaluation_failed";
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
      "eigen-hybrid",
      "Eigen (unsupported NonLinearOptimization)",
      "",
      {Capability::kNeedsJacobian, Capability::kThreadSafe},
      &EigenHybridVersion,
      &MakeSolverOf<EigenHybridRootSolver>,
      OptionSchema::Of(kEigenHybridOptions),
      &MakeDirectEigenHybrid};
  return descriptor;
}

std::string_view EigenHybridRootSolver::name() const {
  return EigenHybridBackendDescriptor().name;
}

CapabilitySet EigenHybridRootSolver::capabilities() const {
  return EigenHybridBackendDescriptor().capabilities;
}

}  // namespace herdbench
