#include <herdbench/control/implicit_controller.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include <herdbench/models/agent_distance.h>
#include <herdbench/models/dimension.h>

namespace herdbench {

bool TakesStepLimit(CapabilitySet capabilities, StepLimit limit) {
  switch (limit) {
    case StepLimit::kNone:
      return true;
    case StepLimit::kReachableBox:
      return capabilities.Has(Capability::kBounds);
    case StepLimit::kPenalty:
      return capabilities.Has(Capability::kTallSystems);
  }
  return false;
}

ImplicitController::ImplicitController(std::unique_ptr<HerdingProblem> problem,
                                       std::unique_ptr<RootSolver> solver,
                                       double sample_time, Predictor predictor)
    : ImplicitController(std::move(problem), std::move(solver), [&] {
        ImplicitControllerOptions o;
        o.sample_time = sample_time;
        o.predictor = predictor;
        return o;
      }()) {}

ImplicitController::ImplicitController(std::unique_ptr<HerdingProblem> problem,
                                       std::unique_ptr<RootSolver> solver,
                                       const ImplicitControllerOptions& options)
    : problem_(std::move(problem)),
      solver_(std::move(solver)),
      residual_(*problem_),
      options_(options),
      sample_time_(options.sample_time),
      penalized_(residual_, options.step_limit == StepLimit::kPenalty
                                ? std::max(options.penalty_weight, 0.0)
                                : 0.0) {
  const int m = problem_->state_size(), n = problem_->action_size();
  const bool penalty = options_.step_limit == StepLimit::kPenalty;
  const int equations = penalty ? m + n : m;
  if (!solver_->is_set_up() || solver_->size().num_unknowns != n ||
      solver_->size().num_equations != equations) {
    throw std::invalid_argument(
        std::string("implicit controller: the solver must be set up for ") +
        (penalty ? "the penalised system (m + n equations)"
                 : "the problem size"));
  }
  if (!(sample_time_ > 0)) {
    throw std::invalid_argument("implicit controller: T must be > 0");
  }
  if (!TakesStepLimit(solver_->capabilities(), options_.step_limit)) {
    throw std::invalid_argument(
        "implicit controller: solver '" + std::string(solver_->name()) +
        "' cannot take the step limit " +
        std::string(ToString(options_.step_limit)));
  }
  if (options_.step_limit == StepLimit::kReachableBox) {
    if (!(options_.step_limit_factor > 0) || !(options_.v_max > 0)) {
      throw std::invalid_argument(
          "implicit controller: reachable-box needs kappa > 0 and v_max > 0");
    }
  }
  if (penalty && !(options_.penalty_weight > 0)) {
    throw std::invalid_argument(
        "implicit controller: penalty needs a weight mu > 0");
  }
  if (options_.predictor == Predictor::kNearest) {
    if (options_.multistart_starts < 2 || !(options_.multistart_radius > 0)) {
      throw std::invalid_argument(
          "implicit controller: nearest needs >= 2 starts and a radius > 0");
    }
    // Fixed offsets d_j, each herder's uniform in the unit disc (seed 1):
    // every sample and every run tries the same pattern around u_k.
    offsets_.setZero(n, options_.multistart_starts);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int j = 2; j < options_.multistart_starts; ++j) {
      for (int i = 0; i + 1 < n; i += kDim) {
        const double r = std::sqrt(unit(rng));
        const double a = 2.0 * std::acos(-1.0) * unit(rng);
        offsets_(i, j) = r * std::cos(a);
        offsets_(i + 1, j) = r * std::sin(a);
      }
    }
  }
  guess_ = Eigen::VectorXd::Zero(n);
  start_ = last_root_ = rate_ = predicted_ = lower_ = upper_ = candidate_ =
      guess_;
  h_work_.resize(m);
  f_work_.resize(m);
  rhs_work_.resize(m);
  ju_work_.resize(m, n);
  jx_work_.resize(m, m);
}

double ImplicitController::ResidualNorm(const Eigen::VectorXd& v) {
  if (!v.allFinite() ||
      !problem_->Evaluate(v.data(), h_work_.data())) {
    return std::numeric_limits<double>::infinity();
  }
  const double norm = h_work_.norm();
  return std::isfinite(norm) ? norm : std::numeric_limits<double>::infinity();
}

void ImplicitController::Extrapolate(double t) {
  const int points = options_.predictor == Predictor::kLinear ? 2 : 3;
  const int used = std::min<int>(points, static_cast<int>(history_.size()));
  const std::size_t first = history_.size() - static_cast<std::size_t>(used);
  Eigen::VectorXd& out = predicted_;
  out.setZero();
  for (std::size_t i = first; i < history_.size(); ++i) {
    double weight = 1.0;
    for (std::size_t j = first; j < history_.size(); ++j) {
      if (j == i) continue;
      weight *= (t - history_[j].t) / (history_[i].t - history_[j].t);
    }
    out += weight * history_[i].u;
  }
}

bool ImplicitController::TangentRate(const Eigen::VectorXd& root,
                                     Eigen::VectorXd* rate) {
  if (!problem_->Evaluate(root.data(), h_work_.data(), ju_work_.data(),
                          jx_work_.data(), f_work_.data())) {
    return false;
  }
  rhs_work_.noalias() = jx_work_ * f_work_;
  rhs_work_ += problem_->residual_time_derivative();
  // Least-norm solution of J_u u_dot = -rhs (the inverse when square and
  // regular; for wide herds the smallest herder velocity that does it).
  cod_.compute(ju_work_);
  if (cod_.rank() < ju_work_.rows()) return false;
  *rate = -cod_.solve(rhs_work_);
  return rate->allFinite();
}

void ImplicitController::Predict(const Eigen::VectorXd& u, double t) {
  refused_ = false;
  if (!has_root_ || options_.predictor == Predictor::kHerders) {
    guess_ = u;
  } else if (options_.predictor == Predictor::kPrevious) {
    guess_ = last_root_;
  } else if (options_.predictor == Predictor::kTangent) {
    guess_ = last_root_;
    if (has_rate_) guess_ += (t - history_.back().t) * rate_;
  } else if (history_.size() < 2) {
    guess_ = last_root_;  // one root: nothing to extrapolate
  } else {
    Extrapolate(t);
    if (ResidualNorm(predicted_) <= ResidualNorm(last_root_)) {
      guess_ = predicted_;
    } else {
      guess_ = last_root_;
      refused_ = true;
    }
  }
  start_ = guess_;
}

SolveReport ImplicitController::LimitedSolve(Eigen::VectorXd& point) {
  SolveReport report;
  switch (options_.step_limit) {
    case StepLimit::kNone:
      report = solver_->Solve(residual_, point);
      break;
    case StepLimit::kReachableBox:
      if (lower_.allFinite() && upper_.allFinite()) {
        solver_->SetBounds(lower_, upper_);
      } else {
        solver_->ClearBounds();  // u not finite: nothing to bound around
      }
      report = solver_->Solve(residual_, point);
      break;
    case StepLimit::kPenalty: {
      penalized_.SetAnchor(point);
      report = solver_->Solve(penalized_, point);
      // The verdict is that of h alone (the comparison's convergence test).
      JudgeOnTheResidualAlone(report, ResidualNorm(point),
                              solver_->common_options().residual_tolerance);
      break;
    }
  }
  return report;
}

SolveReport ImplicitController::NearestRoot(const Eigen::VectorXd& u) {
  // Start 0 is u_k, start 1 the last root, the others u_k + R d_j: every
  // start's solve, the converged root nearest u_k (max over herders) wins;
  // without one, the point of least ||h||. The report sums the work.
  SolveReport total, best;
  bool have_best = false, best_converged = false;
  double best_distance = std::numeric_limits<double>::infinity();
  double best_residual = std::numeric_limits<double>::infinity();
  const int starts = static_cast<int>(offsets_.cols());
  for (int j = 0; j < starts; ++j) {
    if (j == 0) {
      candidate_ = u;
    } else if (j == 1) {
      candidate_ = last_root_;
    } else {
      candidate_ = u + options_.multistart_radius * offsets_.col(j);
    }
    const SolveReport r = LimitedSolve(candidate_);
    total.solve_time_s += r.solve_time_s;
    total.iterations += r.iterations;
    total.residual_evaluations += r.residual_evaluations;
    total.jacobian_evaluations += r.jacobian_evaluations;
    if (IsHardFailure(r.status)) continue;
    const bool converged = r.status == SolveStatus::kConverged;
    const double distance = LargestAgentDistance(candidate_, u);
    const double residual =
        std::isfinite(r.residual_norm) ? r.residual_norm
                                       : std::numeric_limits<double>::infinity();
    const bool better =
        !have_best || (converged && !best_converged) ||
        (converged && best_converged && distance < best_distance) ||
        (!converged && !best_converged && residual < best_residual);
    if (better) {
      have_best = true;
      best_converged = converged;
      best_distance = distance;
      best_residual = residual;
      best = r;
      guess_ = candidate_;
    }
  }
  if (!have_best) {
    guess_ = u;  // every start failed hard: keep the last command
    best.status = SolveStatus::kNumericalFailure;
    best.native_message = "every multi-start solve failed";
  }
  best.solve_time_s = total.solve_time_s;
  best.iterations = total.iterations;
  best.residual_evaluations = total.residual_evaluations;
  best.jacobian_evaluations = total.jacobian_evaluations;
  return best;
}

SolveReport ImplicitController::Compute(const Eigen::VectorXd& x,
                                        const Eigen::VectorXd& u, double t,
                                        Eigen::Ref<Eigen::VectorXd> velocity) {
  problem_->SetSample(x, t);
  if (!has_root_) last_root_ = u;
  if (options_.step_limit == StepLimit::kReachableBox) {
    const double reach =
        options_.step_limit_factor * options_.v_max * sample_time_;
    lower_ = u.array() - reach;
    upper_ = u.array() + reach;
  }
  SolveReport report;
  if (options_.predictor == Predictor::kNearest) {
    refused_ = false;
    start_ = u;
    report = NearestRoot(u);
  } else {
    Predict(u, t);
    report = LimitedSolve(guess_);
  }
  if (!IsHardFailure(report.status)) {
    last_root_ = guess_;
    has_root_ = true;
    if (options_.predictor == Predictor::kLinear ||
        options_.predictor == Predictor::kQuadratic ||
        options_.predictor == Predictor::kTangent) {
      // A sample at the time of the last accepted root replaces it (the
      // extrapolation needs distinct times).
      if (!history_.empty() && !(history_.back().t < t)) history_.pop_back();
      history_.push_back({t, last_root_});
      if (history_.size() > 3) history_.pop_front();
    }
    if (options_.predictor == Predictor::kTangent) {
      has_rate_ = TangentRate(last_root_, &rate_);
    }
  }
  velocity = (last_root_ - u) / sample_time_;
  return report;
}

}  // namespace herdbench
