#pragma once

// The one driver of NLopt (through nlopt.hpp) for h(u) = 0, used by the
// `nlopt-slsqp` and `nlopt-lsq` backends (nlopt_*_root_solver.cc) and by
// their direct halves (nlopt_direct_solver.cc), so each pair makes the same
// calls by construction. Internal: include it only from those translation
// units.
//
// The residual reaches it as a callable `bool evaluate(const double* u,
// double* h, double* J)` (h always wanted, J null when not wanted; J
// column-major m x n): the backends pass one that also checks finiteness,
// catches exceptions and records failures (nlopt_backend_workspace.h), the
// direct halves the plain DirectResidual.

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <nlopt.hpp>

#include <herdbench/solvers/nlopt_slsqp_root_solver.h>  // CallbackTests, RunOptimize
#include <herdbench/solvers/solver_options.h>

namespace herdbench::nlopt_internal {

/// What NLopt minimizes.
enum class Formulation {
  /// `nlopt-slsqp`: min 1/2 ||u - u_k||^2 s.t. h(u) = 0, equality tolerance
  /// residual_tolerance / sqrt(m) per component.
  kClosestRoot,
  /// `nlopt-lsq`: min 1/2 ||h(u)||^2, stopval = 1/2 residual_tolerance^2.
  kLeastSquares,
};

/// The library settings that are not derived from the common options (the
/// backends' options); the initial values are the warm-start profile's with
/// the backends' default options, except xtol_abs (step_tolerance there).
struct Settings {
  nlopt::algorithm algorithm = nlopt::LD_SLSQP;
  double xtol_abs = 0.0;    ///< 0: none
  int max_evaluations = 0;  ///< maxeval; 0: none
  int vector_storage = 20;  ///< kLeastSquares only (always set: NLopt's
                            ///< default grows with maxeval)
};

/// The nlopt::opt, its callbacks and the comparison's callback tests
/// (CallbackTests: the residual test and the iteration budget NLopt lacks)
/// for m equations in n unknowns. Not movable (NLopt keeps pointers to it).
template <typename Evaluate>
class Adapter {
 public:
  /// Also maxtime = time_limit_s (0 = none, as in NLopt).
  Adapter(Formulation formulation, int m, int n, const CommonOptions& common,
          const Settings& settings)
      : formulation_(formulation),
        opt_(settings.algorithm, n),
        x_(n, 0.0),
        h_(m),
        J_(m, n) {
    if (formulation == Formulation::kClosestRoot) {
      opt_.set_min_objective(&Distance, this);
      // |h_i| <= tol / sqrt(m) for all i implies ||h||_2 <= tol.
      const double tol = common.residual_tolerance / std::sqrt(double(m));
      opt_.add_equality_mconstraint(&Constraints, this,
                                    std::vector<double>(m, tol));
      anchor_.resize(n);
    } else {
      opt_.set_min_objective(&SumOfSquares, this);
      // NLopt's own stop value is the residual test exactly: f <= 1/2 tol^2.
      opt_.set_stopval(0.5 * common.residual_tolerance *
                       common.residual_tolerance);
    }
    if (settings.xtol_abs > 0) opt_.set_xtol_abs(settings.xtol_abs);
    if (settings.max_evaluations > 0) {
      opt_.set_maxeval(settings.max_evaluations);
    }
    opt_.set_maxtime(common.time_limit_s);
    if (formulation == Formulation::kLeastSquares) {
      opt_.set_vector_storage(settings.vector_storage);
    }
    tests_.Setup(n, common.residual_tolerance, common.max_iterations);
  }
  Adapter(const Adapter&) = delete;
  Adapter& operator=(const Adapter&) = delete;

  /// For the per-solve box (SetSolveBox), set before Solve.
  nlopt::opt& opt() { return opt_; }

  /// One optimize from u (u_k, the anchor of kClosestRoot); returns the
  /// nlopt_result code. A failed evaluation force-stops the solve (the
  /// constraints or the objective are reported as HUGE_VAL), and so do the
  /// callback tests. The results are tests() and x().
  int Solve(Evaluate& evaluate, const Eigen::Ref<const Eigen::VectorXd>& u) {
    evaluate_ = &evaluate;
    tests_.Begin();
    if (formulation_ == Formulation::kClosestRoot) anchor_ = u;
    Eigen::Map<Eigen::VectorXd>(x_.data(), u.size()) = u;
    const int code = RunOptimize(opt_, x_);
    evaluate_ = nullptr;
    return code;
  }

  const CallbackTests& tests() const { return tests_; }
  /// NLopt's x after the last solve.
  const std::vector<double>& x() const { return x_; }

  /// u after the last solve as a direct user takes it: the point the
  /// callback tests stopped at, else NLopt's x.
  void TakeResult(Eigen::Ref<Eigen::VectorXd> u) const {
    if (tests_.residual_reached() || tests_.budget_reached() ||
        tests_.looping()) {
      u = tests_.stop_point();
    } else {
      u = Eigen::Map<const Eigen::VectorXd>(x_.data(), u.size());
    }
  }

 private:
  static double Distance(unsigned n, const double* x, double* grad,
                         void* data) {
    auto* self = static_cast<Adapter*>(data);
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    if (grad != nullptr) {
      Eigen::Map<Eigen::VectorXd>(grad, n) = xv - self->anchor_;
    }
    return 0.5 * (xv - self->anchor_).squaredNorm();
  }

  static void Constraints(unsigned m, double* result, unsigned n,
                          const double* x, double* grad, void* data) {
    auto* self = static_cast<Adapter*>(data);
    double* J = grad != nullptr ? self->J_.data() : nullptr;
    if (!(*self->evaluate_)(x, result, J)) {
      self->opt_.force_stop();
      for (unsigned i = 0; i < m; ++i) result[i] = HUGE_VAL;
      return;
    }
    if (self->tests_.Check(x,
                           Eigen::Map<const Eigen::VectorXd>(result, m).norm(),
                           grad != nullptr)) {
      self->opt_.force_stop();
    }
    if (grad != nullptr) {
      // NLopt wants grad[i * n + j] = dc_i/dx_j (row-major m x n), which is
      // the memory layout of the column-major n x m matrix J^T.
      Eigen::Map<Eigen::MatrixXd>(grad, n, m) = self->J_.transpose();
    }
  }

  static double SumOfSquares(unsigned n, const double* x, double* grad,
                             void* data) {
    auto* self = static_cast<Adapter*>(data);
    double* J = grad != nullptr ? self->J_.data() : nullptr;
    if (!(*self->evaluate_)(x, self->h_.data(), J)) {
      self->opt_.force_stop();
      return HUGE_VAL;
    }
    if (self->tests_.Check(x, self->h_.norm(), grad != nullptr)) {
      self->opt_.force_stop();
    }
    if (grad != nullptr) {
      Eigen::Map<Eigen::VectorXd>(grad, n).noalias() =
          self->J_.transpose() * self->h_;
    }
    return 0.5 * self->h_.squaredNorm();
  }

  Formulation formulation_;
  nlopt::opt opt_;
  Evaluate* evaluate_ = nullptr;  // valid during Solve only
  CallbackTests tests_;
  std::vector<double> x_;   // NLopt's in/out iterate
  Eigen::VectorXd anchor_;  // u_k (kClosestRoot)
  Eigen::VectorXd h_;       // the residual (kLeastSquares)
  Eigen::MatrixXd J_;       // column-major m x n scratch
};

}  // namespace herdbench::nlopt_internal
