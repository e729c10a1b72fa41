#include <herdbench/solvers/kinsol_root_solver.h>

#include <kinsol/kinsol.h>
#include <sundials/sundials_config.h>

#include <chrono>
#include <string>

#include <herdbench/solvers/checked_residual.h>
#include <herdbench/solvers/kinsol_adapter.h>

namespace herdbench {
namespace kinsol_detail {

/// The backend's residual for the adapter: the ResidualFunction of the
/// current solve with the wrapper's checks. It ends the solve (returns
/// false) when the time limit has passed, and after an evaluation that
/// returns false, is non-finite or throws (recorded); it keeps the last
/// point whose residual evaluated finitely.
struct CheckedResidual {
  ResidualFunction* problem = nullptr;
  int n = 0;
  double time_limit_s = 0.0;
  std::chrono::steady_clock::time_point start;
  bool residual_failed = false;
  bool jacobian_failed = false;
  bool timed_out = false;
  Eigen::VectorXd last_good;

  bool TimeUp() const {
    return time_limit_s > 0 && std::chrono::duration<double>(
                                   std::chrono::steady_clock::now() - start)
                                       .count() > time_limit_s;
  }

  bool operator()(const double* u, double* h, double* J) {
    if (h != nullptr) {
      if (TimeUp()) {
        timed_out = true;
        return false;
      }
      if (!checked_residual::EvaluateChecked(*problem, n, n, u, h, nullptr)) {
        residual_failed = true;
        return false;
      }
      last_good = Eigen::Map<const Eigen::VectorXd>(u, n);
      return true;
    }
    const bool ok =
        checked_residual::EvaluateChecked(*problem, n, n, u, nullptr, J);
    if (!ok) jacobian_failed = true;
    return ok;
  }
};

/// The checked residual and the adapter, built in Setup.
struct Workspace {
  Workspace(int n, const CommonOptions& common, const Settings& settings)
      : adapter(n, common, settings) {
    checked.n = n;
    checked.time_limit_s = common.time_limit_s;
    checked.last_good.resize(n);
  }
  CheckedResidual checked;
  Adapter<CheckedResidual> adapter;
};

}  // namespace kinsol_detail

namespace {

struct Verdict {
  SolveStatus status;
  const char* message;
  StopTest test = StopTest::kFailure;
};

Verdict MapFlag(int flag) {
  switch (flag) {
    // fnormtol = tol / sqrt(m) on the max-norm implies the residual test.
    case KIN_SUCCESS:
      return {SolveStatus::kConverged, "KIN_SUCCESS", StopTest::kResidual};
    case KIN_INITIAL_GUESS_OK:
      return {SolveStatus::kConverged, "KIN_INITIAL_GUESS_OK",
              StopTest::kResidual};
    case KIN_STEP_LT_STPTOL:
      return {SolveStatus::kStalled, "KIN_STEP_LT_STPTOL", StopTest::kStep};
    case KIN_MAXITER_REACHED:
      return {SolveStatus::kMaxIterations, "KIN_MAXITER_REACHED",
              StopTest::kMaxIterations};
    case KIN_LINESEARCH_NONCONV:
      return {SolveStatus::kStalled, "KIN_LINESEARCH_NONCONV",
              StopTest::kLibrary};
    case KIN_LINESEARCH_BCFAIL:
      return {SolveStatus::kStalled, "KIN_LINESEARCH_BCFAIL",
              StopTest::kLibrary};
    case KIN_SYSFUNC_FAIL:
      return {SolveStatus::kEvaluationFailed, "KIN_SYSFUNC_FAIL"};
    case KIN_FIRST_SYSFUNC_ERR:
      return {SolveStatus::kEvaluationFailed, "KIN_FIRST_SYSFUNC_ERR"};
    case KIN_REPTD_SYSFUNC_ERR:
      return {SolveStatus::kEvaluationFailed, "KIN_REPTD_SYSFUNC_ERR"};
    case KIN_MXNEWT_5X_EXCEEDED:  // mapped by the backend's option
      return {SolveStatus::kDiverged, "KIN_MXNEWT_5X_EXCEEDED",
              StopTest::kLibrary};
    case KIN_LINSOLV_NO_RECOVERY:
      return {SolveStatus::kNumericalFailure, "KIN_LINSOLV_NO_RECOVERY"};
    case KIN_LSETUP_FAIL:
      return {SolveStatus::kNumericalFailure, "KIN_LSETUP_FAIL"};
    case KIN_LSOLVE_FAIL:
      return {SolveStatus::kNumericalFailure, "KIN_LSOLVE_FAIL"};
    case KIN_LINIT_FAIL:
      return {SolveStatus::kNumericalFailure, "KIN_LINIT_FAIL"};
    case KIN_MEM_FAIL:
      return {SolveStatus::kNumericalFailure, "KIN_MEM_FAIL"};
    case KIN_ILL_INPUT:
      return {SolveStatus::kNumericalFailure, "KIN_ILL_INPUT"};
    case KIN_VECTOROP_ERR:
      return {SolveStatus::kNumericalFailure, "KIN_VECTOROP_ERR"};
    default:
      return {SolveStatus::kNumericalFailure, "unknown KINSOL flag"};
  }
}

}  // namespace

KinsolRootSolver::KinsolRootSolver() = default;
KinsolRootSolver::~KinsolRootSolver() = default;

static std::string KinsolVersion() {
  return std::string("SUNDIALS KINSOL ") + SUNDIALS_VERSION;
}
std::string KinsolRootSolver::library_version() const {
  return KinsolVersion();
}

void KinsolRootSolver::DoSetup(const ProblemSize& size,
                               const CommonOptions& common,
                               BackendOptions& options) {
  const bool warm = common.profile == SettingsProfile::kWarmStart;
  // The library's defaults, or the warm-start profile's: exact Newton (msbset
  // 1, not KINSOL's 10), the analytic Jacobian being cheap next to a wasted
  // iteration; max_newton_step 1 m (KINSOL's default, 0, means 1000 ||u_0||:
  // kilometres here), the most a warm-started root moves in one sample; and
  // scsteptol = epsilon (KINSOL's default, 0, means uround^(2/3)).
  kinsol_detail::Settings settings =
      warm ? kinsol_detail::WarmStartSettings(common)
           : kinsol_detail::Settings{};
  const std::string strategy =
      options.GetChoice("strategy", "linesearch", {"linesearch", "none"});
  settings.strategy = strategy == "none" ? KIN_NONE : KIN_LINESEARCH;
  settings.max_setup_calls =
      options.GetInt("max_setup_calls", settings.max_setup_calls, 1, 1000);
  settings.max_newton_step = options.GetDouble(
      "max_newton_step", settings.max_newton_step, 0.0, 1e300);
  // KIN_MXNEWT_5X_EXCEEDED (five steps of max_newton_step in a row) returns
  // KINSOL's latest iterate. The harness uses it as a stalled, non-root
  // iterate under both profiles (a profile changes library settings only,
  // never which point is applied); "failure" discards it (diverged).
  const std::string on_5x = options.GetChoice(
      "max_newton_5x", "improved_iterate", {"failure", "improved_iterate"});
  mxnewt_5x_usable_ = on_5x == "improved_iterate";
  ws_ = std::make_unique<kinsol_detail::Workspace>(size.num_unknowns, common,
                                                   settings);
}

void KinsolRootSolver::DoSolve(ResidualFunction& problem,
                               Eigen::Ref<Eigen::VectorXd> u,
                               SolveReport& report) {
  kinsol_detail::CheckedResidual& c = ws_->checked;
  c.problem = &problem;
  c.residual_failed = c.jacobian_failed = c.timed_out = false;
  c.start = std::chrono::steady_clock::now();
  c.last_good = u;
  const int flag = ws_->adapter.Solve(c, u);
  c.problem = nullptr;
  report.iterations = ws_->adapter.iterations();
  report.native_code = flag;
  if (ws_->adapter.residual_reached()) {
    report.status = SolveStatus::kConverged;
    report.stopped_by = StopTest::kResidual;
    report.native_message = "residual below tolerance";
    return;
  }
  Verdict verdict = MapFlag(flag);
  if (flag == KIN_MXNEWT_5X_EXCEEDED && mxnewt_5x_usable_) {
    verdict.status = SolveStatus::kStalled;  // KINSOL's improved iterate
  }
  if (c.timed_out) {
    verdict.status = SolveStatus::kTimeLimit;
    verdict.test = StopTest::kTimeLimit;
  }
  if (c.residual_failed || c.jacobian_failed) {
    verdict.status = SolveStatus::kEvaluationFailed;
    verdict.test = StopTest::kFailure;
  }
  report.status = verdict.status;
  report.stopped_by = verdict.test;
  report.native_message = verdict.message;
  // u is KINSOL's iterate: after a failed evaluation, or when it is not
  // finite, the last finitely evaluated point instead.
  if (c.residual_failed || c.jacobian_failed || !u.allFinite()) {
    u = c.last_good;
  }
}

const BackendDescriptor& KinsolBackendDescriptor() {
  static const BackendDescriptor descriptor = WithLibrary<KinsolRootSolver>(
      kKinsolIdentity, &KinsolVersion, &MakeDirectKinsol);
  return descriptor;
}

}  // namespace herdbench
