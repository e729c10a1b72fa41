#pragma once

// The one driver of SUNDIALS KINSOL for h(u) = 0, used by the `kinsol`
// backend (kinsol_root_solver.cc) and by its direct half
// (kinsol_direct_solver.cc), so the two make the same calls by
// construction. Internal: include it only from those translation units.
//
// The residual reaches it as a callable `bool evaluate(const double* u,
// double* h, double* J)` (h or J null when not wanted; J column-major, as
// SUNDIALS dense matrices): the backend passes one that also checks
// finiteness, the time limit and records failures, the direct half the
// plain DirectResidual.

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <memory>

#include <Eigen/Core>

#include <herdbench/solvers/solver_options.h>

namespace herdbench::kinsol_detail {

/// The library settings that are not derived from the common options (the
/// backend's options); the initial values are KINSOL's own defaults.
struct Settings {
  int strategy = KIN_LINESEARCH;       ///< KIN_LINESEARCH or KIN_NONE
  int max_setup_calls = 10;            ///< msbset
  double max_newton_step = 0.0;        ///< 0: 1000 ||u_0|| (at least 1000)
  double scaled_step_tolerance = 0.0;  ///< scsteptol; 0: uround^(2/3)
};

/// The warm-start profile's settings with the backend's default options:
/// KIN_LINESEARCH, exact Newton, max_newton_step 1, scsteptol =
/// step_tolerance (the smallest positive double for 0, which KINSOL would
/// read as "use its default").
Settings WarmStartSettings(const CommonOptions& common);

/// Every SUNDIALS object of one solver, freed in reverse order.
struct Native {
  SUNContext context = nullptr;
  N_Vector u = nullptr;
  N_Vector scale = nullptr;  // ones: u_scale and f_scale
  SUNMatrix J = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  void* kinsol = nullptr;
  ~Native();
};

/// KINSOL set up for n unknowns (square systems) with the dense LU solver
/// and the callbacks, user data `data`: fnormtol = residual_tolerance /
/// sqrt(n), mxiter = max_iterations, unit scaling, error messages off, and
/// `settings`. Throws std::runtime_error("kinsol: ... failed") when KINSOL
/// rejects a setting, std::bad_alloc when an object cannot be created.
std::unique_ptr<Native> MakeNative(int n, const CommonOptions& common,
                                   const Settings& settings, KINSysFn residual,
                                   KINLsJacFn jacobian, void* data);

/// The native objects and the comparison's residual test, set up once for n
/// unknowns. Not movable (KINSOL keeps a pointer to it).
template <typename Evaluate>
class Adapter {
 public:
  Adapter(int n, const CommonOptions& common, const Settings& settings)
      : native_(MakeNative(n, common, settings, &Residual, &Jacobian, this)),
        strategy_(settings.strategy),
        residual_tolerance_(common.residual_tolerance),
        converged_u_(n) {}
  Adapter(const Adapter&) = delete;
  Adapter& operator=(const Adapter&) = delete;

  /// One KINSol from u (in/out) and its return flag. The residual callback
  /// ends the solve (returns -1, unrecoverable for KINSOL) after a failed
  /// evaluation and at the first point it evaluates with ||h||_2 <=
  /// residual_tolerance (KINSOL's own test is the stricter max-norm one):
  /// u is then that point (residual_reached()), else KINSOL's current
  /// iterate.
  int Solve(Evaluate& evaluate, Eigen::Ref<Eigen::VectorXd> u) {
    evaluate_ = &evaluate;
    residual_reached_ = false;
    Eigen::Map<Eigen::VectorXd> iterate(N_VGetArrayPointer(native_->u),
                                        u.size());
    iterate = u;
    const int flag = KINSol(native_->kinsol, native_->u, strategy_,
                            native_->scale, native_->scale);
    evaluate_ = nullptr;
    if (residual_reached_) {
      u = converged_u_;
    } else {
      u = iterate;
    }
    return flag;
  }

  bool residual_reached() const { return residual_reached_; }
  /// KINGetNumNonlinSolvIters of the last solve.
  int iterations() const {
    long iterations = 0;
    KINGetNumNonlinSolvIters(native_->kinsol, &iterations);
    return static_cast<int>(iterations);
  }

 private:
  static int Residual(N_Vector u, N_Vector h, void* data) {
    auto* self = static_cast<Adapter*>(data);
    const double* x = N_VGetArrayPointer(u);
    double* r = N_VGetArrayPointer(h);
    if (!(*self->evaluate_)(x, r, nullptr)) return -1;
    const int n = static_cast<int>(self->converged_u_.size());
    if (Eigen::Map<const Eigen::VectorXd>(r, n).norm() <=
        self->residual_tolerance_) {
      self->converged_u_ = Eigen::Map<const Eigen::VectorXd>(x, n);
      self->residual_reached_ = true;
      return -1;  // stops KINSol
    }
    return 0;
  }
  static int Jacobian(N_Vector u, N_Vector, SUNMatrix J, void* data, N_Vector,
                      N_Vector) {
    auto* self = static_cast<Adapter*>(data);
    return (*self->evaluate_)(N_VGetArrayPointer(u), nullptr,
                              SUNDenseMatrix_Data(J))
               ? 0
               : -1;
  }

  std::unique_ptr<Native> native_;
  int strategy_;
  double residual_tolerance_;
  Evaluate* evaluate_ = nullptr;  // valid during Solve only
  bool residual_reached_ = false;
  Eigen::VectorXd converged_u_;  // the point that passed the residual test
};

}  // namespace herdbench::kinsol_detail
