// The "dlib" QP backend: dlib's box-constrained QP solver
// (solve_qp_box_constrained, SMO with Nesterov steps) on the dual problem
// (built when HERDBENCH_WITH_DLIB=ON). With Hinv = H^{-1}, the dual of
//   min 1/2 x^T H x + g^T x  s.t.  A x <= b
// is  min_{lambda >= 0} 1/2 lambda^T (A Hinv A^T) lambda
//                        + (A Hinv g + b)^T lambda
// and x = -Hinv (g + A^T lambda).
#include <dlib/matrix.h>
#include <dlib/optimization/optimization_solve_qp_using_smo.h>

#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <herdbench/solvers/qp/qp_backend_factories.h>

namespace herdbench {

namespace {

class DlibQpSolver final : public DenseQpSolver {
 public:
  std::string_view name() const override { return "dlib"; }

  void Solve(const DenseQp& qp, QpSolution* solution) noexcept override {
    QpSolution& out = *solution;
    const int n = qp.num_variables();
    const int m = qp.num_constraints();
    out.iterations = 0;
    out.active_constraints = 0;
    out.x.resize(n);
    out.lambda.setZero(m);
    if (!qp.IsWellFormed()) {
      Fail(&out);
      return;
    }
    llt_.compute(qp.H);
    if (llt_.info() != Eigen::Success) {
      Fail(&out);
      return;
    }
    if (m == 0) {
      out.x = -qp.g;
      llt_.solveInPlace(out.x);
      out.status = QpStatus::kOptimal;
      return;
    }
    try {
      hinv_at_ = qp.A.transpose();
      llt_.solveInPlace(hinv_at_);  // H^{-1} A^T, n x m
      hinv_g_ = qp.g;
      llt_.solveInPlace(hinv_g_);
      q_eigen_.noalias() = qp.A * hinv_at_;
      c_eigen_.noalias() = qp.A * hinv_g_;
      c_eigen_ += qp.b;
      q_.set_size(m, m);
      c_.set_size(m);
      alpha_.set_size(m);
      lower_.set_size(m);
      upper_.set_size(m);
      for (int i = 0; i < m; ++i) {
        for (int j = 0; j < m; ++j) q_(i, j) = q_eigen_(i, j);
        c_(i) = c_eigen_(i);
        alpha_(i) = 0.0;
        lower_(i) = 0.0;
        upper_(i) = 1e100;
      }
      // The dual is degenerate whenever m > n (Q = A H^{-1} A^T singular),
      // where this first-order method can need ~1e6 iterations to reach
      // 1e-6 in x (docs/robotarium.md); eps 1e-15 is what every fixture
      // case needs.
      const unsigned long max_iter = 2000000;
      const unsigned long iterations = dlib::solve_qp_box_constrained(
          q_, c_, alpha_, lower_, upper_, 1e-15, max_iter);
      out.iterations = static_cast<int>(iterations);
      for (int i = 0; i < m; ++i) out.lambda(i) = alpha_(i);
      out.x = -(hinv_g_ + hinv_at_ * out.lambda);
      if (!out.x.allFinite()) {
        Fail(&out);
        return;
      }
      out.status = iterations > max_iter ? QpStatus::kIterationLimit
                                         : QpStatus::kOptimal;
      // An unbounded dual (infeasible primal) shows as a violated row.
      const double worst = (qp.A * out.x - qp.b).maxCoeff();
      if (worst > 1e-8 * (1.0 + qp.b.cwiseAbs().maxCoeff())) {
        out.status = QpStatus::kInfeasible;
      }
      for (int i = 0; i < m; ++i) {
        if (out.lambda(i) > 0.0) ++out.active_constraints;
      }
    } catch (...) {
      Fail(&out);
    }
  }

 private:
  static void Fail(QpSolution* out) {
    out->status = QpStatus::kNumericalFailure;
    out->x.setConstant(std::numeric_limits<double>::quiet_NaN());
  }

  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd hinv_at_, q_eigen_;
  Eigen::VectorXd hinv_g_, c_eigen_;
  dlib::matrix<double> q_;
  dlib::matrix<double, 0, 1> c_, alpha_, lower_, upper_;
};

}  // namespace

std::unique_ptr<DenseQpSolver> MakeDlibQpSolver() {
  return std::make_unique<DlibQpSolver>();
}

}  // namespace herdbench
