#pragma once

#include <memory>
#include <string_view>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <herdbench/control/controller.h>
#include <herdbench/control/controller_choices.h>
#include <herdbench/models/herding_problem.h>

namespace herdbench {

struct ExplicitControllerOptions {
  double k_h = 50.0;        ///< K_h (times I)
  double mu = 1e-3;         ///< damping of the right pseudo-inverse, >= 0
  ExplicitIntegrator integrator = ExplicitIntegrator::kEuler;
  /// T (s), > 0; the controller owns it for the run (Controller).
  double sample_time = 0.01;
  double v_max = 0.4;       ///< saturation used in the controller's model
  double abs_tol = 1e-8;    ///< adaptive integrator
  double rel_tol = 1e-6;
  /// Steps (accepted or rejected) the adaptive integrator may take per
  /// sample; beyond, the sample ends with status max_iterations.
  int max_adaptive_steps = 10000;
};

/// The explicit design (docs/mathematics.md §5, with the paper's formula
/// corrected):
///   du/dt = J_u^T (J_u J_u^T + mu I)^{-1} (-K_h h - J_x f - dh/dt|_(x,u))
/// The last term is the reference's feed-forward, -d2x*/dt2 - K_f dx*/dt;
/// it is zero for static references (Table I), and makes dh/dt = -K_h h hold
/// exactly for moving ones. With mu = 0 and J_u of full row rank, J_u du/dt
/// equals the bracket exactly.
///
/// euler returns du/dt itself. rk4 and adaptive integrate the controller's
/// model of the closed loop, dx/dt = sat(f(x, u)), du/dt = sat(action law),
/// from (x_k, u_k) over one sample and return (u(t+T) - u_k) / T.
///
/// State sizes 2m of 4, 6, 8, 10 or 12 (2-6 evaders; the paper's 10) use the
/// compile-time-sized kernels of solvers/small_dense_kernels.h for J_x f,
/// J_u J_u^T, its Cholesky factorisation, the solve and J_u^T w; other sizes
/// Eigen's dynamic ones. Both give the same law up to rounding.
///
/// Report: iterations = evaluations of the action law; residual_norm =
/// ||h(x_k, u_k, t_k)||_2, the residual the dynamics drive to zero;
/// solve_time_s = wall time of the update; status converged unless the law
/// could not be evaluated (non-finite, singular) — then the controller holds
/// its last command (zero before the first) and reports kNumericalFailure.
class ExplicitController final : public Controller {
 public:
  /// Throws std::invalid_argument on invalid options.
  ExplicitController(std::unique_ptr<HerdingProblem> problem,
                     const ExplicitControllerOptions& options);

  ControllerDesign design() const override {
    return ControllerDesign::kExplicit;
  }
  double sample_time() const override { return options_.sample_time; }
  SolveReport Compute(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                      double t, Eigen::Ref<Eigen::VectorXd> velocity) override;

  /// du/dt and the model's dx/dt = f(x, u) at (x, u, t); ||h|| into
  /// residual_norm when non-null. Returns false when not finite or singular.
  bool ActionRate(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                  double t, Eigen::VectorXd& udot, Eigen::VectorXd& xdot,
                  double* residual_norm = nullptr);

  HerdingProblem& problem() { return *problem_; }
  const ExplicitControllerOptions& options() const { return options_; }

 private:
  bool IntegrateRk4(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                    double t, Eigen::Ref<Eigen::VectorXd> velocity,
                    int* evaluations);
  /// False when the rate is not finite; *budget_spent when it took more
  /// than ExplicitControllerOptions::max_adaptive_steps steps.
  bool IntegrateAdaptive(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                         double t, Eigen::Ref<Eigen::VectorXd> velocity,
                         int* evaluations, bool* budget_spent);
  /// The model's saturated closed-loop rate of z = [x; u].
  bool ModelRate(const Eigen::VectorXd& z, double t, Eigen::VectorXd& dz);

  std::unique_ptr<HerdingProblem> problem_;
  ExplicitControllerOptions options_;
  Eigen::VectorXd h_, f_, rhs_, w_;
  Eigen::MatrixXd J_u_, J_x_, gram_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd xs_, us_, udot_, xdot_;  // ModelRate scratch
  Eigen::VectorXd z_, k1_, k2_, k3_, k4_, zt_;
  Eigen::VectorXd last_velocity_;
};

}  // namespace herdbench
