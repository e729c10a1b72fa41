// direct/ceres-tiny and direct/ceres: Ceres Solver 2.1 called directly,
// configured as solvers/ceres_tiny_root_solver.cc and
// solvers/ceres_root_solver.cc under the warm-start profile with their
// default backend options.

#include "solvers/ceres_root_solver.h"
#include "solvers/ceres_tiny_root_solver.h"

#include <ceres/ceres.h>
#include <ceres/tiny_solver.h>

#include <algorithm>
#include <vector>

#include "solvers/warm_start_settings.h"

namespace herdbench {

namespace {

// ---- ceres-tiny: ceres::TinySolver on 1/2 ||h||^2 ------------------------
// As the backend: compile-time sizes where it has them (the 10x10 system of
// the Table I scenarios), cost_threshold = 1/2 tol^2 (TinySolver's own
// residual test is the comparison's), function_tolerance = 0,
// gradient_tolerance = 1e-14, initial trust-region radius 1 (first damping
// 1), max_num_iterations = max_iterations + 1, parameter_tolerance =
// step_tolerance / (||u_in|| + 1) per solve; iterations = linear solves.

template <int M, int N>
struct TinyFunctor {
  using Scalar = double;
  enum { NUM_RESIDUALS = M, NUM_PARAMETERS = N };
  const DirectResidual* residual = nullptr;
  int NumResiduals() const { return residual->num_equations; }
  int NumParameters() const { return residual->num_unknowns; }
  bool operator()(const double* x, double* r, double* J) const {
    return (*residual)(x, r, J);
  }
};

template <int M, int N>
class DirectCeresTiny final : public DirectSolver {
 public:
  DirectCeresTiny(const DirectResidual& residual, const CommonOptions& common)
      : DirectSolver(residual), step_tolerance_(common.step_tolerance) {
    functor_.residual = &residual_;
    x_.resize(residual.num_unknowns);
    auto& o = solver_.options;
    o.max_num_iterations = common.max_iterations + 1;
    o.gradient_tolerance = CeresTinyWarmStart::kGradientTolerance;
    o.function_tolerance = CeresTinyWarmStart::kFunctionTolerance;
    o.cost_threshold =
        0.5 * common.residual_tolerance * common.residual_tolerance;
    o.initial_trust_region_radius =
        CeresTinyWarmStart::kInitialTrustRegionRadius;
  }

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    solver_.options.parameter_tolerance = step_tolerance_ / (u.norm() + 1.0);
    x_ = u;
    const auto& summary = solver_.Solve(functor_, &x_);
    u = x_;
    // The loop index at a break is the number of linear solves; a loop that
    // ran out ends one past it.
    report.iterations = summary.status == Solver::HIT_MAX_ITERATIONS
                            ? summary.iterations - 1
                            : summary.iterations;
  }

 private:
  using Solver = ceres::TinySolver<TinyFunctor<M, N>>;
  Solver solver_;
  TinyFunctor<M, N> functor_;
  typename Solver::Parameters x_;
  double step_tolerance_;
};

// ---- ceres: ceres::Solve, one residual block on one parameter block -----
// As the backend: DENSE_QR, LEVENBERG_MARQUARDT, initial trust-region radius
// 1, SILENT, one thread, max_num_iterations = max_iterations, no time limit,
// function_tolerance 1e-15, gradient_tolerance 1e-16, parameter_tolerance =
// step_tolerance / (||u_in|| + 1) per solve, and an iteration callback that
// ends the solve once 1/2 ||h||^2 <= 1/2 tol^2 (the residual test, which
// ceres::Solve lacks); iterations = Summary::iterations.size() - 1.

using RowMajorMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// h(u) with Ceres' row-major Jacobian, from the column-major one.
class HerdingCost final : public ceres::CostFunction {
 public:
  explicit HerdingCost(const DirectResidual& residual)
      : residual_(residual),
        jacobian_(residual.num_equations, residual.num_unknowns) {
    set_num_residuals(residual.num_equations);
    mutable_parameter_block_sizes()->push_back(residual.num_unknowns);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const bool want_j = jacobians != nullptr && jacobians[0] != nullptr;
    if (!residual_(parameters[0], residuals,
                   want_j ? jacobian_.data() : nullptr)) {
      return false;
    }
    if (want_j) {
      Eigen::Map<RowMajorMatrix>(jacobians[0], jacobian_.rows(),
                                 jacobian_.cols()) = jacobian_;
    }
    return true;
  }

 private:
  const DirectResidual& residual_;
  mutable Eigen::MatrixXd jacobian_;
};

class StopOnSmallCost final : public ceres::IterationCallback {
 public:
  explicit StopOnSmallCost(double cost) : cost_(cost) {}
  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& summary) override {
    return summary.cost <= cost_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                 : ceres::SOLVER_CONTINUE;
  }

 private:
  double cost_;
};

class DirectCeres final : public DirectSolver {
 public:
  DirectCeres(const DirectResidual& residual, const CommonOptions& common)
      : DirectSolver(residual),
        x_(Eigen::VectorXd::Zero(residual.num_unknowns)),
        stop_(0.5 * common.residual_tolerance * common.residual_tolerance),
        step_tolerance_(common.step_tolerance) {
    problem_.AddResidualBlock(new HerdingCost(residual_), nullptr, x_.data());
    options_.linear_solver_type = ceres::DENSE_QR;
    options_.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    options_.initial_trust_region_radius =
        CeresWarmStart::kInitialTrustRegionRadius;
    options_.logging_type = ceres::SILENT;
    options_.minimizer_progress_to_stdout = false;
    options_.num_threads = 1;
    options_.max_num_iterations = common.max_iterations;
    options_.max_solver_time_in_seconds = 1e9;
    options_.function_tolerance = CeresWarmStart::kFunctionTolerance;
    options_.gradient_tolerance = CeresWarmStart::kGradientTolerance;
    options_.callbacks.push_back(&stop_);
  }

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    options_.parameter_tolerance = step_tolerance_ / (u.norm() + 1.0);
    x_ = u;
    ceres::Solve(options_, &problem_, &summary_);
    if (summary_.IsSolutionUsable()) u = x_;
    report.iterations =
        std::max(0, static_cast<int>(summary_.iterations.size()) - 1);
  }

 private:
  Eigen::VectorXd x_;  // the parameter block (never resized)
  StopOnSmallCost stop_;
  double step_tolerance_;
  ceres::Problem problem_;  // owns the cost function
  ceres::Solver::Options options_;
  ceres::Solver::Summary summary_;
};

}  // namespace

std::unique_ptr<DirectSolver> MakeDirectCeresTiny(const DirectResidual& residual,
                                                  const CommonOptions& common) {
  RequireMirroredOptions(common, "ceres-tiny");
  if (residual.num_equations == 10 && residual.num_unknowns == 10) {
    return std::make_unique<DirectCeresTiny<10, 10>>(residual, common);
  }
  return std::make_unique<DirectCeresTiny<Eigen::Dynamic, Eigen::Dynamic>>(
      residual, common);
}

std::unique_ptr<DirectSolver> MakeDirectCeres(const DirectResidual& residual,
                                              const CommonOptions& common) {
  RequireMirroredOptions(common, "ceres");
  return std::make_unique<DirectCeres>(residual, common);
}


}  // namespace herdbench
