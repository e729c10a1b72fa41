#include "solvers/lm_root_solver.h"

#include <cmath>

#include <chrono>
#include <limits>

#include "solvers/backend_factories.h"

namespace herdbench {
namespace {

constexpr int kLazyProductMaxSize = 24;

#ifdef HERDBENCH_TEST_SLOWDOWN_SPINS
// Test only (CMake option HERDBENCH_TEST_SLOWDOWN): a fixed amount of extra
// work per LM iteration that the optimiser cannot remove, so the regression
// gate's self-test has a deliberately slowed build to catch. Results are
// unchanged; only the cost grows.
void TestSlowdown() {
  for (volatile int spin = 0; spin < HERDBENCH_TEST_SLOWDOWN_SPINS;
       spin = spin + 1) {
  }
}
#endif

}  // namespace

std::string LmRootSolver::library_version() const {
  std::string version = "built-in (Eigen " +
                        std::to_string(EIGEN_WORLD_VERSION) + "." +
                        std::to_string(EIGEN_MAJOR_VERSION) + "." +
                        std::to_string(EIGEN_MINOR_VERSION) + ")";
#ifdef HERDBENCH_TEST_SLOWDOWN_SPINS
  version += " [test slowdown build]";  // never mistaken for a real build
#endif
  return version;
}

void LmRootSolver::DoSetup(const ProblemSize& size, const CommonOptions&,
                           BackendOptions& options) {
  lambda_ = options.GetDouble("lambda", 0.1, std::numeric_limits<double>::min(),
                              1e12);
  stop_on_residual_ = options.GetBool("stop_on_residual", true);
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

namespace {

/// The LM step of a square N x N system on the stack: delta =
/// (J^T J + lambda I)^{-1} J^T h, J column-major N x N.
///
/// Why not Eigen::LLT on a fixed-size matrix: at N = 10 Eigen still runs its
/// dynamic-size unblocked Cholesky and triangular-solve kernels (callgrind:
/// ~7000 instructions per step, more than the Jacobian evaluation). With N
/// known at compile time the symmetric product, the Cholesky factorisation
/// and the two triangular solves below unroll into ~1/4 of that. Same
/// arithmetic as the dynamic step up to rounding; fails (returns false)
/// exactly when a pivot is not positive, as Eigen::LLT does.
template <int N>
struct FixedSquareStep {
  double lambda;
  bool operator()(const Eigen::MatrixXd& J, const Eigen::VectorXd& h,
                  Eigen::VectorXd& delta) const {
    const double* jd = J.data();  // J(r, c) = jd[c * N + r]
    const double* hd = h.data();
    double a[N][N];  // lower triangle: J^T J + lambda I, then its factor L
    double g[N];     // J^T h, then the solution
    for (int i = 0; i < N; ++i) {
      const double* ci = jd + i * N;
      for (int j = 0; j <= i; ++j) {
        const double* cj = jd + j * N;
        double sum = 0.0;
        for (int r = 0; r < N; ++r) sum += ci[r] * cj[r];
        a[i][j] = sum;
      }
      a[i][i] += lambda;
      double sum = 0.0;
      for (int r = 0; r < N; ++r) sum += ci[r] * hd[r];
      g[i] = sum;
    }
    for (int j = 0; j < N; ++j) {  // Cholesky: a = L L^T
      double d = a[j][j];
      for (int k = 0; k < j; ++k) d -= a[j][k] * a[j][k];
      if (!(d > 0.0)) return false;
      d = std::sqrt(d);
      a[j][j] = d;
      const double inv = 1.0 / d;
      for (int i = j + 1; i < N; ++i) {
        double sum = a[i][j];
        for (int k = 0; k < j; ++k) sum -= a[i][k] * a[j][k];
        a[i][j] = sum * inv;
      }
    }
    for (int i = 0; i < N; ++i) {  // L y = g
      double sum = g[i];
      for (int k = 0; k < i; ++k) sum -= a[i][k] * g[k];
      g[i] = sum / a[i][i];
    }
    for (int i = N - 1; i >= 0; --i) {  // L^T delta = y
      double sum = g[i];
      for (int k = i + 1; k < N; ++k) sum -= a[k][i] * g[k];
      g[i] = sum / a[i][i];
    }
    for (int i = 0; i < N; ++i) delta[i] = g[i];
    return true;
  }
};

}  // namespace

bool LmRootSolver::DynamicStep() {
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
    if (llt_.info() != Eigen::Success) return false;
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
    if (llt_.info() != Eigen::Success) return false;
    delta_.noalias() = J_.transpose() * h_;
    llt_.solveInPlace(delta_);
  }
  return true;
}

template <typename StepFunction>
void LmRootSolver::Iterate(ResidualFunction& problem,
                           Eigen::Ref<Eigen::VectorXd> u, SolveReport& report,
                           const StepFunction& step) {
  const CommonOptions& opt = common_options();
  const bool timed = opt.time_limit_s > 0;
  const auto start = std::chrono::steady_clock::now();
  const double eps2 = opt.step_tolerance * opt.step_tolerance;
  const double tol2 = opt.residual_tolerance * opt.residual_tolerance;
  report.status = SolveStatus::kMaxIterations;
  report.native_code = 1;
  report.native_message = "k_max updates applied";
  report.stopped_by = StopTest::kMaxIterations;
  for (int k = 0; k < opt.max_iterations; ++k) {
#ifdef HERDBENCH_TEST_SLOWDOWN_SPINS
    TestSlowdown();
#endif
    if (!problem.Evaluate(u.data(), h_.data(), J_.data()) || !h_.allFinite() ||
        !J_.allFinite()) {
      report.status = SolveStatus::kEvaluationFailed;
      report.native_code = 3;
      report.native_message = "residual evaluation failed";
      report.stopped_by = StopTest::kFailure;
      return;
    }
    if (stop_on_residual_ && h_.squaredNorm() <= tol2) {
      report.status = SolveStatus::kConverged;
      report.native_code = 5;
      report.native_message = "residual below tolerance";
      report.stopped_by = StopTest::kResidual;
      return;
    }
    if (!step(J_, h_, delta_)) {
      report.status = SolveStatus::kNumericalFailure;
      report.native_code = 4;
      report.native_message = "damped normal matrix not positive definite";
      report.stopped_by = StopTest::kFailure;
      return;
    }
    u -= delta_;
    ++report.iterations;
    if (delta_.squaredNorm() <= eps2) {
      report.status = SolveStatus::kConverged;
      report.native_code = 0;
      report.native_message = "step below epsilon";
      report.stopped_by = StopTest::kStep;
      return;
    }
    if (timed && std::chrono::duration<double>(
                     std::chrono::steady_clock::now() - start)
                         .count() > opt.time_limit_s) {
      report.status = SolveStatus::kTimeLimit;
      report.native_code = 2;
      report.native_message = "time limit reached";
      report.stopped_by = StopTest::kTimeLimit;
      return;
    }
  }
}

void LmRootSolver::DoSolve(ResidualFunction& problem,
                           Eigen::Ref<Eigen::VectorXd> u,
                           SolveReport& report) {
  if (!use_dual_form_) {
    switch (J_.cols()) {
      case 4:
        return Iterate(problem, u, report, FixedSquareStep<4>{lambda_});
      case 6:
        return Iterate(problem, u, report, FixedSquareStep<6>{lambda_});
      case 8:
        return Iterate(problem, u, report, FixedSquareStep<8>{lambda_});
      case 10:
        return Iterate(problem, u, report, FixedSquareStep<10>{lambda_});
      case 12:
        return Iterate(problem, u, report, FixedSquareStep<12>{lambda_});
      default:
        break;
    }
  }
  Iterate(problem, u, report,
          [this](const Eigen::MatrixXd&, const Eigen::VectorXd&,
                 Eigen::VectorXd&) { return DynamicStep(); });
}

std::unique_ptr<RootSolver> MakeLmRootSolver() {
  return std::make_unique<LmRootSolver>();
}

}  // namespace herdbench
