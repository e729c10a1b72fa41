#include <herdbench/solvers/ceres_tiny_root_solver.h>

#include <ceres/tiny_solver.h>
#include <ceres/version.h>

#include <limits>

#include <herdbench/solvers/checked_residual.h>
#include <herdbench/solvers/ceres_tiny_adapter.h>

namespace herdbench {
namespace ceres_tiny_detail {

/// The backend's residual for the adapter: the ResidualFunction of the
/// current solve with the wrapper's checks (checked_residual.h) and failure
/// bookkeeping.
struct CheckedResidual {
  ResidualFunction* problem = nullptr;
  int m = 0;
  int n = 0;
  Eigen::VectorXd last_good;  // last x whose residual + Jacobian succeeded
  bool has_last_good = false;
  bool fatal_failure = false;  // failed at an accepted iterate (h + J)
  int trial_failures = 0;      // failed at a trial point (h only)

  void Reset(ResidualFunction& p) {
    problem = &p;
    has_last_good = false;
    fatal_failure = false;
    trial_failures = 0;
  }

  /// TinySolver's callback. TinySolver ignores the return value, so a
  /// failure is turned into outputs that make it do the right thing (see
  /// ceres_tiny_root_solver.h): +inf residual at a trial point (rejected),
  /// h = 0 and J = 0 at an accepted iterate (immediate stop).
  bool operator()(const double* x, double* r, double* J) {
    const bool full = J != nullptr;
    const bool ok = checked_residual::PointIsFinite(x, n) &&
                    checked_residual::EvaluateChecked(*problem, m, n, x, r, J);
    if (ok) {
      if (full) {
        last_good = Eigen::Map<const Eigen::VectorXd>(x, n);
        has_last_good = true;
      }
      return true;
    }
    if (full) {
      fatal_failure = true;
      Eigen::Map<Eigen::VectorXd>(r, m).setZero();
      Eigen::Map<Eigen::VectorXd>(J, m * n).setZero();
    } else {
      ++trial_failures;
      Eigen::Map<Eigen::VectorXd>(r, m).setZero();
      r[0] = std::numeric_limits<double>::infinity();
    }
    return false;
  }
};

/// The checked residual and the adapter's engine, built in Setup.
struct Workspace {
  Workspace(int m, int n, const CommonOptions& common, const Settings& settings)
      : engine(MakeEngine<CheckedResidual>(m, n, common, settings)) {
    checked.m = m;
    checked.n = n;
    checked.last_good.resize(n);
  }
  CheckedResidual checked;
  std::unique_ptr<Engine<CheckedResidual>> engine;
};

namespace {

using DynamicSolver =
    ceres::TinySolver<Functor<CheckedResidual, Eigen::Dynamic, Eigen::Dynamic>>;

SolveStatus MapStatus(int status) {
  using S = DynamicSolver;
  switch (status) {
    case S::COST_TOO_SMALL:
      return SolveStatus::kConverged;
    case S::HIT_MAX_ITERATIONS:
      return SolveStatus::kMaxIterations;
    default:  // GRADIENT_TOO_SMALL, RELATIVE_STEP_SIZE_TOO_SMALL, COST_CHANGE
      return SolveStatus::kStalled;
  }
}

StopTest StopTestOf(int status) {
  using S = DynamicSolver;
  switch (status) {
    case S::COST_TOO_SMALL:
      return StopTest::kResidual;  // cost_threshold = 1/2 tol^2
    case S::HIT_MAX_ITERATIONS:
      return StopTest::kMaxIterations;
    case S::RELATIVE_STEP_SIZE_TOO_SMALL:
      return StopTest::kStep;
    default:  // GRADIENT_TOO_SMALL, COST_CHANGE_TOO_SMALL
      return StopTest::kLibrary;
  }
}

const char* StatusMessage(int status) {
  static constexpr const char* kNames[] = {
      "GRADIENT_TOO_SMALL", "RELATIVE_STEP_SIZE_TOO_SMALL", "COST_TOO_SMALL",
      "HIT_MAX_ITERATIONS", "COST_CHANGE_TOO_SMALL"};
  return status >= 0 && status < 5 ? kNames[status] : "unknown status";
}

// Native code used when the adapter saw a failure at an accepted iterate.
constexpr int kEvaluationFailedCode = 5;

}  // namespace
}  // namespace ceres_tiny_detail

CeresTinyRootSolver::CeresTinyRootSolver() = default;
CeresTinyRootSolver::~CeresTinyRootSolver() = default;

CapabilitySet CeresTinyRootSolver::capabilities() const {
  const CapabilitySet declared = kCeresTinyIdentity.capabilities;
  return !ws_ || fixed_size() ? declared
                              : declared.Without(Capability::kAllocationFree);
}

bool CeresTinyRootSolver::fixed_size() const {
  return ws_ && ws_->engine->fixed_size();
}

static std::string CeresTinyVersion() {
  return std::string("Ceres Solver ") + CERES_VERSION_STRING + " TinySolver";
}
std::string CeresTinyRootSolver::library_version() const {
  return CeresTinyVersion();
}

void CeresTinyRootSolver::DoSetup(const ProblemSize& size,
                                  const CommonOptions& common,
                                  BackendOptions& options) {
  const bool warm = common.profile == SettingsProfile::kWarmStart;
  const ceres_tiny_detail::DynamicSolver::Options defaults;
  // warm-start: TinySolver's absolute cost-change test (a known pitfall:
  // the 2.1 code compares |2 delta cost| with function_tolerance) is off,
  // the step test is in units of u, and the first damping is 1 instead of
  // 1e-4, so the first step from a far warm start is not a Newton step.
  ceres_tiny_detail::Settings settings;
  settings.gradient_tolerance =
      options.GetDouble("gradient_tolerance",
                        warm ? CeresTinyWarmStart::kGradientTolerance
                             : defaults.gradient_tolerance,
                        0.0, 1.0);
  settings.function_tolerance =
      options.GetDouble("function_tolerance",
                        warm ? CeresTinyWarmStart::kFunctionTolerance
                             : defaults.function_tolerance,
                        0.0, 1e300);
  settings.initial_trust_region_radius =
      options.GetDouble("initial_trust_region_radius",
                        warm ? CeresTinyWarmStart::kInitialTrustRegionRadius
                             : defaults.initial_trust_region_radius,
                        1e-12, 1e32);
  settings.parameter_tolerance = warm ? -1.0 : defaults.parameter_tolerance;
  if (options.Has("parameter_tolerance")) {
    settings.parameter_tolerance =
        options.GetDouble("parameter_tolerance", 0.0, 0.0, 1.0);
  }
  ws_ = std::make_unique<ceres_tiny_detail::Workspace>(
      size.num_equations, size.num_unknowns, common, settings);
}

void CeresTinyRootSolver::DoSolve(ResidualFunction& problem,
                                  Eigen::Ref<Eigen::VectorXd> u,
                                  SolveReport& report) {
  using namespace ceres_tiny_detail;
  CheckedResidual& state = ws_->checked;
  state.Reset(problem);
  const Outcome out = ws_->engine->Run(state, u);
  report.iterations = out.linear_solves;
  if (state.fatal_failure) {
    if (state.has_last_good) u = state.last_good;
    report.status = SolveStatus::kEvaluationFailed;
    report.native_code = kEvaluationFailedCode;
    report.native_message = "evaluation failed at an accepted iterate";
    report.stopped_by = StopTest::kFailure;
    return;
  }
  report.stopped_by = StopTestOf(out.status);
  report.status = MapStatus(out.status);
  report.native_code = out.status;
  report.native_message = StatusMessage(out.status);
}

const BackendDescriptor& CeresTinyBackendDescriptor() {
  static const BackendDescriptor descriptor = WithLibrary<CeresTinyRootSolver>(
      kCeresTinyIdentity, &CeresTinyVersion, &MakeDirectCeresTiny);
  return descriptor;
}

}  // namespace herdbench
