// direct/eigen-hybrid: Eigen's HybridNonLinearSolver (MINPACK hybrj port)
// called directly, configured as solvers/eigen_hybrid_root_solver.cc: factor
// 100, xtol = step_tolerance, maxfev = max_iterations + 1, driven step by step
// so that it stops once ||h||_2 <= residual_tolerance. Header-only, always
// built. This translation unit must not include
// <unsupported/Eigen/LevenbergMarquardt> (the two headers clash).

#include <algorithm>

#include <unsupported/Eigen/NonLinearOptimization>

#include "bench/suite/direct_call.h"

namespace herdbench::bench {
namespace {

/// hybrj's functor concept; a negative return would abort hybrj.
struct HybridFunctor {
  CountedResidual* residual = nullptr;
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& fvec) {
    return (*residual)(x.data(), fvec.data(), nullptr) ? 0 : -1;
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& fjac) {
    return (*residual)(x.data(), nullptr, fjac.data()) ? 0 : -1;
  }
};

class DirectEigenHybrid final : public DirectSolver {
 public:
  DirectEigenHybrid(HerdingResidual& residual, const CommonOptions& common)
      : DirectSolver(residual),
        solver_(functor_),
        x_(residual.num_unknowns()),
        tolerance_(common.residual_tolerance) {
    functor_.residual = &residual_;
    solver_.parameters.factor = 100.0;
    solver_.parameters.xtol = common.step_tolerance;
    solver_.parameters.maxfev =
        static_cast<Eigen::DenseIndex>(common.max_iterations) + 1;
  }

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    residual_.ResetCounts();
    x_ = u;
    auto status = solver_.solveInit(x_);
    while (status == Eigen::HybridNonLinearSolverSpace::Running &&
           !(solver_.fnorm <= tolerance_)) {
      status = solver_.solveOneStep(x_);
    }
    u = x_;
    report.iterations = std::max(0, static_cast<int>(solver_.nfev) - 1);
    ReportCounts(report);
  }

 private:
  HybridFunctor functor_;  // before solver_, which keeps a reference
  Eigen::HybridNonLinearSolver<HybridFunctor> solver_;
  Eigen::VectorXd x_;
  double tolerance_;
};

}  // namespace

std::unique_ptr<DirectSolver> MakeDirectEigenHybrid(
    HerdingResidual& residual, const CommonOptions& common) {
  return std::make_unique<DirectEigenHybrid>(residual, common);
}

}  // namespace herdbench::bench
