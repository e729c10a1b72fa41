#pragma once

// The one driver of Eigen's HybridNonLinearSolver (MINPACK hybrj port) for
// h(u) = 0, used by the `eigen_hybrid` backend (eigen_hybrid_root_solver.cc)
// and by its direct half (eigen_hybrid_direct_solver.cc), so the two make
// the same calls by construction. Internal: include it only from a
// translation unit that does not include <unsupported/Eigen/LevenbergMarquardt>
// (both define Eigen::LevenbergMarquardtSpace::Status).
//
// The residual reaches it as a callable `bool evaluate(const double* u,
// double* h, double* J)` (h or J null when not wanted): the backend passes
// one that also checks finiteness and records failures, the direct half the
// plain DirectResidual.

#include <unsupported/Eigen/NonLinearOptimization>

namespace herdbench::eigen_hybrid_detail {

/// hybrj's functor: forwards to the callable of the current solve and
/// applies the comparison's tests after every single evaluation (hybrj runs
/// several Broyden steps inside one solveOneStep call, so testing between
/// calls would miss them). A negative return aborts hybrj (UserAsked):
///  - residual test: a point with ||h||_2 <= residual_tolerance is recorded
///    in `converged_x` and ends the solve;
///  - iteration budget: the (max_trials + 1)-th trial evaluation is refused,
///    so hybrj ends at its last accepted iterate;
///  - a failed evaluation (the callable returned false).
template <typename Evaluate>
struct Functor {
  Evaluate* evaluate = nullptr;
  double residual_tolerance = 0.0;
  long max_trials = 0;
  long evaluations = 0;  // calls of operator(): 1 initial + trials
  bool residual_reached = false;
  bool budget_reached = false;
  Eigen::VectorXd converged_x;

  long trials() const { return evaluations > 0 ? evaluations - 1 : 0; }

  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& fvec) {
    if (evaluations > max_trials) {  // would be trial max_trials + 1
      budget_reached = true;
      return -1;
    }
    ++evaluations;
    if (!(*evaluate)(x.data(), fvec.data(), nullptr)) return -1;
    if (fvec.norm() <= residual_tolerance) {
      converged_x = x;
      residual_reached = true;
      return -1;
    }
    return 0;
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& fjac) {
    return (*evaluate)(x.data(), nullptr, fjac.data()) ? 0 : -1;
  }
};

/// The functor, the solver that references it, and the iterate buffer, set
/// up once for n unknowns.
template <typename Evaluate>
class Adapter {
 public:
  using Status = Eigen::HybridNonLinearSolverSpace::Status;

  /// factor: hybrj's initial step bound factor; at most max_iterations
  /// trial steps (maxfev is set so that it never fires first).
  Adapter(int n, double factor, long max_iterations)
      : solver_(functor_), x_(n) {
    functor_.converged_x.resize(n);
    functor_.max_trials = max_iterations;
    solver_.parameters.factor = factor;
    solver_.parameters.maxfev =
        static_cast<Eigen::DenseIndex>(max_iterations) + 2;
  }

  /// One solve from u (in/out: the point meeting the residual test, else
  /// hybrj's last accepted iterate). `keep_going()` is asked before each
  /// solveOneStep; a false answer stops the solve (Running is returned).
  template <typename KeepGoing>
  Status Solve(Evaluate& evaluate, Eigen::Ref<Eigen::VectorXd> u, double xtol,
               double residual_tolerance, KeepGoing&& keep_going) {
    functor_.evaluate = &evaluate;
    functor_.residual_tolerance = residual_tolerance;
    functor_.evaluations = 0;
    functor_.residual_reached = functor_.budget_reached = false;
    solver_.parameters.xtol = xtol;
    x_ = u;
    Status status = solver_.solveInit(x_);
    while (status == Eigen::HybridNonLinearSolverSpace::Running &&
           keep_going()) {
      status = solver_.solveOneStep(x_);
    }
    // hybrj moves x only on successful steps: always finite.
    u = functor_.residual_reached ? functor_.converged_x : x_;
    return status;
  }

  const Functor<Evaluate>& functor() const { return functor_; }
  const Eigen::HybridNonLinearSolver<Functor<Evaluate>>& solver() const {
    return solver_;
  }

 private:
  Functor<Evaluate> functor_;  // before solver_, which keeps a reference
  Eigen::HybridNonLinearSolver<Functor<Evaluate>> solver_;
  Eigen::VectorXd x_;
};

}  // namespace herdbench::eigen_hybrid_detail
