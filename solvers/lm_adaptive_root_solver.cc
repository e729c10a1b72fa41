#include <herdbench/solvers/lm_adaptive_root_solver.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/lower_normal_product.h>
#include <herdbench/solvers/small_dense_kernels.h>

namespace herdbench {
namespace {

constexpr double kLambdaMin = 1e-20;
constexpr double kLambdaMax = 1e20;

/// Sets the backend's verdict in one place so code, status and message agree.
void Finish(SolveReport& report, int code) {
  struct Entry {
    SolveStatus status;
    StopTest test;
    const char* message;
  };
  static constexpr Entry kEntries[] = {
      {SolveStatus::kConverged, StopTest::kResidual,
       "residual below tolerance"},
      {SolveStatus::kConverged, StopTest::kStep,
       "accepted step below step_tolerance"},
      {SolveStatus::kStalled, StopTest::kStep,
       "rejected step below step_tolerance"},
      {SolveStatus::kMaxIterations, StopTest::kMaxIterations,
       "max_iterations trial steps"},
      {SolveStatus::kTimeLimit, StopTest::kTimeLimit, "time limit reached"},
      {SolveStatus::kEvaluationFailed, StopTest::kFailure,
       "evaluation failed at an accepted iterate"},
      {SolveStatus::kStalled, StopTest::kLibrary, "damping_at_maximum"},
      {SolveStatus::kNumericalFailure, StopTest::kFailure,
       "cholesky_failed_at_maximal_damping"},
  };
  report.native_code = code;
  report.status = kEntries[code].status;
  report.stopped_by = kEntries[code].test;
  report.native_message = kEntries[code].message;
}

/// Evaluates h (and J when non-null); false if the call fails or any output
/// is non-finite.
bool EvaluateFinite(ResidualFunction& problem, const double* u,
                    Eigen::VectorXd& h, Eigen::MatrixXd* J) {
  if (!problem.Evaluate(u, h.data(), J != nullptr ? J->data() : nullptr)) {
    return false;
  }
  return small_dense::AllFinite(h.data(), static_cast<int>(h.size())) &&
         (J == nullptr ||
          small_dense::AllFinite(J->data(), static_cast<int>(J->size())));
}

}  // namespace

namespace {
std::string LmAdaptiveVersion() {
  return "built-in (Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
         std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION) + ")";
}
}  // namespace

std::string LmAdaptiveRootSolver::library_version() const { return LmAdaptiveVersion(); }

void LmAdaptiveRootSolver::DoSetup(const ProblemSize& size,
                                   const CommonOptions&,
                                   BackendOptions& options) {
  lambda0_ = options.GetDouble("lambda", 0.1, kLambdaMin, kLambdaMax);
  rule_ = options.GetChoice("rule", "marquardt", {"marquardt", "nielsen"}) ==
                  "nielsen"
              ? Rule::kNielsen
              : Rule::kMarquardt;
  const int m = size.num_equations;
  const int n = size.num_unknowns;
  use_dual_form_ = m < n;
  const int k = use_dual_form_ ? m : n;
  h_.resize(m);
  h_trial_.resize(m);
  J_.resize(m, n);
  J_trial_.resize(m, n);
  normal_.setZero(k, k);  // the dynamic path fills only the lower triangle
  damped_.setZero(k, k);
  g_.resize(n);
  rhs_.resize(m);
  delta_.resize(n);
  u_trial_.resize(n);
  transposed_.resize(n, m);
  // The compile-time-sized kernels when the normal matrix has one of their
  // sizes (a probe call: the lambda does nothing).
  // (Square and wide systems only: a tall one, m > n, takes the dynamic
  // normal equations.)
  fixed_size_ = m <= n && small_dense::WithFixedSize(k, [](auto) {});
  // Size the factorisation once (an identity factorises trivially); moving
  // a fresh Eigen::LLT in trips -Wmaybe-uninitialized in GCC 12.
  llt_.compute(Eigen::MatrixXd::Identity(k, k));
}

void LmAdaptiveRootSolver::FormNormalEquations() {
  if (fixed_size_) {
    const int k = static_cast<int>(normal_.rows());
    const int n = static_cast<int>(J_.cols());
    small_dense::WithFixedSize(k, [&](auto size) {
      constexpr int K = decltype(size)::value;
      if (use_dual_form_) {  // J J^T: the columns of J are the updates
        small_dense::SymmetricProductLower<K>(J_.data(), n, normal_.data());
        small_dense::TransposeTimesVector<K>(J_.data(), n, h_.data(),
                                             g_.data());
      } else {  // J^T J: the rows of J are the updates
        small_dense::Transpose<K>(J_.data(), K, transposed_.data());
        small_dense::SymmetricProductLowerAndVector<K>(
            transposed_.data(), K, h_.data(), normal_.data(), g_.data());
      }
    });
    return;
  }
  // Lower triangles only: ComputeStep's LLT reads nothing else.
  if (use_dual_form_) {
    LowerOuterProduct(J_, normal_);
  } else {
    LowerTransposeProduct(J_, normal_);
  }
  g_.noalias() = J_.transpose() * h_;
}

bool LmAdaptiveRootSolver::ComputeStep() {
  if (fixed_size_) {
    bool ok = false;
    small_dense::WithFixedSize(
        static_cast<int>(normal_.rows()), [&](auto size) {
          constexpr int K = decltype(size)::value;
          double* a = damped_.data();
          const double* src = normal_.data();
      // Copy the pairs CholeskyLower reads: rows (j & ~1)..K-1 of
      // column j.
#pragma GCC unroll 16
          for (int j = 0; j < K; ++j) {
#pragma GCC unroll 16
            for (int i = j & ~1; i < K; i += 2) {
              small_dense::StorePair(a + j * K + i,
                                     small_dense::LoadPair(src + j * K + i));
            }
          }
          small_dense::AddToDiagonal<K>(lambda_, a);
          if (!small_dense::CholeskyLower<K>(a)) return;
          if (use_dual_form_) {
            rhs_ = h_;
            small_dense::CholeskySolveInPlace<K>(a, rhs_.data());
            small_dense::TransposeTimesVector<K>(J_.data(),
                                                 static_cast<int>(J_.cols()),
                                                 rhs_.data(), delta_.data());
          } else {
            delta_ = g_;
            small_dense::CholeskySolveInPlace<K>(a, delta_.data());
          }
          ok = true;
        });
    return ok && small_dense::AllFinite(delta_.data(),
                                        static_cast<int>(delta_.size()));
  }
  damped_.triangularView<Eigen::Lower>() = normal_;  // all the LLT reads
  damped_.diagonal().array() += lambda_;
  llt_.compute(damped_);
  if (llt_.info() != Eigen::Success) return false;
  if (use_dual_form_) {
    rhs_ = h_;
    llt_.solveInPlace(rhs_);
    delta_.noalias() = J_.transpose() * rhs_;
  } else {
    delta_ = g_;
    llt_.solveInPlace(delta_);
  }
  return delta_.allFinite();
}

bool LmAdaptiveRootSolver::UpdateDamping(bool accepted, double rho) {
  if (rule_ == Rule::kMarquardt) {
    lambda_ = accepted ? lambda_ / 10.0 : lambda_ * 10.0;
  } else if (accepted) {
    const double t = 2.0 * rho - 1.0;
    lambda_ *= std::max(1.0 / 3.0, 1.0 - t * t * t);
    nu_ = 2.0;
  } else {
    lambda_ *= nu_;
    nu_ *= 2.0;
  }
  lambda_ = std::max(lambda_, kLambdaMin);
  if (lambda_ > kLambdaMax) {
    lambda_ = kLambdaMax;
    return false;
  }
  return true;
}

void LmAdaptiveRootSolver::DoSolve(ResidualFunction& problem,
                                   Eigen::Ref<Eigen::VectorXd> u,
                                   SolveReport& report) {
  const CommonOptions& opt = common_options();
  const auto start = std::chrono::steady_clock::now();
  const auto out_of_time = [&] {
    return opt.time_limit_s > 0 && std::chrono::duration<double>(
                                       std::chrono::steady_clock::now() - start)
                                           .count() > opt.time_limit_s;
  };
  lambda_ = lambda0_;
  nu_ = 2.0;
  accepted_ = 0;
  report.iterations = 0;
  const bool fused = problem.JacobianComesWithResidual();
  if (!EvaluateFinite(problem, u.data(), h_, &J_)) return Finish(report, 5);
  double cost = 0.5 * h_.squaredNorm();
  const double cost_target =
      0.5 * opt.residual_tolerance * opt.residual_tolerance;
  if (cost <= cost_target) return Finish(report, 0);
  FormNormalEquations();

  while (report.iterations < opt.max_iterations) {
    ++report.iterations;
    const bool step_ok = ComputeStep();
    bool accepted = false;
    double rho = 0.0;
    double cost_trial = 0.0;
    if (step_ok && has_bounds()) {
      // Projected LM: the trial is P(u - delta), P the projection onto the
      // box; delta becomes the move actually made, and the model's
      // predicted decrease is that of the move (g^T d - 1/2 ||J d||^2).
      u_trial_ = (u - delta_).cwiseMax(lower_bounds()).cwiseMin(upper_bounds());
      delta_ = u - u_trial_;
      rhs_.noalias() = J_ * delta_;
      projected_decrease_ = g_.dot(delta_) - 0.5 * rhs_.squaredNorm();
    }
    if (step_ok) {
      if (!has_bounds()) u_trial_ = u - delta_;
      // With a Jacobian that comes with the residual (an analytic one), h
      // and J together: J costs little more here and needs no evaluation
      // after an accepted trial. A trial is judged by h alone; a
      // non-finite J fails the solve only once the trial is accepted, as a
      // separate J evaluation would.
      if (problem.Evaluate(u_trial_.data(), h_trial_.data(),
                           fused ? J_trial_.data() : nullptr) &&
          small_dense::AllFinite(h_trial_.data(),
                                 static_cast<int>(h_trial_.size()))) {
        cost_trial = 0.5 * h_trial_.squaredNorm();
        // Predicted decrease of the linear model: 1/2 D^T (lambda D + J^T h).
        const double predicted =
            has_bounds() ? projected_decrease_
                         : 0.5 * delta_.dot(lambda_ * delta_ + g_);
        rho = predicted > 0 ? (cost - cost_trial) / predicted : 0.0;
        accepted = rule_ == Rule::kMarquardt ? cost_trial < cost : rho > 0;
      }
    }
    const double step2 = step_ok ? delta_.squaredNorm() : 0.0;
    const double eps2 = opt.step_tolerance * opt.step_tolerance;
    if (accepted) {
      u = u_trial_;
      h_.swap(h_trial_);
      cost = cost_trial;
      ++accepted_;
      if (cost <= cost_target) return Finish(report, 0);
      if (step2 <= eps2) return Finish(report, 1);
      if (fused) {
        J_.swap(J_trial_);
      } else if (!problem.Evaluate(u.data(), nullptr, J_.data())) {
        return Finish(report, 5);
      }
      if (!small_dense::AllFinite(J_.data(), static_cast<int>(J_.size()))) {
        return Finish(report, 5);
      }
      FormNormalEquations();
    } else if (step_ok && step2 <= eps2) {
      return Finish(report, 2);
    }
    if (!UpdateDamping(accepted, rho)) return Finish(report, step_ok ? 6 : 7);
    if (out_of_time()) return Finish(report, 4);
  }
  Finish(report, 3);
}

namespace {
constexpr OptionSpec kLmAdaptiveOptions[] = {
    {"lambda", "double", "[1e-12, 1e12]", "0.1", "0.1", "0.5"},
    {"rule", "choice", "marquardt | nielsen", "marquardt", "marquardt", "nielsen"},
};
}  // namespace

const BackendDescriptor& LmAdaptiveBackendDescriptor() {
  static const BackendDescriptor descriptor{
      "lm-adaptive", "", "",
      {Capability::kWideSystems, Capability::kNeedsJacobian, Capability::kThreadSafe, Capability::kAllocationFree, Capability::kBounds, Capability::kTallSystems},
      &LmAdaptiveVersion,
      &MakeSolverOf<LmAdaptiveRootSolver>,
      OptionSchema::Of(kLmAdaptiveOptions), nullptr};
  return descriptor;
}

std::string_view LmAdaptiveRootSolver::name() const {
  return LmAdaptiveBackendDescriptor().name;
}

CapabilitySet LmAdaptiveRootSolver::capabilities() const {
  return LmAdaptiveBackendDescriptor().capabilities;
}

}  // namespace herdbench
