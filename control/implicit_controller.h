#pragma once

#include <deque>
#include <memory>

#include <Eigen/QR>

#include <herdbench/control/controller.h>
#include <herdbench/control/controller_choices.h>
#include <herdbench/control/herding_residual.h>
#include <herdbench/models/herding_problem.h>
#include <herdbench/solvers/penalized_residual.h>
#include <herdbench/solvers/root_solver.h>

namespace herdbench {

/// How an ImplicitController predicts and limits each solve.
struct ImplicitControllerOptions {
  double sample_time = 0.01;  ///< T (s), > 0
  Predictor predictor = Predictor::kHerders;
  StepLimit step_limit = StepLimit::kNone;
  /// kappa of reachable-box (> 0): the box half width is kappa v_max T.
  double step_limit_factor = 1.0;
  /// mu of penalty (> 0), in (1/s)^2: h is in m/s, u in m.
  double penalty_weight = 1e-2;
  /// The herders' speed limit (m/s); > 0 for reachable-box.
  double v_max = 0.0;
  /// nearest: solves per sample (>= 2) and the radius R (m, > 0) of the
  /// disc around each herder the extra starts are drawn from.
  int multistart_starts = 64;
  double multistart_radius = 3.0;
};

/// Whether a backend with `capabilities` can run `limit`: reachable-box
/// needs bounds, penalty a least-squares backend (tall systems).
bool TakesStepLimit(CapabilitySet capabilities, StepLimit limit);

/// The implicit design: at every sample solve h(x_k, u, t_k) = 0 for u with
/// any RootSolver, started from a prediction of the root, and command
/// v_k = (u_root - u_k) / T.
///
/// Predictors (where each solve starts; docs/mathematics.md "Predictors"):
///   herders    u_k (the reference protocol);
///   previous   the last accepted root;
///   linear,    Lagrange extrapolation to t_k of the last 2 (3) accepted
///   quadratic  roots at their sample times, with fewer accepted roots the
///              highest order they allow; accepted only when
///              ||h(x_k, u_pred, t_k)|| <= ||h(x_k, u_prev, t_k)|| (u_prev
///              the last accepted root), else the solve starts at u_prev;
///   tangent    u_prev + T u_dot, u_dot = -J_u^+ (J_x f + dh/dt) at the
///              previous sample (x, u_prev, t) (J_u^+ the least-norm
///              pseudo-inverse): the root path's derivative from the
///              implicit function theorem, i.e. the explicit design's
///              direction without its K_h h term;
///   nearest    a slow reference, not a predictor: every sample solves from
///              u_k, the last root and multistart_starts - 2 fixed points
///              u_k + R d_j (d_j per herder in the unit disc) and keeps the
///              converged root nearest u_k (max over herders), else the
///              point of least ||h||; the report sums the solves' time,
///              iterations and evaluations. It answers whether a reachable
///              root existed where the others lost the herd.
/// Before any root is accepted every predictor starts at u_k. The
/// prediction's evaluations are outside the solve's time (tau).
///
/// Step limits (docs/mathematics.md "Reachable steps"):
///   none           the solve may return any root;
///   reachable-box  the solver is given the bounds u_k +- kappa v_max T per
///                  coordinate (RootSolver::SetBounds; the solver needs
///                  capabilities().Has(Capability::kBounds)), the start is projected into it;
///   penalty        the solver minimises ||[h; sqrt(mu) (u - u_pred)]||^2
///                  (PenalizedResidual, u_pred the prediction; the solver is
///                  set up for m + n equations and needs tall_systems). The
///                  report's residual_norm and status are then those of h
///                  alone: converged only when ||h|| <= residual_tolerance,
///                  so a sample that ends on the penalty's compromise is
///                  an unconverged one.
///
/// Failure behaviour: when the solve fails hard (IsHardFailure: numerical
/// failure, evaluation failure, not run, or an iterate the library flagged as
/// diverging or infeasible) the controller holds its last
/// command — it keeps steering towards the last root it accepted — and the
/// report's status says so. A solve that merely stopped early
/// (max_iterations, stalled, time_limit) returns its best finite iterate,
/// which is applied, exactly as the paper's LM with k_max does.
class ImplicitController final : public Controller {
 public:
  /// `solver` must be set up for this problem's sizes; `sample_time` is T
  /// (> 0), which this controller owns for the run (Controller). Throws
  /// std::invalid_argument otherwise.
  ImplicitController(std::unique_ptr<HerdingProblem> problem,
                     std::unique_ptr<RootSolver> solver, double sample_time,
                     Predictor predictor = Predictor::kHerders);
  /// The same with step limits: `solver` set up for m + n equations under
  /// penalty, with bounds under reachable-box; options as documented on
  /// ImplicitControllerOptions. Throws std::invalid_argument otherwise.
  ImplicitController(std::unique_ptr<HerdingProblem> problem,
                     std::unique_ptr<RootSolver> solver,
                     const ImplicitControllerOptions& options);

  ControllerDesign design() const override {
    return ControllerDesign::kImplicit;
  }
  double sample_time() const override { return sample_time_; }
  Predictor predictor() const { return options_.predictor; }
  StepLimit step_limit() const { return options_.step_limit; }
  SolveReport Compute(const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                      double t, Eigen::Ref<Eigen::VectorXd> velocity) override;

  const RootSolver& solver() const { return *solver_; }
  HerdingProblem& problem() { return *problem_; }
  /// The root accepted at the last sample (u_root).
  const Eigen::VectorXd& last_root() const { return last_root_; }
  /// Where the last solve started (the prediction, or u_k).
  const Eigen::VectorXd& last_start() const { return start_; }
  /// The last sample's prediction was refused by the acceptance test
  /// (linear, quadratic) and the solve started at the previous root.
  bool last_prediction_refused() const { return refused_; }

 private:
  struct AcceptedRoot {
    double t;
    Eigen::VectorXd u;
  };
  /// The start of the solve at (x_k, t_k) set in the problem; u = u_k.
  void Predict(const Eigen::VectorXd& u, double t);
  /// Lagrange extrapolation of the accepted roots to t, into predicted_.
  void Extrapolate(double t);
  /// One solve from `point` (in/out) under the step limit (the box lower_,
  /// upper_ set by Compute).
  SolveReport LimitedSolve(Eigen::VectorXd& point);
  /// The nearest predictor's multi-start; the chosen point into guess_.
  SolveReport NearestRoot(const Eigen::VectorXd& u);
  /// ||h(x_k, v, t_k)||, infinity when not finite.
  double ResidualNorm(const Eigen::VectorXd& v);
  /// u_dot at the current sample and root (tangent); false when singular
  /// or not finite.
  bool TangentRate(const Eigen::VectorXd& root, Eigen::VectorXd* rate);

  std::unique_ptr<HerdingProblem> problem_;
  std::unique_ptr<RootSolver> solver_;
  HerdingResidual residual_;
  ImplicitControllerOptions options_;
  double sample_time_;
  PenalizedResidual penalized_;  // used under step_limit penalty only
  bool has_root_ = false;
  bool refused_ = false;
  bool has_rate_ = false;
  Eigen::VectorXd guess_, start_, last_root_, rate_;
  std::deque<AcceptedRoot> history_;  // newest last, at most 3
  // Per-sample work space, sized once (no allocation per sample but the
  // decomposition's own).
  Eigen::VectorXd h_work_, f_work_, rhs_work_, predicted_, lower_, upper_,
      candidate_;
  Eigen::MatrixXd offsets_;  // nearest: n x starts, column j = d_j
  Eigen::MatrixXd ju_work_, jx_work_;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod_;
};

}  // namespace herdbench
