// direct/kinsol: SUNDIALS 6 KINSOL called directly, configured as
// solvers/kinsol_root_solver.cc under the warm-start profile with its
// default backend options: KIN_LINESEARCH, dense LU (SUNLinSol_Dense) with
// the analytic Jacobian, msbset = 1 (exact Newton), max_newton_step = 1,
// fnormtol = residual_tolerance / sqrt(n), scsteptol = step_tolerance,
// mxiter = max_iterations, unit scaling, error messages off, and the
// backend's residual function that ends the solve (returns -1, which KINSOL
// treats as unrecoverable) at the first point it evaluates with
// ||h||_2 <= residual_tolerance (KINSOL's own test is the stricter
// max-norm one); u is then that point. Square systems only. Iterations =
// KINGetNumNonlinSolvIters.

#include "solvers/kinsol_root_solver.h"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "solvers/warm_start_settings.h"

namespace herdbench {

namespace {

class DirectKinsol final : public DirectSolver {
 public:
  DirectKinsol(const DirectResidual& residual, const CommonOptions& common)
      : DirectSolver(residual),
        tolerance_(common.residual_tolerance),
        converged_u_(residual.num_unknowns) {
    const sunindextype n = residual.num_unknowns;
    if (residual.num_equations != n) {
      throw std::runtime_error("kinsol: square systems only");
    }
    if (SUNContext_Create(nullptr, &context_) != 0) Fail("SUNContext_Create");
    u_ = N_VNew_Serial(n, context_);
    scale_ = N_VNew_Serial(n, context_);
    J_ = SUNDenseMatrix(n, n, context_);
    if (u_ == nullptr || scale_ == nullptr || J_ == nullptr) Fail("alloc");
    N_VConst(1.0, scale_);
    linear_solver_ = SUNLinSol_Dense(u_, J_, context_);
    kinsol_ = KINCreate(context_);
    if (linear_solver_ == nullptr || kinsol_ == nullptr) Fail("create");
    Check(KINSetErrFile(kinsol_, nullptr), "KINSetErrFile");
    Check(KINInit(kinsol_, &Residual, u_), "KINInit");
    Check(KINSetUserData(kinsol_, this), "KINSetUserData");
    Check(KINSetLinearSolver(kinsol_, linear_solver_, J_),
          "KINSetLinearSolver");
    Check(KINSetJacFn(kinsol_, &Jacobian), "KINSetJacFn");
    Check(KINSetMaxSetupCalls(kinsol_, KinsolWarmStart::kMaxSetupCalls),
          "KINSetMaxSetupCalls");
    Check(KINSetMaxNewtonStep(kinsol_, KinsolWarmStart::kMaxNewtonStep),
          "KINSetMaxNewtonStep");
    Check(KINSetFuncNormTol(kinsol_,
                            common.residual_tolerance / std::sqrt(double(n))),
          "KINSetFuncNormTol");
    Check(
        KINSetScaledStepTol(kinsol_, common.step_tolerance > 0
                                         ? common.step_tolerance
                                         : std::numeric_limits<double>::min()),
        "KINSetScaledStepTol");
    Check(KINSetNumMaxIters(kinsol_, common.max_iterations),
          "KINSetNumMaxIters");
  }

  ~DirectKinsol() override { Free(); }

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    Eigen::Map<Eigen::VectorXd> uu(N_VGetArrayPointer(u_), u.size());
    uu = u;
    residual_reached_ = false;
    KINSol(kinsol_, u_, KIN_LINESEARCH, scale_, scale_);
    if (residual_reached_) {
      u = converged_u_;
    } else {
      u = uu;
    }
    long iterations = 0;
    KINGetNumNonlinSolvIters(kinsol_, &iterations);
    report.iterations = static_cast<int>(iterations);
  }

 private:
  static int Residual(N_Vector u, N_Vector h, void* data) {
    auto* self = static_cast<DirectKinsol*>(data);
    const double* x = N_VGetArrayPointer(u);
    double* r = N_VGetArrayPointer(h);
    if (!self->residual_(x, r, nullptr)) return -1;
    const int n = self->residual_.num_unknowns;
    if (Eigen::Map<const Eigen::VectorXd>(r, n).norm() <= self->tolerance_) {
      self->converged_u_ = Eigen::Map<const Eigen::VectorXd>(x, n);
      self->residual_reached_ = true;
      return -1;  // stops KINSol
    }
    return 0;
  }
  static int Jacobian(N_Vector u, N_Vector, SUNMatrix J, void* data, N_Vector,
                      N_Vector) {
    auto* self = static_cast<DirectKinsol*>(data);
    return self->residual_(N_VGetArrayPointer(u), nullptr,
                           SUNDenseMatrix_Data(J))
               ? 0
               : -1;
  }

  void Check(int flag, const char* what) {
    if (flag != KIN_SUCCESS) Fail(what);
  }
  /// Frees what was created (a throwing constructor runs no destructor).
  [[noreturn]] void Fail(const char* what) {
    Free();
    throw std::runtime_error(std::string("kinsol: ") + what + " failed");
  }
  void Free() {
    if (kinsol_ != nullptr) KINFree(&kinsol_);
    if (linear_solver_ != nullptr) SUNLinSolFree(linear_solver_);
    if (J_ != nullptr) SUNMatDestroy(J_);
    if (scale_ != nullptr) N_VDestroy(scale_);
    if (u_ != nullptr) N_VDestroy(u_);
    if (context_ != nullptr) SUNContext_Free(&context_);
    linear_solver_ = nullptr;
    J_ = nullptr;
    scale_ = u_ = nullptr;
  }

  SUNContext context_ = nullptr;
  N_Vector u_ = nullptr;
  N_Vector scale_ = nullptr;  // ones: u_scale and f_scale
  SUNMatrix J_ = nullptr;
  SUNLinearSolver linear_solver_ = nullptr;
  void* kinsol_ = nullptr;
  double tolerance_;
  bool residual_reached_ = false;
  Eigen::VectorXd converged_u_;
};

}  // namespace

std::unique_ptr<DirectSolver> MakeDirectKinsol(const DirectResidual& residual,
                                               const CommonOptions& common) {
  RequireMirroredOptions(common, "kinsol");
  return std::make_unique<DirectKinsol>(residual, common);
}


}  // namespace herdbench
