#include <herdbench/solvers/ceres_root_solver.h>

#include <ceres/ceres.h>
#include <ceres/version.h>

#include <limits>
#include <utility>

#include <herdbench/solvers/checked_residual.h>
#include <herdbench/solvers/ceres_adapter.h>

namespace herdbench {
namespace ceres_detail {

/// The backend's residual for the adapter: the ResidualFunction of the
/// current solve with the wrapper's checks (checked_residual.h). Returns
/// false (and records it) at a non-finite point and when the evaluation
/// fails, throws or returns non-finite values.
struct CheckedResidual {
  ResidualFunction* problem = nullptr;
  int m = 0;
  int n = 0;
  bool failed = false;

  bool operator()(const double* u, double* h, double* J) {
    const bool ok = checked_residual::PointIsFinite(u, n) &&
                    checked_residual::EvaluateChecked(*problem, m, n, u, h, J);
    if (!ok) failed = true;
    return ok;
  }
};

/// The checked residual and the adapter, built in Setup.
struct Workspace {
  Workspace(int m, int n, const CommonOptions& common, const Settings& settings)
      : adapter(m, n, common, settings) {
    checked.m = m;
    checked.n = n;
  }
  CheckedResidual checked;
  Adapter<CheckedResidual> adapter;
};

}  // namespace ceres_detail

namespace {

SolveStatus MapTermination(const ceres::Solver::Summary& summary,
                           bool evaluation_failed) {
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS:
      return SolveStatus::kConverged;
    case ceres::NO_CONVERGENCE:
      return summary.message.rfind("Maximum solver time", 0) == 0
                 ? SolveStatus::kTimeLimit
                 : SolveStatus::kMaxIterations;
    case ceres::FAILURE:
      return evaluation_failed ? SolveStatus::kEvaluationFailed
                               : SolveStatus::kNumericalFailure;
    default:  // USER_FAILURE: no callback of ours asks for it
      return SolveStatus::kNumericalFailure;
  }
}

}  // namespace

CeresRootSolver::CeresRootSolver() = default;
CeresRootSolver::~CeresRootSolver() = default;

static std::string CeresVersion() {
  return std::string("Ceres Solver ") + CERES_VERSION_STRING;
}
std::string CeresRootSolver::library_version() const {
  return CeresVersion();
}

void CeresRootSolver::DoSetup(const ProblemSize& size,
                              const CommonOptions& common,
                              BackendOptions& options) {
  const bool warm = common.profile == SettingsProfile::kWarmStart;
  const ceres::Solver::Options defaults;
  // Library defaults: what ceres::Solver::Options says (Debian's build:
  // SPARSE_NORMAL_CHOLESKY, LM, radius 1e4, the three tolerances below).
  const std::string linear = options.GetChoice(
      "linear_solver", warm ? "dense_qr" : "sparse_normal_cholesky",
      {"dense_qr", "dense_normal_cholesky", "sparse_normal_cholesky"});
  const std::string region = options.GetChoice(
      "trust_region", "levenberg_marquardt", {"levenberg_marquardt", "dogleg"});
  const double radius =
      options.GetDouble("initial_trust_region_radius",
                        warm ? CeresWarmStart::kInitialTrustRegionRadius
                             : defaults.initial_trust_region_radius,
                        1e-12, 1e32);
  const double function_tolerance = options.GetDouble(
      "function_tolerance",
      warm ? CeresWarmStart::kFunctionTolerance : defaults.function_tolerance,
      0.0, 1.0);
  const double gradient_tolerance = options.GetDouble(
      "gradient_tolerance",
      warm ? CeresWarmStart::kGradientTolerance : defaults.gradient_tolerance,
      0.0, 1.0);
  ceres_detail::Settings settings;
  settings.linear_solver = linear == "dense_qr" ? ceres::DENSE_QR
                           : linear == "dense_normal_cholesky"
                               ? ceres::DENSE_NORMAL_CHOLESKY
                               : ceres::SPARSE_NORMAL_CHOLESKY;
  settings.trust_region =
      region == "dogleg" ? ceres::DOGLEG : ceres::LEVENBERG_MARQUARDT;
  settings.initial_trust_region_radius = radius;
  settings.function_tolerance = function_tolerance;
  settings.gradient_tolerance = gradient_tolerance;
  // warm-start: the step test in units of u, per solve (< 0).
  settings.parameter_tolerance = warm ? -1.0 : defaults.parameter_tolerance;
  if (options.Has("parameter_tolerance")) {
    settings.parameter_tolerance =
        options.GetDouble("parameter_tolerance", 0.0, 0.0, 1.0);
  }
  ws_ = std::make_unique<ceres_detail::Workspace>(
      size.num_equations, size.num_unknowns, common, settings);
}

namespace {

/// The stopping test and a short name for Ceres' CONVERGENCE message.
std::pair<StopTest, const char*> ConvergenceTest(const std::string& message) {
  if (message.rfind("Parameter tolerance", 0) == 0) {
    return {StopTest::kStep, "parameter_tolerance"};
  }
  if (message.rfind("Gradient tolerance", 0) == 0) {
    return {StopTest::kLibrary, "gradient_tolerance"};
  }
  if (message.rfind("Function tolerance", 0) == 0) {
    return {StopTest::kLibrary, "function_tolerance"};
  }
  return {StopTest::kLibrary, "CONVERGENCE"};
}

}  // namespace

void CeresRootSolver::DoSolve(ResidualFunction& problem,
                              Eigen::Ref<Eigen::VectorXd> u,
                              SolveReport& report) {
  ceres_detail::Workspace& ws = *ws_;
  if (has_bounds() || bounded_) {
    // Per-solve bounds on the one parameter block; after a bounded solve,
    // an unbounded one clears them back to Ceres' "no bound".
    constexpr double kNone = std::numeric_limits<double>::max();
    for (int j = 0; j < u.size(); ++j) {
      ws.adapter.SetBounds(j, has_bounds() ? lower_bounds()[j] : -kNone,
                           has_bounds() ? upper_bounds()[j] : kNone);
    }
    bounded_ = has_bounds();
  }
  ws.checked.problem = &problem;
  ws.checked.failed = false;
  const ceres::Solver::Summary& s = ws.adapter.Solve(ws.checked, u);
  const bool evaluation_failed = ws.checked.failed;
  report.status = MapTermination(s, evaluation_failed);
  report.native_code = static_cast<int>(s.termination_type);
  report.native_message = s.message;
  switch (s.termination_type) {
    case ceres::USER_SUCCESS:
      report.stopped_by = StopTest::kResidual;
      report.native_message = "residual below tolerance";
      break;
    case ceres::CONVERGENCE: {
      const auto [test, name] = ConvergenceTest(s.message);
      report.stopped_by = test;
      report.native_message = name;
      break;
    }
    case ceres::NO_CONVERGENCE:
      report.stopped_by = report.status == SolveStatus::kTimeLimit
                              ? StopTest::kTimeLimit
                              : StopTest::kMaxIterations;
      break;
    default:
      report.stopped_by = StopTest::kFailure;
      report.native_message =
          evaluation_failed ? "evaluation_failed" : "FAILURE";
      break;
  }
  report.iterations = ws.adapter.iterations();
}

const BackendDescriptor& CeresBackendDescriptor() {
  static const BackendDescriptor descriptor = WithLibrary<CeresRootSolver>(
      kCeresIdentity, &CeresVersion, &MakeDirectCeres);
  return descriptor;
}

}  // namespace herdbench
