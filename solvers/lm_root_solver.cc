#include "solvers/lm_root_solver.h"

#include <chrono>
#include <limits>

#include "solvers/backend_factories.h"

namespace herdbench {
namespace {

constexpr int kLazyProductMaxSize = 24;

}  // namespace

std::string LmRootSolver::library_version() const {
  return "built-in (Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
         std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION) + ")";
}

void LmRootSolver::DoSetup(const ProblemSize& size, const CommonOptions&,
                           BackendOptions& options) {
  lambda_ = options.GetDouble("lambda", 0.1, std::numeric_limits<double>::min(),
                              1e12);
  const int m = size.num_equations;
  const int n = size.num_unknowns;
  use_dual_form_ = m < n;
  const int k = use_dual_form_ ? m : n;
  h_.resize(m);
  J_.resize(m, n);
  normal_.resize(k, k);
  rhs_.resize(k);
  delta_.resize(n);
  // Size the factorisation once (an identity factorises trivially); moving
  // a fresh Eigen::LLT in trips -Wmaybe-uninitialized in GCC 12.
  llt_.compute(Eigen::MatrixXd::Identity(k, k));
}

void LmRootSolver::DoSolve(ResidualFunction& problem,
                           Eigen::Ref<Eigen::VectorXd> u,
                           SolveReport& report) {
  const CommonOptions& opt = common_options();
  const bool timed = opt.time_limit_s > 0;
  const auto start = std::chrono::steady_clock::now();
  const double eps2 = opt.step_tolerance * opt.step_tolerance;
  report.status = SolveStatus::kMaxIterations;
  report.native_code = 1;
  report.native_message = "k_max updates applied";
  for (int k = 0; k < opt.max_iterations; ++k) {
    if (!problem.Evaluate(u.data(), h_.data(), J_.data()) || !h_.allFinite() ||
        !J_.allFinite()) {
      report.status = SolveStatus::kEvaluationFailed;
      report.native_code = 3;
      report.native_message = "residual evaluation failed";
      return;
    }
    // Small systems: a coefficient-wise product beats Eigen's blocked GEMM
    // (whose packing overhead dominates at the paper's 10 x 10).
    const bool small = normal_.rows() <= kLazyProductMaxSize;
    if (use_dual_form_) {
      if (small) {
        normal_.noalias() = J_.lazyProduct(J_.transpose());
      } else {
        normal_.noalias() = J_ * J_.transpose();
      }
      normal_.diagonal().array() += lambda_;
      llt_.compute(normal_);
      if (llt_.info() != Eigen::Success) break;
      rhs_ = h_;
      llt_.solveInPlace(rhs_);
      delta_.noalias() = J_.transpose() * rhs_;
    } else {
      if (small) {
        normal_.noalias() = J_.transpose().lazyProduct(J_);
      } else {
        normal_.noalias() = J_.transpose() * J_;
      }
      normal_.diagonal().array() += lambda_;
      llt_.compute(normal_);
      if (llt_.info() != Eigen::Success) break;
      delta_.noalias() = J_.transpose() * h_;
      llt_.solveInPlace(delta_);
    }
    u -= delta_;
    ++report.iterations;
    if (delta_.squaredNorm() <= eps2) {
      report.status = SolveStatus::kConverged;
      report.native_code = 0;
      report.native_message = "step below epsilon";
      return;
    }
    if (timed && std::chrono::duration<double>(
                     std::chrono::steady_clock::now() - start)
                         .count() > opt.time_limit_s) {
      report.status = SolveStatus::kTimeLimit;
      report.native_code = 2;
      report.native_message = "time limit reached";
      return;
    }
  }
  if (llt_.info() != Eigen::Success) {
    report.status = SolveStatus::kNumericalFailure;
    report.native_code = 4;
    report.native_message = "damped normal matrix not positive definite";
  }
}

std::unique_ptr<RootSolver> MakeLmRootSolver() {
  return std::make_unique<LmRootSolver>();
}

}  // namespace herdbench
