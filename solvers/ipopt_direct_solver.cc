// direct/ipopt: Ipopt 3.11 + MUMPS called directly through a TNLP,
// configured as solvers/ipopt_root_solver.cc under the warm-start profile
// with its default backend options: the same formulation (square: min 0
// s.t. h = 0; wide: min 1/2 ||u - u_k||^2 s.t. h = 0; bounds u_k +- 1), the
// same options (print_level 0, sb, no options file, nlp_scaling_method
// none, tol = constr_viol_tol = acceptable_constr_viol_tol =
// residual_tolerance / sqrt(m), max_iter = max_iterations, exact Hessian,
// mumps_mem_percent 100), the same exact Hessian (forward differences of
// the analytic J^T lambda, step 1e-7 max(1, |u_j|)), the same
// intermediate_callback that ends the solve once the unscaled constraint
// violation ||h||_2 <= residual_tolerance in regular mode (the residual
// test, which Ipopt lacks), OptimizeTNLP once and ReOptimizeTNLP after a
// solve that left Ipopt consistent. Iterations = Ipopt's iteration count.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <IpIpoptApplication.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "solvers/ipopt_root_solver.h"
#include "solvers/warm_start_settings.h"

namespace herdbench {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kFdStep = 1e-7;  // the backend's default fd_step
// No bounds (as the backend under both profiles): Ipopt's infinity.
constexpr double kNoBound = 2e19;  // |bound| >= 1e19 means none

/// h(u) = 0 as a TNLP (dense Jacobian, dense lower-triangle Hessian).
class HerdingTnlp final : public Ipopt::TNLP {
 public:
  HerdingTnlp(const DirectResidual& residual, double residual_tolerance)
      : residual_(residual),
        residual_tolerance_(residual_tolerance),
        m_(residual.num_equations),
        n_(residual.num_unknowns),
        start_(n_),
        x_out_(n_),
        J0_(m_, n_),
        Jp_(m_, n_),
        xp_(n_),
        g0_(n_),
        H_(n_, n_) {}

  /// Prepares one solve from the warm start u (also the anchor u_k).
  void Begin(const Eigen::Ref<Eigen::VectorXd>& u) { start_ = x_out_ = u; }
  const Eigen::VectorXd& solution() const { return x_out_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = n_;
    m = m_;
    nnz_jac_g = m_ * n_;
    nnz_h_lag = n_ * (n_ + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l,
                       Number* g_u) override {
    for (int j = 0; j < n_; ++j) {
      x_l[j] = -kNoBound;
      x_u[j] = kNoBound;
    }
    std::fill(g_l, g_l + m_, 0.0);
    std::fill(g_u, g_u + m_, 0.0);
    return true;
  }

  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number*,
                          Number*, Index, bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;  // never requested
    if (init_x) Eigen::Map<Eigen::VectorXd>(x, n_) = start_;
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = wide() ? 0.5 * (Map(x) - start_).squaredNorm() : 0.0;
    return true;
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    Eigen::Map<Eigen::VectorXd> g(grad, n_);
    if (wide()) {
      g = Map(x) - start_;
    } else {
      g.setZero();
    }
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    return residual_(x, g, nullptr);
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow,
                  Index* jCol, Number* values) override {
    if (values == nullptr) {  // column-major, like the residual's J
      for (int k = 0; k < m_ * n_; ++k) {
        iRow[k] = k % m_;
        jCol[k] = k / m_;
      }
      return true;
    }
    return residual_(x, nullptr, values);
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index,
              const Number* lambda, bool, Index, Index* iRow, Index* jCol,
              Number* values) override {
    if (values == nullptr) {  // lower triangle, row by row
      int k = 0;
      for (int i = 0; i < n_; ++i) {
        for (int j = 0; j <= i; ++j, ++k) {
          iRow[k] = i;
          jCol[k] = j;
        }
      }
      return true;
    }
    if (!ConstraintHessian(x, lambda)) return false;
    if (wide()) H_.diagonal().array() += obj_factor;
    int k = 0;
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j <= i; ++j) values[k++] = 0.5 * (H_(i, j) + H_(j, i));
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x,
                         const Number*, const Number*, Index, const Number*,
                         const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    if (x != nullptr) x_out_ = Map(x);
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index, Number, Number,
                             Number, Number, Number, Number, Number, Number,
                             Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities* cq) override {
    // The residual test at the current iterate, before Ipopt's own tests;
    // not in the restoration phase (another problem).
    return !(mode == Ipopt::RegularMode && cq != nullptr &&
             cq->unscaled_curr_nlp_constraint_violation(Ipopt::NORM_2) <=
                 residual_tolerance_);
  }

 private:
  bool wide() const { return m_ < n_; }
  Eigen::Map<const Eigen::VectorXd> Map(const Number* x) const {
    return Eigen::Map<const Eigen::VectorXd>(x, n_);
  }

  /// H_ = sum_i lambda_i nabla^2 h_i(x) by forward differences of J^T lambda
  /// (zero without an evaluation when lambda = 0).
  bool ConstraintHessian(const Number* x, const Number* lambda) {
    H_.setZero();
    const Eigen::Map<const Eigen::VectorXd> lam(lambda, m_);
    if (lam.cwiseAbs().maxCoeff() == 0.0) return true;
    if (!residual_(x, nullptr, J0_.data())) return false;
    g0_.noalias() = J0_.transpose() * lam;
    xp_ = Map(x);
    for (int j = 0; j < n_; ++j) {
      const double saved = xp_[j];
      xp_[j] = saved + kFdStep * std::max(1.0, std::abs(saved));
      const double step = xp_[j] - saved;
      if (!residual_(xp_.data(), nullptr, Jp_.data())) return false;
      H_.col(j).noalias() = Jp_.transpose() * lam;
      H_.col(j) = (H_.col(j) - g0_) / step;
      xp_[j] = saved;
    }
    return true;
  }

  const DirectResidual& residual_;
  const double residual_tolerance_;
  const int m_, n_;
  Eigen::VectorXd start_, x_out_;
  Eigen::MatrixXd J0_, Jp_;
  Eigen::VectorXd xp_, g0_;
  Eigen::MatrixXd H_;
};

class DirectIpopt final : public DirectSolver {
 public:
  DirectIpopt(const DirectResidual& residual, const CommonOptions& common)
      : DirectSolver(residual),
        app_(IpoptApplicationFactory()),
        tnlp_(new HerdingTnlp(residual_, common.residual_tolerance)),
        tnlp_owner_(tnlp_) {
    Ipopt::OptionsList& o = *app_->Options();
    const double viol =
        common.residual_tolerance / std::sqrt(double(residual.num_equations));
    bool ok =
        o.SetIntegerValue("print_level", 0) && o.SetStringValue("sb", "yes");
    ok = ok && app_->Initialize("") == Ipopt::Solve_Succeeded;
    ok = ok && o.SetStringValue("nlp_scaling_method", "none") &&
         o.SetNumericValue("tol", viol) &&
         o.SetNumericValue("constr_viol_tol", viol) &&
         o.SetNumericValue("acceptable_constr_viol_tol", viol) &&
         o.SetIntegerValue("max_iter", common.max_iterations) &&
         o.SetStringValue("hessian_approximation", "exact") &&
         o.SetIntegerValue("mumps_mem_percent",
                           IpoptWarmStart::kMumpsMemPercent);
    if (!ok) throw std::runtime_error("ipopt: setup failed");
  }

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    tnlp_->Begin(u);
    const Ipopt::ApplicationReturnStatus status =
        reoptimize_ ? app_->ReOptimizeTNLP(tnlp_owner_)
                    : app_->OptimizeTNLP(tnlp_owner_);
    reoptimize_ = status >= Ipopt::Maximum_CpuTime_Exceeded;
    // Ipopt flagged its point (no bounds: it can lie anywhere): the start
    // is kept, as the backend's harness does.
    const bool flagged = status == Ipopt::Infeasible_Problem_Detected ||
                         status == Ipopt::Restoration_Failed ||
                         status == Ipopt::Diverging_Iterates;
    if (!flagged) u = tnlp_->solution();
    const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app_->Statistics();
    report.iterations = IsValid(stats) ? stats->IterationCount() : 0;
  }

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  HerdingTnlp* tnlp_;                        // owned by tnlp_owner_
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp_owner_;  // the argument Ipopt takes
  bool reoptimize_ = false;  // the previous solve left Ipopt reusable
};

}  // namespace

std::unique_ptr<DirectSolver> MakeDirectIpopt(const DirectResidual& residual,
                                              const CommonOptions& common) {
  RequireMirroredOptions(common, "ipopt");
  return std::make_unique<DirectIpopt>(residual, common);
}

// The descriptor is defined here rather than in ipopt_root_solver.cc (the
// backend's class), which holds the TNLP: both are built with Ipopt.
const BackendDescriptor& IpoptBackendDescriptor() {
  static const BackendDescriptor d = WithLibrary<IpoptRootSolver>(
      kIpoptIdentity, [] { return IpoptRootSolver().library_version(); },
      &MakeDirectIpopt);
  return d;
}

}  // namespace herdbench
