#include <herdbench/solvers/lm_root_solver.h>

#include <chrono>
#include <cmath>
#include <limits>

#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/lower_normal_product.h>
#include <herdbench/solvers/small_dense_kernels.h>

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

namespace {
std::string LmVersion() {
  std::string version = "built-in (Eigen " +
                        std::to_string(EIGEN_WORLD_VERSION) + "." +
                        std::to_string(EIGEN_MAJOR_VERSION) + "." +
                        std::to_string(EIGEN_MINOR_VERSION) + ")";
#ifdef HERDBENCH_TEST_SLOWDOWN_SPINS
  version += " [test slowdown build]";  // never mistaken for a real build
#endif
  return version;
}
}  // namespace

std::string LmRootSolver::library_version() const { return LmVersion(); }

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
  normal_.setZero(k, k);  // large sizes fill only the lower triangle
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
/// dynamic-size unblocked Cholesky and triangular-solve kernels. The kernels
/// of small_dense_kernels.h (J transposed once so that J^T J is a sequence
/// of column updates, a right-looking Cholesky, column-oriented solves)
/// vectorise without reordering any sum; they give the same bits as the
/// scalar row-by-row loops this step had before. Fails (returns false)
/// exactly when a pivot is not positive, as Eigen::LLT does.
template <int N>
struct FixedSquareStep {
  double lambda;
  bool operator()(const Eigen::MatrixXd& J, const Eigen::VectorXd& h,
                  Eigen::VectorXd& delta) const {
    alignas(16) double jt[N * N];  // J^T: row r of J is column r here
    alignas(16) double a[N * N];   // lower: J^T J + lambda I, then L
    small_dense::Transpose<N>(J.data(), N, jt);
    small_dense::SymmetricProductLowerAndVector<N>(jt, N, h.data(), a,
                                                   delta.data());
    small_dense::AddToDiagonal<N>(lambda, a);
    if (!small_dense::CholeskyLower<N>(a)) return false;
    small_dense::CholeskySolveInPlace<N>(a, delta.data());
    return true;
  }
};

/// The LM step of a wide M x n system (M < n) from the M x M system:
/// delta = J^T (J J^T + lambda I)^{-1} h, with the same kernels.
template <int M>
struct FixedDualStep {
  double lambda;
  Eigen::VectorXd* scratch;  // M entries
  bool operator()(const Eigen::MatrixXd& J, const Eigen::VectorXd& h,
                  Eigen::VectorXd& delta) const {
    alignas(16) double a[M * M];  // lower: J J^T + lambda I, then L
    const int n = static_cast<int>(J.cols());
    small_dense::SymmetricProductLower<M>(J.data(), n, a);
    small_dense::AddToDiagonal<M>(lambda, a);
    if (!small_dense::CholeskyLower<M>(a)) return false;
    double* w = scratch->data();
    for (int i = 0; i < M; ++i) w[i] = h[i];
    small_dense::CholeskySolveInPlace<M>(a, w);
    small_dense::TransposeTimesVector<M>(J.data(), n, w, delta.data());
    return true;
  }
};

/// Every entry of h and J finite, any size.
bool AnySizeFinite(const Eigen::VectorXd& h, const Eigen::MatrixXd& J) {
  return small_dense::AllFinite(h.data(), static_cast<int>(h.size())) &&
         small_dense::AllFinite(J.data(), static_cast<int>(J.size()));
}

}  // namespace

bool LmRootSolver::DynamicStep() {
  // Small systems: a coefficient-wise product beats Eigen's blocked GEMM
  // (whose packing overhead dominates at the paper's 10 x 10).
  const bool small = normal_.rows() <= kLazyProductMaxSize;
  if (use_dual_form_) {
    if (small) {
      normal_.noalias() = J_.lazyProduct(J_.transpose());
    } else {
      LowerOuterProduct(J_, normal_);  // the LLT reads the lower triangle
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
      LowerTransposeProduct(J_, normal_);  // the LLT reads the lower triangle
    }
    normal_.diagonal().array() += lambda_;
    llt_.compute(normal_);
    if (llt_.info() != Eigen::Success) return false;
    delta_.noalias() = J_.transpose() * h_;
    llt_.solveInPlace(delta_);
  }
  return true;
}

template <typename StepFunction, typename FiniteCheck>
void LmRootSolver::Iterate(ResidualFunction& problem,
                           Eigen::Ref<Eigen::VectorXd> u, SolveReport& report,
                           const StepFunction& step,
                           const FiniteCheck& finite) {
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
    if (!problem.Evaluate(u.data(), h_.data(), J_.data()) || !finite(h_, J_)) {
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
    if (has_bounds()) {
      // Projected LM: the move is u - P(u - delta), P the projection onto
      // the box; the step test measures that move.
      delta_ = u - (u - delta_).cwiseMax(lower_bounds()).cwiseMin(
                       upper_bounds());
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
    if (timed &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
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
                           Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) {
  // The compile-time kernels take square and wide systems; a tall one
  // (least squares, m > n) takes the dynamic normal equations.
  const bool tall = size().num_equations > size().num_unknowns;
  const bool fixed = !tall && small_dense::WithFixedSize(
      static_cast<int>(normal_.rows()), [&](auto size) {
        constexpr int K = decltype(size)::value;
        if (use_dual_form_) {
          Iterate(problem, u, report, FixedDualStep<K>{lambda_, &rhs_},
                  AnySizeFinite);
        } else {
          Iterate(problem, u, report, FixedSquareStep<K>{lambda_},
                  [](const Eigen::VectorXd& h, const Eigen::MatrixXd& J) {
                    return small_dense::AllFinite<K>(h.data()) &&
                           small_dense::AllFinite<K * K>(J.data());
                  });
        }
      });
  if (fixed) return;
  Iterate(
      problem, u, report,
      [this](const Eigen::MatrixXd&, const Eigen::VectorXd&, Eigen::VectorXd&) {
        return DynamicStep();
      },
      AnySizeFinite);
}

namespace {
constexpr OptionSpec kLmOptions[] = {
    {"lambda", "double", "[2.2e-308, 1e12]", "0.1", "0.1", "0.5"},
    {"stop_on_residual", "bool", "true | false", "true", "true", "true"},
};
}  // namespace

const BackendDescriptor& LmBackendDescriptor() {
  static const BackendDescriptor descriptor{
      "lm", "", "",
      {Capability::kWideSystems, Capability::kNeedsJacobian, Capability::kThreadSafe, Capability::kAllocationFree, Capability::kBounds, Capability::kTallSystems},
      &LmVersion,
      &MakeSolverOf<LmRootSolver>,
      OptionSchema::Of(kLmOptions), nullptr};
  return descriptor;
}

std::string_view LmRootSolver::name() const {
  return LmBackendDescriptor().name;
}

CapabilitySet LmRootSolver::capabilities() const {
  return LmBackendDescriptor().capabilities;
}

}  // namespace herdbench
