// The direct half of the hybrj backend: Eigen's HybridNonLinearSolver (MINPACK hybrj port)
// called directly, configured as solvers/eigen_hybrid_root_solver.cc under
// the warm-start profile with its default backend options: factor 0.1,
// xtol = step_tolerance / (||u_in|| + 1) per solve, maxfev =
// max_iterations + 2, driven by solveInit / solveOneStep, and the backend's
// functor tests after every single evaluation (hybrj runs several Broyden
// steps inside one solveOneStep): a point with ||h||_2 <= residual_tolerance
// ends the solve (and is u), and trial max_iterations + 1 is refused.
// Iterations = trial evaluations. Header-only, always built. This
// translation unit must not include <unsupported/Eigen/LevenbergMarquardt>
// (the two headers clash).

#include <unsupported/Eigen/NonLinearOptimization>

#include "solvers/eigen_hybrid_root_solver.h"
#include "solvers/warm_start_settings.h"

namespace herdbench {
namespace {

/// hybrj's functor concept with the backend's tests; a negative return
/// aborts hybrj.
struct HybridFunctor {
  const DirectResidual* residual = nullptr;
  double residual_tolerance = 0.0;
  long max_trials = 0;
  long evaluations = 0;  // 1 initial + trials
  bool residual_reached = false;
  Eigen::VectorXd converged_x;

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& fvec) {
    if (evaluations > max_trials) return -1;  // would be trial k_max + 1
    ++evaluations;
    if (!(*residual)(x.data(), fvec.data(), nullptr)) return -1;
    if (fvec.norm() <= residual_tolerance) {
      converged_x = x;
      residual_reached = true;
      return -1;
    }
    return 0;
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& fjac) {
    return (*residual)(x.data(), nullptr, fjac.data()) ? 0 : -1;
  }
};

class DirectEigenHybrid final : public DirectSolver {
 public:
  DirectEigenHybrid(const DirectResidual& residual, const CommonOptions& common)
      : DirectSolver(residual),
        solver_(functor_),
        x_(residual.num_unknowns),
        step_tolerance_(common.step_tolerance) {
    functor_.residual = &residual_;
    functor_.residual_tolerance = common.residual_tolerance;
    functor_.max_trials = common.max_iterations;
    functor_.converged_x.resize(residual.num_unknowns);
    solver_.parameters.factor = EigenHybridWarmStart::kFactor;
    solver_.parameters.maxfev =
        static_cast<Eigen::DenseIndex>(common.max_iterations) + 2;
  }

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    functor_.evaluations = 0;
    functor_.residual_reached = false;
    solver_.parameters.xtol = step_tolerance_ / (u.norm() + 1.0);
    x_ = u;
    auto status = solver_.solveInit(x_);
    while (status == Eigen::HybridNonLinearSolverSpace::Running) {
      status = solver_.solveOneStep(x_);
    }
    if (functor_.residual_reached) {
      u = functor_.converged_x;
    } else {
      u = x_;
    }
    report.iterations = static_cast<int>(
        functor_.evaluations > 0 ? functor_.evaluations - 1 : 0);
  }

 private:
  HybridFunctor functor_;  // before solver_, which keeps a reference
  Eigen::HybridNonLinearSolver<HybridFunctor> solver_;
  Eigen::VectorXd x_;
  double step_tolerance_;
};

}  // namespace

std::unique_ptr<DirectSolver> MakeDirectEigenHybrid(
    const DirectResidual& residual, const CommonOptions& common) {
  RequireMirroredOptions(common, EigenHybridBackendDescriptor().name);
  return std::make_unique<DirectEigenHybrid>(residual, common);
}

}  // namespace herdbench
