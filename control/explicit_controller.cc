#include <herdbench/control/explicit_controller.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <boost/numeric/odeint.hpp>

#include <herdbench/models/saturation.h>
#include <herdbench/solvers/small_dense_kernels.h>

namespace herdbench {

ExplicitController::ExplicitController(std::unique_ptr<HerdingProblem> problem,
                                       const ExplicitControllerOptions& options)
    : problem_(std::move(problem)), options_(options) {
  const auto& o = options_;
  if (!(o.k_h > 0) || !std::isfinite(o.k_h)) {
    throw std::invalid_argument("explicit controller: K_h must be > 0");
  }
  if (!(o.mu >= 0) || !std::isfinite(o.mu)) {
    throw std::invalid_argument("explicit controller: mu must be >= 0");
  }
  if (!(o.sample_time > 0) || !(o.v_max > 0) || !(o.abs_tol > 0) ||
      !(o.rel_tol > 0)) {
    throw std::invalid_argument(
        "explicit controller: T, v_max and tolerances must be > 0");
  }
  const int s = problem_->state_size();
  const int a = problem_->action_size();
  h_.resize(s);
  f_.resize(s);
  rhs_.resize(s);
  w_.resize(s);
  J_u_.resize(s, a);
  J_x_.resize(s, s);
  gram_.resize(s, s);
  // Size the factorisation once (an identity factorises trivially); moving
  // a fresh Eigen::LLT in trips -Wmaybe-uninitialized in GCC 12.
  llt_.compute(Eigen::MatrixXd::Identity(s, s));
  xs_.resize(s);
  us_.resize(a);
  last_velocity_ = Eigen::VectorXd::Zero(a);
  udot_.resize(a);
  xdot_.resize(s);
  for (Eigen::VectorXd* v : {&z_, &k1_, &k2_, &k3_, &k4_, &zt_}) {
    v->resize(s + a);
  }
}

bool ExplicitController::ActionRate(const Eigen::VectorXd& x,
                                    const Eigen::VectorXd& u, double t,
                                    Eigen::VectorXd& udot,
                                    Eigen::VectorXd& xdot,
                                    double* residual_norm) {
  problem_->SetSample(x, t);
  if (!problem_->Evaluate(u.data(), h_.data(), J_u_.data(), J_x_.data(),
                          xdot.data())) {
    return false;
  }
  if (residual_norm != nullptr) *residual_norm = h_.norm();
  const int a = problem_->action_size();
  bool factorised = false;
  const bool fixed =
      small_dense::WithFixedSize(static_cast<int>(h_.size()), [&](auto size) {
        constexpr int S = decltype(size)::value;
        // rhs = -K_h h - J_x f - dh/dt, the same operations in the same
        // order per entry as the dynamic path below except J_x f, which
        // is summed column by column.
        const double* dh_dt = problem_->residual_time_derivative().data();
        double* rhs = rhs_.data();
        for (int i = 0; i < S; ++i) rhs[i] = -options_.k_h * h_[i];
        small_dense::SubtractProduct<S>(J_x_.data(), S, xdot.data(), rhs);
        for (int i = 0; i < S; ++i) rhs[i] -= dh_dt[i];
        // (J_u J_u^T + mu I) w = rhs; the columns of J_u are the updates.
        double* g = gram_.data();
        small_dense::SymmetricProductLower<S>(J_u_.data(), a, g);
        small_dense::AddToDiagonal<S>(options_.mu, g);
        if (!small_dense::CholeskyLower<S>(g)) return;
        double* w = w_.data();
        for (int i = 0; i < S; ++i) w[i] = rhs[i];
        small_dense::CholeskySolveInPlace<S>(g, w);
        small_dense::TransposeTimesVector<S>(J_u_.data(), a, w, udot.data());
        factorised = true;
      });
  if (fixed) return factorised && small_dense::AllFinite(udot.data(), a);
  rhs_.noalias() = -options_.k_h * h_;
  rhs_.noalias() -= J_x_ * xdot;
  rhs_ -= problem_->residual_time_derivative();
  gram_.noalias() = J_u_ * J_u_.transpose();
  gram_.diagonal().array() += options_.mu;
  llt_.compute(gram_);
  if (llt_.info() != Eigen::Success) return false;
  w_ = llt_.solve(rhs_);
  udot.noalias() = J_u_.transpose() * w_;
  return udot.allFinite();
}

bool ExplicitController::ModelRate(const Eigen::VectorXd& z, double t,
                                   Eigen::VectorXd& dz) {
  const int s = problem_->state_size();
  const int a = problem_->action_size();
  xs_ = z.head(s);
  us_ = z.tail(a);
  if (!ActionRate(xs_, us_, t, udot_, xdot_)) return false;
  SaturateAgentVelocities(xdot_.data(), problem_->num_evaders(),
                          options_.v_max);
  SaturateAgentVelocities(udot_.data(), problem_->num_herders(),
                          options_.v_max);
  dz.head(s) = xdot_;
  dz.tail(a) = udot_;
  return true;
}

bool ExplicitController::IntegrateRk4(const Eigen::VectorXd& x,
                                      const Eigen::VectorXd& u, double t,
                                      Eigen::Ref<Eigen::VectorXd> velocity,
                                      int* evaluations) {
  const double T = options_.sample_time;
  const int s = problem_->state_size();
  z_.head(s) = x;
  z_.tail(u.size()) = u;
  bool ok = ModelRate(z_, t, k1_);
  zt_ = z_ + 0.5 * T * k1_;
  ok = ok && ModelRate(zt_, t + 0.5 * T, k2_);
  zt_ = z_ + 0.5 * T * k2_;
  ok = ok && ModelRate(zt_, t + 0.5 * T, k3_);
  zt_ = z_ + T * k3_;
  ok = ok && ModelRate(zt_, t + T, k4_);
  *evaluations = 4;
  if (!ok) return false;
  velocity = (k1_.tail(u.size()) + 2.0 * k2_.tail(u.size()) +
              2.0 * k3_.tail(u.size()) + k4_.tail(u.size())) /
             6.0;
  return velocity.allFinite();
}

bool ExplicitController::IntegrateAdaptive(const Eigen::VectorXd& x,
                                           const Eigen::VectorXd& u, double t,
                                           Eigen::Ref<Eigen::VectorXd> velocity,
                                           int* evaluations,
                                           bool* budget_spent) {
  namespace odeint = boost::numeric::odeint;
  using State = std::vector<double>;
  const int s = problem_->state_size();
  const int total = s + static_cast<int>(u.size());
  State state(total);
  for (int k = 0; k < s; ++k) state[k] = x[k];
  for (int k = 0; k < u.size(); ++k) state[s + k] = u[k];
  bool ok = true;
  int count = 0;
  auto system = [&](const State& zin, State& dzout, double time) {
    for (int k = 0; k < total; ++k) z_[k] = zin[k];
    if (ok) ok = ModelRate(z_, time, k1_);
    ++count;
    for (int k = 0; k < total; ++k) dzout[k] = ok ? k1_[k] : 0.0;
  };
  auto stepper = odeint::make_controlled<odeint::runge_kutta_dopri5<State>>(
      options_.abs_tol, options_.rel_tol);
  const double T = options_.sample_time;
  // Steps (accepted or not) are counted and bounded: tolerances that cannot
  // be met would otherwise shrink the step without end.
  const double end = t + T;
  double time = t, dt = T;
  int attempts = 0;
  *budget_spent = false;
  // The same end tests as odeint::integrate_adaptive.
  const double eps = std::numeric_limits<double>::epsilon();
  while (ok && end - time > eps) {
    if (attempts++ >= options_.max_adaptive_steps || !(dt > 0.0)) {
      *budget_spent = true;
      break;
    }
    if (time + dt - end > eps) dt = end - time;
    stepper.try_step(system, state, time, dt);
  }
  *evaluations = count;
  if (!ok || *budget_spent) return false;
  for (int k = 0; k < u.size(); ++k) velocity[k] = (state[s + k] - u[k]) / T;
  return velocity.allFinite();
}

SolveReport ExplicitController::Compute(const Eigen::VectorXd& x,
                                        const Eigen::VectorXd& u, double t,
                                        Eigen::Ref<Eigen::VectorXd> velocity) {
  SolveReport report;
  const auto start = std::chrono::steady_clock::now();
  double eta = 0.0;
  bool ok = ActionRate(x, u, t, udot_, xdot_, &eta);
  int evaluations = 1;
  bool budget_spent = false;
  if (ok) {
    switch (options_.integrator) {
      case ExplicitIntegrator::kEuler:
        velocity = udot_;
        break;
      case ExplicitIntegrator::kRk4:
        ok = IntegrateRk4(x, u, t, velocity, &evaluations);
        break;
      case ExplicitIntegrator::kAdaptive:
        ok = IntegrateAdaptive(x, u, t, velocity, &evaluations, &budget_spent);
        break;
    }
  }
  const auto stop = std::chrono::steady_clock::now();
  report.solve_time_s = std::chrono::duration<double>(stop - start).count();
  report.iterations = evaluations;
  report.residual_evaluations = evaluations;
  report.jacobian_evaluations = evaluations;
  report.residual_norm = eta;
  if (ok) {
    report.status = SolveStatus::kConverged;
    report.native_message = "action dynamics evaluated";
  } else if (budget_spent) {
    velocity = last_velocity_;  // hold the last command
    report.status = SolveStatus::kMaxIterations;
    report.native_message =
        "adaptive integrator: step budget of the sample spent "
        "(tolerances too tight?)";
  } else {
    velocity = last_velocity_;  // hold the last command
    report.status = SolveStatus::kNumericalFailure;
    report.native_message =
        "action law not finite or J_u J_u^T + mu I singular";
  }
  last_velocity_ = velocity;
  report.step_norm = velocity.norm() * options_.sample_time;
  return report;
}

}  // namespace herdbench
