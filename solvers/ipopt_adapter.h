#pragma once

// The one driver of Ipopt for h(u) = 0, used by the `ipopt` backend
// (ipopt_root_solver.cc) and by its direct half (ipopt_direct_solver.cc),
// so the two make the same calls by construction. Internal: include it only
// from those translation units.
//
// The residual reaches it as a callable `bool evaluate(const double* u,
// double* h, double* J)` (h or J null when not wanted; J column-major): the
// backend passes one that also checks finiteness, catches exceptions and
// records failures, the direct half the plain DirectResidual. A false
// answer aborts Ipopt at once: the TNLP throws EvaluationAbort, which Ipopt
// catches (NonIpopt_Exception_Thrown).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <Eigen/Core>
#include <IpIpoptApplication.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <herdbench/solvers/solver_options.h>
#include <herdbench/solvers/warm_start_settings.h>

namespace herdbench::ipopt_detail {

/// Thrown by the TNLP's callbacks to abort Ipopt after a failed evaluation.
struct EvaluationAbort {};

/// The library settings that are not derived from the common options (the
/// backend's options); the initial values are the warm-start profile's with
/// the backend's default options.
struct Settings {
  bool exact_hessian = true;    ///< else hessian_approximation limited-memory
  double fd_step = 1e-7;        ///< forward-difference step of the Hessian
  double box_half_width = 0.0;  ///< bounds u_k +- half width; 0: none
  int mumps_mem_percent = IpoptWarmStart::kMumpsMemPercent;
  std::string nlp_scaling_method = "none";
  /// tol = constr_viol_tol = acceptable_constr_viol_tol = residual_tolerance
  /// / sqrt(m); false: Ipopt's defaults.
  bool residual_tolerances = true;
};

/// IpoptApplication set up for m equations: print_level 0, sb, no options
/// file, max_iter = max_iterations, max_cpu_time = time_limit_s (when > 0),
/// and `settings`. Throws std::invalid_argument when Ipopt rejects an
/// option, std::runtime_error when Initialize fails.
Ipopt::SmartPtr<Ipopt::IpoptApplication> MakeApplication(
    int m, const CommonOptions& common, const Settings& settings);

constexpr Ipopt::Number kInfiniteBound = 2e19;  // |bound| >= 1e19: none

/// h(u) = 0 as an Ipopt TNLP (see ipopt_root_solver.h for the formulation):
/// dense Jacobian, dense lower-triangle Hessian by forward differences of
/// the analytic J^T lambda, and an intermediate_callback that ends the
/// solve once the unscaled constraint violation ||h||_2 <=
/// residual_tolerance in regular mode (the residual test, which Ipopt
/// lacks) or when the time limit has passed. Owned through Ipopt::SmartPtr;
/// the same object serves every solve.
template <typename Evaluate>
class Tnlp final : public Ipopt::TNLP {
 public:
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;

  Tnlp(int m, int n, const Settings& settings, double residual_tolerance)
      : m_(m),
        n_(n),
        wide_(m < n),
        exact_hessian_(settings.exact_hessian),
        fd_step_(settings.fd_step),
        box_half_width_(settings.box_half_width),
        residual_tolerance_(residual_tolerance),
        start_point_(n),
        anchor_(n),
        x_out_(n),
        J0_(m, n),
        Jp_(m, n),
        xp_(n),
        g0_(n),
        H_(n, n) {}

  /// Prepares one solve from the warm start u (also the anchor u_k);
  /// time_limit_s 0: none.
  void Begin(Evaluate& evaluate, const Eigen::Ref<const Eigen::VectorXd>& u,
             double time_limit_s) {
    evaluate_ = &evaluate;
    start_point_ = anchor_ = x_out_ = u;
    timed_out_ = residual_reached_ = false;
    time_limit_s_ = time_limit_s;
    start_ = std::chrono::steady_clock::now();
  }
  void End() { evaluate_ = nullptr; }

  bool timed_out() const { return timed_out_; }
  bool residual_reached() const { return residual_reached_; }
  /// The final iterate from finalize_solution (the warm start if none).
  const Eigen::VectorXd& solution() const { return x_out_; }

  /// The solver's per-solve bounds for the next solve (null: none).
  void SetSolveBounds(const Eigen::VectorXd* lower,
                      const Eigen::VectorXd* upper) {
    solve_lower_ = lower;
    solve_upper_ = upper;
  }
  bool bounded() const {
    return box_half_width_ > 0 || solve_lower_ != nullptr;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = n_;
    m = m_;
    nnz_jac_g = m_ * n_;
    nnz_h_lag = exact_hessian_ ? n_ * (n_ + 1) / 2 : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l,
                       Number* g_u) override {
    for (int j = 0; j < n_; ++j) {
      if (box_half_width_ > 0) {  // asked for: u_k +- half width
        x_l[j] = anchor_[j] - box_half_width_;
        x_u[j] = anchor_[j] + box_half_width_;
      } else {
        x_l[j] = -kInfiniteBound;
        x_u[j] = kInfiniteBound;
      }
      if (solve_lower_ != nullptr) {  // RootSolver::SetBounds
        x_l[j] =
            std::max(x_l[j], std::max((*solve_lower_)[j], -kInfiniteBound));
        x_u[j] = std::min(x_u[j], std::min((*solve_upper_)[j], kInfiniteBound));
      }
    }
    for (int i = 0; i < m_; ++i) g_l[i] = g_u[i] = 0.0;
    return true;
  }

  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number*,
                          Number*, Index, bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;  // never requested: no warm
    if (init_x) Eigen::Map<Eigen::VectorXd>(x, n_) = start_point_;
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = wide_ ? 0.5 * (Map(x) - anchor_).squaredNorm() : 0.0;
    return true;
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    Eigen::Map<Eigen::VectorXd> g(grad, n_);
    if (wide_) {
      g = Map(x) - anchor_;
    } else {
      g.setZero();
    }
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    EvaluateOrAbort(x, g, nullptr);
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow,
                  Index* jCol, Number* values) override {
    if (values == nullptr) {  // structure: dense, column-major like J
      for (int k = 0; k < m_ * n_; ++k) {
        iRow[k] = k % m_;
        jCol[k] = k / m_;
      }
      return true;
    }
    EvaluateOrAbort(x, nullptr, values);
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index,
              const Number* lambda, bool, Index, Index* iRow, Index* jCol,
              Number* values) override {
    if (values == nullptr) {  // structure: lower triangle, row by row
      int k = 0;
      for (int i = 0; i < n_; ++i) {
        for (int j = 0; j <= i; ++j, ++k) {
          iRow[k] = i;
          jCol[k] = j;
        }
      }
      return true;
    }
    ConstraintHessian(x, lambda);
    if (wide_) H_.diagonal().array() += obj_factor;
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
    // The comparison's convergence test on the current iterate, before
    // Ipopt's own tests at the same iterate (the callback runs first). The
    // restoration phase works on another problem: not tested there.
    if (mode == Ipopt::RegularMode && cq != nullptr &&
        cq->unscaled_curr_nlp_constraint_violation(Ipopt::NORM_2) <=
            residual_tolerance_) {
      residual_reached_ = true;
      return false;
    }
    if (time_limit_s_ <= 0) return true;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
            .count();
    timed_out_ = elapsed > time_limit_s_;
    return !timed_out_;
  }

 private:
  Eigen::Map<const Eigen::VectorXd> Map(const Number* x) const {
    return Eigen::Map<const Eigen::VectorXd>(x, n_);
  }

  /// Calls the callable; a false answer aborts Ipopt (EvaluationAbort).
  void EvaluateOrAbort(const Number* x, Number* h, Number* J) {
    if (!(*evaluate_)(x, h, J)) throw EvaluationAbort{};
  }

  /// H_ = sum_i lambda_i nabla^2 h_i(x) by forward differences of J^T lambda
  /// (zero without an evaluation when lambda = 0).
  void ConstraintHessian(const Number* x, const Number* lambda) {
    H_.setZero();
    const Eigen::Map<const Eigen::VectorXd> lam(lambda, m_);
    if (lam.cwiseAbs().maxCoeff() == 0.0) return;
    EvaluateOrAbort(x, nullptr, J0_.data());
    g0_.noalias() = J0_.transpose() * lam;
    xp_ = Map(x);
    for (int j = 0; j < n_; ++j) {
      const double delta = fd_step_ * std::max(1.0, std::abs(xp_[j]));
      const double saved = xp_[j];
      xp_[j] = saved + delta;
      const double actual = xp_[j] - saved;  // exactly representable step
      EvaluateOrAbort(xp_.data(), nullptr, Jp_.data());
      H_.col(j).noalias() = Jp_.transpose() * lam;
      H_.col(j) = (H_.col(j) - g0_) / actual;
      xp_[j] = saved;
    }
  }

  const int m_, n_;
  const bool wide_, exact_hessian_;
  const double fd_step_;
  const double box_half_width_;                   // 0: no bounds
  const Eigen::VectorXd* solve_lower_ = nullptr;  // SetSolveBounds
  const Eigen::VectorXd* solve_upper_ = nullptr;
  const double residual_tolerance_;
  Evaluate* evaluate_ = nullptr;  // valid between Begin and End
  bool residual_reached_ = false, timed_out_ = false;
  double time_limit_s_ = 0.0;
  std::chrono::steady_clock::time_point start_;
  Eigen::VectorXd start_point_, anchor_, x_out_;
  Eigen::MatrixXd J0_, Jp_;
  Eigen::VectorXd xp_, g0_;
  Eigen::MatrixXd H_;
};

/// The application and the TNLP for m equations in n unknowns, and whether
/// the next solve may re-optimize.
template <typename Evaluate>
class Adapter {
 public:
  Adapter(int m, int n, const CommonOptions& common, const Settings& settings)
      : app_(MakeApplication(m, common, settings)),
        tnlp_(new Tnlp<Evaluate>(m, n, settings, common.residual_tolerance)) {}
  Adapter(const Adapter&) = delete;
  Adapter& operator=(const Adapter&) = delete;

  Tnlp<Evaluate>& tnlp() { return *tnlp_; }

  /// One solve from u (time_limit_s 0: none): OptimizeTNLP, or
  /// ReOptimizeTNLP after a solve that left Ipopt consistent with the same
  /// bound structure (which variables have finite bounds). An exception out
  /// of Ipopt is Unrecoverable_Exception.
  Ipopt::ApplicationReturnStatus Solve(
      Evaluate& evaluate, const Eigen::Ref<const Eigen::VectorXd>& u,
      double time_limit_s) {
    Tnlp<Evaluate>& tnlp = *tnlp_;
    tnlp.Begin(evaluate, u, time_limit_s);
    if (tnlp.bounded() != last_bounded_) can_reoptimize_ = false;
    last_bounded_ = tnlp.bounded();
    const Ipopt::SmartPtr<Ipopt::TNLP> as_tnlp = GetRawPtr(tnlp_);
    Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
    try {
      status = can_reoptimize_ ? app_->ReOptimizeTNLP(as_tnlp)
                               : app_->OptimizeTNLP(as_tnlp);
    } catch (...) {
      status = Ipopt::Unrecoverable_Exception;
    }
    tnlp.End();
    can_reoptimize_ = status >= Ipopt::Maximum_CpuTime_Exceeded;
    return status;
  }

  /// Ipopt's iteration count of the last solve.
  int iterations() const {
    const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app_->Statistics();
    return IsValid(stats) ? stats->IterationCount() : 0;
  }

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  Ipopt::SmartPtr<Tnlp<Evaluate>> tnlp_;
  bool can_reoptimize_ = false;  // a previous solve left Ipopt consistent
  bool last_bounded_ = false;    // the last solve had finite bounds
};

}  // namespace herdbench::ipopt_detail
