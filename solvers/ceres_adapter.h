#pragma once

// The one driver of ceres::Solve for h(u) = 0, used by the `ceres` backend
// (ceres_root_solver.cc) and by its direct half (ceres_direct_solver.cc),
// so the two make the same calls by construction. Internal: include it only
// from those translation units.
//
// The residual reaches it as a callable `bool evaluate(const double* u,
// double* h, double* J)` (h always wanted, J null when not wanted; J
// column-major, as ResidualFunction's): the backend passes one that also
// checks finiteness and records failures, the direct half the plain
// DirectResidual.

#include <ceres/ceres.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include <herdbench/solvers/solver_options.h>
#include <herdbench/solvers/warm_start_settings.h>

namespace herdbench::ceres_detail {

/// The library settings that are not derived from the common options (the
/// backend's options); the initial values are the warm-start profile's with
/// the backend's default options.
struct Settings {
  ceres::LinearSolverType linear_solver = ceres::DENSE_QR;
  ceres::TrustRegionStrategyType trust_region = ceres::LEVENBERG_MARQUARDT;
  double initial_trust_region_radius =
      CeresWarmStart::kInitialTrustRegionRadius;
  double function_tolerance = CeresWarmStart::kFunctionTolerance;
  double gradient_tolerance = CeresWarmStart::kGradientTolerance;
  /// Ceres' parameter_tolerance when >= 0; < 0: step_tolerance / (||u_in||
  /// + 1) per solve, the step test in units of u (Ceres' test is relative:
  /// ||dx|| <= (||x|| + ptol) ptol).
  double parameter_tolerance = -1.0;
};

/// One residual block h(u) (m residuals) on one parameter block u (size n),
/// forwarding to the callable of the current solve. Ceres wants a row-major
/// Jacobian: the callable's column-major one is transposed into it.
template <typename Residual>
class Cost final : public ceres::CostFunction {
 public:
  Cost(int m, int n) : jacobian_(m, n) {
    set_num_residuals(m);
    mutable_parameter_block_sizes()->push_back(n);
  }

  void Begin(Residual& evaluate) { evaluate_ = &evaluate; }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const bool want_j = jacobians != nullptr && jacobians[0] != nullptr;
    if (!(*evaluate_)(parameters[0], residuals,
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
  using RowMajorMatrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Residual* evaluate_ = nullptr;
  mutable Eigen::MatrixXd jacobian_;  // column-major, as the callable's
};

/// Ends the solve successfully once 1/2 ||h||^2 <= cost_target (the
/// comparison's residual test, which ceres::Solve lacks).
class ResidualStop final : public ceres::IterationCallback {
 public:
  explicit ResidualStop(double cost_target) : cost_target_(cost_target) {}
  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& summary) override {
    return summary.cost <= cost_target_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                        : ceres::SOLVER_CONTINUE;
  }

 private:
  double cost_target_;
};

/// The Problem (built once: the parameter block is the adapter's own buffer,
/// u is copied in and out), the options and the summary for m residuals in
/// n unknowns. Not movable (the Problem keeps pointers into it).
template <typename Evaluate>
class Adapter {
 public:
  /// Options: `settings`, one thread, nothing printed, max_num_iterations =
  /// max_iterations, max_solver_time_in_seconds = time_limit_s (0 -> 1e9,
  /// none), and the residual callback at 1/2 residual_tolerance^2. Throws
  /// std::invalid_argument when Ceres rejects the options.
  Adapter(int m, int n, const CommonOptions& common, const Settings& settings)
      : x_(Eigen::VectorXd::Zero(n)),
        stop_(0.5 * common.residual_tolerance * common.residual_tolerance),
        step_tolerance_(common.step_tolerance),
        parameter_tolerance_(settings.parameter_tolerance) {
    cost_ = new Cost<Evaluate>(m, n);  // owned by problem_
    problem_.AddResidualBlock(cost_, nullptr, x_.data());
    ceres::Solver::Options& o = options_;
    o.linear_solver_type = settings.linear_solver;
    o.trust_region_strategy_type = settings.trust_region;
    o.initial_trust_region_radius = settings.initial_trust_region_radius;
    o.max_trust_region_radius =
        std::max(o.max_trust_region_radius, o.initial_trust_region_radius);
    o.logging_type = ceres::SILENT;
    o.minimizer_progress_to_stdout = false;
    o.num_threads = 1;
    o.max_num_iterations = common.max_iterations;
    o.max_solver_time_in_seconds =
        common.time_limit_s > 0 ? common.time_limit_s : 1e9;
    o.function_tolerance = settings.function_tolerance;
    o.gradient_tolerance = settings.gradient_tolerance;
    if (parameter_tolerance_ >= 0) {
      o.parameter_tolerance = parameter_tolerance_;
    }
    o.callbacks.push_back(&stop_);
    std::string error;
    if (!o.IsValid(&error)) {
      throw std::invalid_argument("solver 'ceres': invalid Ceres options: " +
                                  error);
    }
  }
  Adapter(const Adapter&) = delete;
  Adapter& operator=(const Adapter&) = delete;

  /// Bounds of unknown j for the next solves (Ceres projects its
  /// trust-region steps onto them); +-std::numeric_limits<double>::max() is
  /// Ceres' "no bound".
  void SetBounds(int j, double lower, double upper) {
    problem_.SetParameterLowerBound(x_.data(), j, lower);
    problem_.SetParameterUpperBound(x_.data(), j, upper);
  }

  /// One ceres::Solve from u (in/out: Ceres' solution when it is usable,
  /// else u is left as it was); returns its summary.
  const ceres::Solver::Summary& Solve(Evaluate& evaluate,
                                      Eigen::Ref<Eigen::VectorXd> u) {
    if (parameter_tolerance_ < 0) {
      options_.parameter_tolerance = step_tolerance_ / (u.norm() + 1.0);
    }
    x_ = u;
    cost_->Begin(evaluate);
    ceres::Solve(options_, &problem_, &summary_);
    if (summary_.IsSolutionUsable()) u = x_;
    return summary_;
  }

  /// Trial steps of the last solve: Summary::iterations holds iteration 0
  /// (the initial evaluation) too.
  int iterations() const {
    return std::max(0, static_cast<int>(summary_.iterations.size()) - 1);
  }

 private:
  Eigen::VectorXd x_;  // the parameter block; never resized
  Cost<Evaluate>* cost_ = nullptr;
  ResidualStop stop_;
  double step_tolerance_;
  double parameter_tolerance_;
  ceres::Problem problem_;
  ceres::Solver::Options options_;
  ceres::Solver::Summary summary_;
};

}  // namespace herdbench::ceres_detail
