#include <herdbench/solvers/kinsol_adapter.h>

#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>

#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>

#include <herdbench/solvers/warm_start_settings.h>

#if SUNDIALS_VERSION_MAJOR != 6
#error "kinsol_adapter.cc is written against the SUNDIALS 6 API"
#endif

namespace herdbench::kinsol_detail {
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

}  // namespace

Settings WarmStartSettings(const CommonOptions& common) {
  Settings s;
  s.strategy = KIN_LINESEARCH;
  s.max_setup_calls = KinsolWarmStart::kMaxSetupCalls;
  s.max_newton_step = KinsolWarmStart::kMaxNewtonStep;
  s.scaled_step_tolerance = common.step_tolerance > 0
                                ? common.step_tolerance
                                : std::numeric_limits<double>::min();
  return s;
}

Native::~Native() {
  if (kinsol != nullptr) KINFree(&kinsol);
  if (linear_solver != nullptr) SUNLinSolFree(linear_solver);
  if (J != nullptr) SUNMatDestroy(J);
  if (scale != nullptr) N_VDestroy(scale);
  if (u != nullptr) N_VDestroy(u);
  if (context != nullptr) SUNContext_Free(&context);
}

std::unique_ptr<Native> MakeNative(int size, const CommonOptions& common,
                                   const Settings& settings, KINSysFn residual,
                                   KINLsJacFn jacobian, void* data) {
  const sunindextype n = size;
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
  Check(KINInit(mem, residual, native->u), "KINInit");
  Check(KINSetUserData(mem, data), "KINSetUserData");
  Check(KINSetLinearSolver(mem, native->linear_solver, native->J),
        "KINSetLinearSolver");
  Check(KINSetJacFn(mem, jacobian), "KINSetJacFn");
  Check(KINSetMaxSetupCalls(mem, settings.max_setup_calls),
        "KINSetMaxSetupCalls");
  Check(KINSetMaxNewtonStep(mem, settings.max_newton_step),
        "KINSetMaxNewtonStep");
  Check(
      KINSetFuncNormTol(mem, common.residual_tolerance / std::sqrt(double(n))),
      "KINSetFuncNormTol");
  Check(KINSetScaledStepTol(mem, settings.scaled_step_tolerance),
        "KINSetScaledStepTol");
  Check(KINSetNumMaxIters(mem, common.max_iterations), "KINSetNumMaxIters");
  return native;
}

}  // namespace herdbench::kinsol_detail
