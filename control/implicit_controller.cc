#include "control/implicit_controller.h"

#include <stdexcept>
#include <utility>

namespace herdbench {

ImplicitController::ImplicitController(std::unique_ptr<HerdingProblem> problem,
                                       std::unique_ptr<RootSolver> solver,
                                       double sample_time, WarmStart warm_start)
    : problem_(std::move(problem)),
      solver_(std::move(solver)),
      residual_(*problem_),
      sample_time_(sample_time),
      warm_start_(warm_start) {
  if (!solver_->is_set_up() ||
      solver_->size().num_unknowns != problem_->action_size() ||
      solver_->size().num_equations != problem_->state_size()) {
    throw std::invalid_argument(
        "implicit controller: the solver must be set up for the problem size");
  }
  if (!(sample_time_ > 0)) {
    throw std::invalid_argument("implicit controller: T must be > 0");
  }
  guess_ = Eigen::VectorXd::Zero(problem_->action_size());
  last_root_ = guess_;
}

SolveReport ImplicitController::Compute(const Eigen::VectorXd& x,
                                        const Eigen::VectorXd& u, double t,
                                        Eigen::Ref<Eigen::VectorXd> velocity) {
  problem_->SetSample(x, t);
  if (!has_root_) last_root_ = u;
  guess_ = (warm_start_ == WarmStart::kPreviousSolution && has_root_)
               ? last_root_
               : u;
  SolveReport report = solver_->Solve(residual_, guess_);
  if (!IsHardFailure(report.status)) {
    last_root_ = guess_;
    has_root_ = true;
  }
  velocity = (last_root_ - u) / sample_time_;
  return report;
}

}  // namespace herdbench
