// The "nlopt-slsqp" QP backend: NLopt's SLSQP on the QP as a smooth
// nonlinear program (built when HERDBENCH_WITH_NLOPT=ON).
#include <nlopt.h>

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <herdbench/solvers/qp/qp_backend_factories.h>

namespace herdbench {

namespace {

class NloptSlsqpQpSolver final : public DenseQpSolver {
 public:
  NloptSlsqpQpSolver() = default;
  ~NloptSlsqpQpSolver() override {
    if (opt_ != nullptr) nlopt_destroy(opt_);
  }
  NloptSlsqpQpSolver(const NloptSlsqpQpSolver&) = delete;
  NloptSlsqpQpSolver& operator=(const NloptSlsqpQpSolver&) = delete;

  std::string_view name() const override { return "nlopt-slsqp"; }

  void Solve(const DenseQp& qp, QpSolution* solution) noexcept override {
    QpSolution& out = *solution;
    const int n = qp.num_variables();
    const int m = qp.num_constraints();
    out.iterations = 0;
    out.active_constraints = 0;
    out.lambda.resize(0);
    out.x.resize(n);
    if (!qp.IsWellFormed()) {
      Fail(&out);
      return;
    }
    if (!Prepare(n, m)) {
      Fail(&out);
      return;
    }
    // Solve in y = L^T x (H = L L^T): the objective becomes 1/2 |y|^2 + c^T y
    // with c = L^{-1} g, whose Hessian is the identity SLSQP's quasi-Newton
    // model starts from, so its first subproblem is the QP itself.
    llt_.compute(qp.H);
    if (llt_.info() != Eigen::Success) {
      Fail(&out);
      return;
    }
    w_.setIdentity(n, n);
    llt_.matrixU().solveInPlace(w_);  // W = L^{-T}
    c_.noalias() = w_.transpose() * qp.g;
    aw_.noalias() = qp.A * w_;
    qp_ = &qp;
    evaluations_ = 0;
    if (nlopt_set_min_objective(opt_, &Objective, this) != NLOPT_SUCCESS ||
        nlopt_remove_inequality_constraints(opt_) != NLOPT_SUCCESS ||
        (m > 0 && nlopt_add_inequality_mconstraint(
                      opt_, static_cast<unsigned>(m), &Constraints, this,
                      constraint_tol_.data()) != NLOPT_SUCCESS)) {
      Fail(&out);
      return;
    }
    // Start at the unconstrained minimum y = -c.
    y_ = -c_;
    double f = 0.0;
    const nlopt_result result = nlopt_optimize(opt_, y_.data(), &f);
    x_.noalias() = w_ * y_;
    out.iterations = evaluations_;
    out.x = x_;
    if (result == NLOPT_MAXEVAL_REACHED) {
      out.status = QpStatus::kIterationLimit;
    } else if ((result < 0 && result != NLOPT_ROUNDOFF_LIMITED) ||
               !x_.allFinite()) {
      out.status = QpStatus::kNumericalFailure;
      return;
    } else {
      out.status = QpStatus::kOptimal;
    }
    // SLSQP stops within its tolerances of the boundary; a point that
    // still violates a row by more than the feasibility tolerance is not
    // accepted as optimal.
    if (m > 0) {
      const double worst = ((qp.A * x_) - qp.b).maxCoeff();
      if (worst > 1e-8 * (1.0 + qp.b.cwiseAbs().maxCoeff())) {
        out.status = out.status == QpStatus::kOptimal ? QpStatus::kInfeasible
                                                      : out.status;
      }
    }
    out.active_constraints = CountActiveRows(qp, out.x);
  }

 private:
  static void Fail(QpSolution* out) {
    out->status = QpStatus::kNumericalFailure;
    out->x.setConstant(std::numeric_limits<double>::quiet_NaN());
  }

  bool Prepare(int n, int m) {
    if (opt_ != nullptr && n == n_) {
      if (m != m_) {
        constraint_tol_.setZero(m);
        m_ = m;
      }
      return true;
    }
    if (opt_ != nullptr) nlopt_destroy(opt_);
    opt_ = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n));
    if (opt_ == nullptr) return false;
    n_ = n;
    m_ = m;
    constraint_tol_.setZero(m);
    return nlopt_set_xtol_rel(opt_, 1e-13) == NLOPT_SUCCESS &&
           nlopt_set_maxeval(opt_, 1000) == NLOPT_SUCCESS;
  }

  static double Objective(unsigned n, const double* x, double* grad,
                          void* data) {
    auto* self = static_cast<NloptSlsqpQpSolver*>(data);
    ++self->evaluations_;
    Eigen::Map<const Eigen::VectorXd> y(x, n);
    if (grad != nullptr) Eigen::Map<Eigen::VectorXd>(grad, n) = y + self->c_;
    return 0.5 * y.squaredNorm() + self->c_.dot(y);
  }

  static void Constraints(unsigned m, double* result, unsigned n,
                          const double* x, double* grad, void* data) {
    auto* self = static_cast<NloptSlsqpQpSolver*>(data);
    Eigen::Map<const Eigen::VectorXd> y(x, n);
    Eigen::Map<Eigen::VectorXd>(result, m).noalias() =
        self->aw_ * y - self->qp_->b;
    if (grad != nullptr) {
      // NLopt wants the m x n Jacobian row-major.
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic,
                               Eigen::RowMajor>>(grad, m, n) = self->aw_;
    }
  }

  nlopt_opt opt_ = nullptr;
  int n_ = -1;
  int m_ = -1;
  const DenseQp* qp_ = nullptr;
  Eigen::MatrixXd w_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> aw_;
  Eigen::VectorXd constraint_tol_, x_, y_, c_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  int evaluations_ = 0;
};

}  // namespace

std::unique_ptr<DenseQpSolver> MakeNloptSlsqpQpSolver() {
  return std::make_unique<NloptSlsqpQpSolver>();
}

}  // namespace herdbench
