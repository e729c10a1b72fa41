#include "solvers/kinsol_root_solver.h"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>

#include "solvers/warm_start_settings.h"

#if SUNDIALS_VERSION_MAJOR != 6
#error "kinsol_root_solver.cc is written against the SUNDIALS 6 API"
#endif

namespace herdbench {

/// Owns every SUNDIALS object of one solver; freed in reverse order.
struct KinsolRootSolver::Native {
  SUNContext context = nullptr;
  N_Vector u = nullptr;
  N_Vector scale = nullptr;  // ones: u_scale and f_scale
  SUNMatrix J = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  void* kinsol = nullptr;

  ~Native() {
    if (kinsol != nullptr) KINFree(&kinsol);
    if (linear_solver != nullptr) SUNLinSolFree(linear_solver);
    if (J != nullptr) SUNMatDestroy(J);
    if (scale != nullptr) N_VDestroy(scale);
    if (u != nullptr) N_VDestroy(u);
    if (context != nullptr) SUNContext_Free(&context);
  }
};

struct KinsolCallbacks {
  static int Residual(N_Vector u, N_Vector h, void* data) {
    return static_cast<KinsolRootSolver*>(data)->EvaluateResidual(
        N_VGetArrayPointer(u), N_VGetArrayPointer(h));
  }
  static int Jacobian(N_Vector u, N_Vector, SUNMatrix J, void* data, N_Vector,
                      N_Vector) {
    return static_cast<KinsolRootSolver*>(data)->EvaluateJacobian(
        N_VGetArrayPointer(u), SUNDenseMatrix_Data(J));
  }
};

namespace {

void Check(int flag, const char* what) {
  if (flag != KIN_SUCCESS) {
    throw std::runtime_error(std::string("kinsol: ") + what + " failed");
  }
}

template <typename T>
T NotNull(T p) {
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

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
std::string KinsolRootSolver::library_version() const { return KinsolVersion(); }

void KinsolRootSolver::DoSetup(const ProblemSize& size,
                               const CommonOptions& common,
                               BackendOptions& options) {
  const bool warm = common.profile == SettingsProfile::kWarmStart;
  const std::string strategy =
      options.GetChoice("strategy", "linesearch", {"linesearch", "none"});
  // KINSOL's own default msbset is 10 (modified Newton); warm-start: exact
  // Newton, the analytic Jacobian being cheap next to a wasted iteration.
  const int msbset = options.GetInt(
      "max_setup_calls", warm ? KinsolWarmStart::kMaxSetupCalls : 10, 1, 1000);
  // 0 = KINSOL's default, 1000 ||u_0|| (kilometres here); warm-start: 1 m,
  // the most a warm-started root moves in one sample.
  const double max_newton_step = options.GetDouble(
      "max_newton_step", warm ? KinsolWarmStart::kMaxNewtonStep : 0.0, 0.0,
      1e300);
  // KIN_MXNEWT_5X_EXCEEDED (five steps of max_newton_step in a row) returns
  // KINSOL's latest iterate. The harness uses it as a stalled, non-root
  // iterate under both profiles (a profile changes library settings only,
  // never which point is applied); "failure" discards it (diverged).
  const std::string on_5x = options.GetChoice(
      "max_newton_5x", "improved_iterate", {"failure", "improved_iterate"});
  mxnewt_5x_usable_ = on_5x == "improved_iterate";
  // KINSOL's default scsteptol is uround^(2/3); warm-start: epsilon.
  const double step_tolerance =
      warm ? (common.step_tolerance > 0 ? common.step_tolerance
                                        : std::numeric_limits<double>::min())
           : 0.0;  // 0: KINSOL's default
  strategy_ = strategy == "none" ? KIN_NONE : KIN_LINESEARCH;
  const sunindextype n = size.num_unknowns;

  auto native = std::make_unique<Native>();
  if (SUNContext_Create(nullptr, &native->context) != 0) throw std::bad_alloc();
  native->u = NotNull(N_VNew_Serial(n, native->context));
  native->scale = NotNull(N_VNew_Serial(n, native->context));
  N_VConst(1.0, native->scale);
  native->J = NotNull(SUNDenseMatrix(n, n, native->context));
  native->linear_solver =
      NotNull(SUNLinSol_Dense(native->u, native->J, native->context));
  void* mem = native->kinsol = NotNull(KINCreate(native->context));
  Check(KINSetErrFile(mem, nullptr), "KINSetErrFile");
  Check(KINInit(mem, &KinsolCallbacks::Residual, native->u), "KINInit");
  Check(KINSetUserData(mem, this), "KINSetUserData");
  Check(KINSetLinearSolver(mem, native->linear_solver, native->J),
        "KINSetLinearSolver");
  Check(KINSetJacFn(mem, &KinsolCallbacks::Jacobian), "KINSetJacFn");
  Check(KINSetMaxSetupCalls(mem, msbset), "KINSetMaxSetupCalls");
  Check(KINSetMaxNewtonStep(mem, max_newton_step), "KINSetMaxNewtonStep");
  Check(
      KINSetFuncNormTol(mem, common.residual_tolerance / std::sqrt(double(n))),
      "KINSetFuncNormTol");
  Check(KINSetScaledStepTol(mem, step_tolerance), "KINSetScaledStepTol");
  Check(KINSetNumMaxIters(mem, common.max_iterations), "KINSetNumMaxIters");
  native_ = std::move(native);
  last_good_.resize(n);
  converged_u_.resize(n);
}

bool KinsolRootSolver::TimeUp() const {
  const double limit = common_options().time_limit_s;
  return limit > 0 && std::chrono::duration<double>(
                          std::chrono::steady_clock::now() - start_)
                              .count() > limit;
}

int KinsolRootSolver::EvaluateResidual(const double* u, double* h) {
  if (TimeUp()) {
    timed_out_ = true;
    return -1;
  }
  const int m = size().num_equations;
  bool ok = false;
  try {
    ok = problem_->Evaluate(u, h, nullptr) &&
         Eigen::Map<const Eigen::VectorXd>(h, m).allFinite();
  } catch (...) {
    ok = false;
  }
  if (!ok) {
    residual_failed_ = true;
    return -1;
  }
  last_good_ = Eigen::Map<const Eigen::VectorXd>(u, size().num_unknowns);
  // The comparison's residual test, exactly, at every point KINSOL
  // evaluates (its own test is the sufficient max-norm one): stop here.
  if (Eigen::Map<const Eigen::VectorXd>(h, m).norm() <=
      common_options().residual_tolerance) {
    converged_u_ = last_good_;
    residual_reached_ = true;
    return -1;
  }
  return 0;
}

int KinsolRootSolver::EvaluateJacobian(const double* u, double* J) {
  const int n = size().num_unknowns;
  bool ok = false;
  try {
    ok = problem_->Evaluate(u, nullptr, J) &&
         Eigen::Map<const Eigen::MatrixXd>(J, n, n).allFinite();
  } catch (...) {
    ok = false;
  }
  if (!ok) jacobian_failed_ = true;
  return ok ? 0 : -1;
}

void KinsolRootSolver::DoSolve(ResidualFunction& problem,
                               Eigen::Ref<Eigen::VectorXd> u,
                               SolveReport& report) {
  problem_ = &problem;
  residual_failed_ = jacobian_failed_ = timed_out_ = residual_reached_ = false;
  start_ = std::chrono::steady_clock::now();
  last_good_ = u;
  Eigen::Map<Eigen::VectorXd> uu(N_VGetArrayPointer(native_->u), u.size());
  uu = u;
  const int flag = KINSol(native_->kinsol, native_->u, strategy_,
                          native_->scale, native_->scale);
  problem_ = nullptr;
  long iterations = 0;
  KINGetNumNonlinSolvIters(native_->kinsol, &iterations);
  report.iterations = static_cast<int>(iterations);
  report.native_code = flag;
  if (residual_reached_) {
    report.status = SolveStatus::kConverged;
    report.stopped_by = StopTest::kResidual;
    report.native_message = "residual below tolerance";
    u = converged_u_;
    return;
  }
  Verdict verdict = MapFlag(flag);
  if (flag == KIN_MXNEWT_5X_EXCEEDED && mxnewt_5x_usable_) {
    verdict.status = SolveStatus::kStalled;  // KINSOL's improved iterate
  }
  if (timed_out_) {
    verdict.status = SolveStatus::kTimeLimit;
    verdict.test = StopTest::kTimeLimit;
  }
  if (residual_failed_ || jacobian_failed_) {
    verdict.status = SolveStatus::kEvaluationFailed;
    verdict.test = StopTest::kFailure;
  }
  report.status = verdict.status;
  report.stopped_by = verdict.test;
  report.native_message = verdict.message;
  if (residual_failed_ || jacobian_failed_ || !uu.allFinite()) {
    u = last_good_;
  } else {
    u = uu;
  }
}

const BackendDescriptor& KinsolBackendDescriptor() {
  static const BackendDescriptor descriptor = WithLibrary<KinsolRootSolver>(
      kKinsolIdentity, &KinsolVersion, &MakeDirectKinsol);
  return descriptor;
}

}  // namespace herdbench
