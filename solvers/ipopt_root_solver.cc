#include "solvers/ipopt_root_solver.h"

#include <IpoptConfig.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include <IpIpoptApplication.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "solvers/warm_start_settings.h"

namespace herdbench {
namespace {

using Ipopt::Index;
using Ipopt::Number;

/// Thrown by the adapter's callbacks to abort Ipopt at once after a failed
/// evaluation; Ipopt catches it (NonIpopt_Exception_Thrown).
struct EvaluationAbort {};

constexpr Number kInfiniteBound = 2e19;  // |bound| >= 1e19 means none

/// h(u) = 0 as an Ipopt TNLP; see ipopt_root_solver.h for the formulation.
/// Owned through Ipopt::SmartPtr; the same object serves every solve.
class RootTnlp final : public Ipopt::TNLP {
 public:
  RootTnlp(int m, int n, bool exact_hessian, double fd_step,
           double box_half_width, double residual_tolerance)
      : m_(m),
        n_(n),
        wide_(m < n),
        exact_hessian_(exact_hessian),
        fd_step_(fd_step),
        box_half_width_(box_half_width),
        residual_tolerance_(residual_tolerance),
        start_point_(n),
        anchor_(n),
        x_out_(n),
        last_good_(n),
        J0_(m, n),
        Jp_(m, n),
        xp_(n),
        g0_(n),
        H_(n, n) {}

  /// Prepares one solve from the warm start u.
  void Begin(ResidualFunction& problem, const Eigen::VectorXd& u,
             double time_limit_s) {
    problem_ = &problem;
    start_point_ = anchor_ = x_out_ = last_good_ = u;
    failed_ = timed_out_ = residual_reached_ = false;
    time_limit_s_ = time_limit_s;
    start_ = std::chrono::steady_clock::now();
  }
  void End() { problem_ = nullptr; }

  bool failed() const { return failed_; }
  bool timed_out() const { return timed_out_; }
  bool residual_reached() const { return residual_reached_; }
  const Eigen::VectorXd& solution() const {
    return failed_ ? last_good_ : x_out_;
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

  /// The solver's per-solve bounds for the next solve (null: none).
  void SetSolveBounds(const Eigen::VectorXd* lower,
                      const Eigen::VectorXd* upper) {
    solve_lower_ = lower;
    solve_upper_ = upper;
  }
  bool bounded() const {
    return box_half_width_ > 0 || solve_lower_ != nullptr;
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
        x_l[j] = std::max(x_l[j], std::max((*solve_lower_)[j], -kInfiniteBound));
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
    Evaluate(x, g, nullptr);
    last_good_ = Map(x);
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
    Evaluate(x, nullptr, values);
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

  /// Calls the problem; on false, a non-finite value or an exception marks
  /// the solve failed and aborts Ipopt by throwing EvaluationAbort.
  void Evaluate(const Number* x, Number* h, Number* J) {
    bool ok = false;
    if (!failed_ && problem_ != nullptr) {
      try {
        ok = problem_->Evaluate(x, h, J) &&
             (h == nullptr ||
              Eigen::Map<const Eigen::VectorXd>(h, m_).allFinite()) &&
             (J == nullptr ||
              Eigen::Map<const Eigen::MatrixXd>(J, m_, n_).allFinite());
      } catch (...) {
        ok = false;
      }
    }
    if (!ok) {
      failed_ = true;
      throw EvaluationAbort{};
    }
  }

  /// H_ = sum_i lambda_i nabla^2 h_i(x) by forward differences of J^T lambda.
  void ConstraintHessian(const Number* x, const Number* lambda) {
    H_.setZero();
    const Eigen::Map<const Eigen::VectorXd> lam(lambda, m_);
    if (lam.cwiseAbs().maxCoeff() == 0.0) return;
    Evaluate(x, nullptr, J0_.data());
    g0_.noalias() = J0_.transpose() * lam;
    xp_ = Map(x);
    for (int j = 0; j < n_; ++j) {
      const double delta = fd_step_ * std::max(1.0, std::abs(xp_[j]));
      const double saved = xp_[j];
      xp_[j] = saved + delta;
      const double actual = xp_[j] - saved;  // exactly representable step
      Evaluate(xp_.data(), nullptr, Jp_.data());
      H_.col(j).noalias() = Jp_.transpose() * lam;
      H_.col(j) = (H_.col(j) - g0_) / actual;
      xp_[j] = saved;
    }
  }

  const int m_, n_;
  const bool wide_, exact_hessian_;
  const double fd_step_;
  const double box_half_width_;  // 0: no bounds
  const Eigen::VectorXd* solve_lower_ = nullptr;  // SetSolveBounds
  const Eigen::VectorXd* solve_upper_ = nullptr;
  const double residual_tolerance_;
  bool residual_reached_ = false;
  ResidualFunction* problem_ = nullptr;
  bool failed_ = false, timed_out_ = false;
  double time_limit_s_ = 0.0;
  std::chrono::steady_clock::time_point start_;
  Eigen::VectorXd start_point_, anchor_, x_out_, last_good_;
  Eigen::MatrixXd J0_, Jp_;
  Eigen::VectorXd xp_, g0_;
  Eigen::MatrixXd H_;
};

struct Verdict {
  SolveStatus status;
  const char* message;
};

Verdict MapStatus(Ipopt::ApplicationReturnStatus status) {
  using S = SolveStatus;
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return {S::kConverged, "Solve_Succeeded"};
    case Ipopt::Solved_To_Acceptable_Level:
      return {S::kConverged, "Solved_To_Acceptable_Level"};
    case Ipopt::Feasible_Point_Found:
      return {S::kConverged, "Feasible_Point_Found"};
    case Ipopt::Infeasible_Problem_Detected:
      return {S::kDiverged, "Infeasible_Problem_Detected"};
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return {S::kStalled, "Search_Direction_Becomes_Too_Small"};
    case Ipopt::Diverging_Iterates:
      return {S::kDiverged, "Diverging_Iterates"};
    case Ipopt::User_Requested_Stop:
      return {S::kTimeLimit, "User_Requested_Stop"};
    case Ipopt::Maximum_Iterations_Exceeded:
      return {S::kMaxIterations, "Maximum_Iterations_Exceeded"};
    case Ipopt::Restoration_Failed:
      return {S::kDiverged, "Restoration_Failed"};
    case Ipopt::Error_In_Step_Computation:
      return {S::kNumericalFailure, "Error_In_Step_Computation"};
    case Ipopt::Maximum_CpuTime_Exceeded:
      return {S::kTimeLimit, "Maximum_CpuTime_Exceeded"};
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return {S::kNumericalFailure, "Not_Enough_Degrees_Of_Freedom"};
    case Ipopt::Invalid_Problem_Definition:
      return {S::kNumericalFailure, "Invalid_Problem_Definition"};
    case Ipopt::Invalid_Option:
      return {S::kNumericalFailure, "Invalid_Option"};
    case Ipopt::Invalid_Number_Detected:
      return {S::kNumericalFailure, "Invalid_Number_Detected"};
    case Ipopt::Unrecoverable_Exception:
      return {S::kNumericalFailure, "Unrecoverable_Exception"};
    case Ipopt::NonIpopt_Exception_Thrown:
      return {S::kNumericalFailure, "NonIpopt_Exception_Thrown"};
    case Ipopt::Insufficient_Memory:
      return {S::kNumericalFailure, "Insufficient_Memory"};
    case Ipopt::Internal_Error:
      return {S::kNumericalFailure, "Internal_Error"};
  }
  return {S::kNumericalFailure, "unknown ApplicationReturnStatus"};
}

StopTest StopTestOf(SolveStatus status) {
  switch (status) {
    case SolveStatus::kMaxIterations:
      return StopTest::kMaxIterations;
    case SolveStatus::kTimeLimit:
      return StopTest::kTimeLimit;
    case SolveStatus::kStalled:
      return StopTest::kLibrary;
    case SolveStatus::kConverged:
      return StopTest::kLibrary;
    default:
      return StopTest::kFailure;
  }
}

}  // namespace

struct IpoptRootSolver::Native {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<RootTnlp> tnlp;
  bool can_reoptimize = false;  // a previous solve left Ipopt consistent
  bool last_bounded = false;    // the last solve had finite bounds
  Eigen::VectorXd u_in;
};

IpoptRootSolver::IpoptRootSolver() = default;
IpoptRootSolver::~IpoptRootSolver() = default;

std::string IpoptRootSolver::library_version() const {
  return std::string("Ipopt ") + IPOPT_VERSION + " (MUMPS)";
}

namespace {

void SetOption(Ipopt::IpoptApplication& app, const std::string& name,
               const std::string& value) {
  if (!app.Options()->SetStringValue(name, value)) {
    throw std::invalid_argument("ipopt: cannot set " + name + " = " + value);
  }
}
void SetOption(Ipopt::IpoptApplication& app, const std::string& name,
               double value) {
  if (!app.Options()->SetNumericValue(name, value)) {
    throw std::invalid_argument("ipopt: cannot set " + name);
  }
}
void SetOption(Ipopt::IpoptApplication& app, const std::string& name,
               int value) {
  if (!app.Options()->SetIntegerValue(name, value)) {
    throw std::invalid_argument("ipopt: cannot set " + name);
  }
}

}  // namespace

void IpoptRootSolver::DoSetup(const ProblemSize& size,
                              const CommonOptions& common,
                              BackendOptions& options) {
  const bool warm = common.profile == SettingsProfile::kWarmStart;
  const std::string hessian =
      options.GetChoice("hessian", "exact", {"exact", "limited-memory"});
  const double fd_step = options.GetDouble("fd_step", 1e-7, 1e-12, 1e-2);
  // Ipopt's default is 1000; warm-start 100 (same iterates, no 2 MB
  // allocation per factorization; see the header).
  const int mumps_mem_percent =
      options.GetInt("mumps_mem_percent",
                     warm ? IpoptWarmStart::kMumpsMemPercent : 1000, 1, 100000);
  // Bounds u_k +- half width only when asked for (0 = none, the default of
  // both profiles: every backend solves the same unbounded problem).
  const double box = options.GetDouble("box_half_width", 0.0, 0.0, 1e9);
  // Infeasible_Problem_Detected ends the restoration phase at a local
  // minimiser of the constraint violation. Without bounds that point can be
  // anywhere (traced at 1e3-1e14 m here), so it is discarded (status
  // diverged, the warm start is kept). Inside a box u_k +- half width it is
  // a bounded best effort, used like any stalled iterate (not a root). The
  // same rule under both profiles: a profile changes library settings, never
  // which point the harness applies.
  const std::string infeasible = options.GetChoice(
      "infeasible_point", "use_if_bounded", {"discard", "use_if_bounded"});
  infeasible_use_if_bounded_ = infeasible == "use_if_bounded";
  const std::string scaling =
      options.GetChoice("nlp_scaling_method", warm ? "none" : "gradient-based",
                        {"none", "gradient-based"});
  const int m = size.num_equations;
  auto native = std::make_unique<Native>();
  native->app = IpoptApplicationFactory();
  Ipopt::IpoptApplication& app = *native->app;
  SetOption(app, "print_level", 0);  // before Initialize: console journal
  SetOption(app, "sb", "yes");
  if (app.Initialize("") != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("ipopt: IpoptApplication::Initialize failed");
  }
  SetOption(app, "nlp_scaling_method", scaling);
  if (warm) {
    // Ipopt's own tests imply ||h||_2 <= tol (max-norm <= tol / sqrt(m)), so
    // they never end a solve the residual test would not; library-defaults
    // keeps Ipopt's tighter defaults (tol 1e-8, constr_viol_tol 1e-4).
    const double viol = common.residual_tolerance / std::sqrt(double(m));
    SetOption(app, "tol", viol);
    SetOption(app, "constr_viol_tol", viol);
    SetOption(app, "acceptable_constr_viol_tol", viol);
  }
  SetOption(app, "max_iter", common.max_iterations);
  if (common.time_limit_s > 0) {
    SetOption(app, "max_cpu_time", common.time_limit_s);
  }
  SetOption(app, "hessian_approximation", hessian);
  // Workspace only (see the header): Ipopt retries a factorization that
  // runs out of it with twice the value, so the iterates do not change.
  SetOption(app, "mumps_mem_percent", mumps_mem_percent);
  native->tnlp = new RootTnlp(m, size.num_unknowns, hessian == "exact", fd_step,
                              box, common.residual_tolerance);
  native->u_in.resize(size.num_unknowns);
  native_ = std::move(native);
}

void IpoptRootSolver::DoSolve(ResidualFunction& problem,
                              Eigen::Ref<Eigen::VectorXd> u,
                              SolveReport& report) {
  Native& nat = *native_;
  RootTnlp& tnlp = *nat.tnlp;
  nat.u_in = u;
  tnlp.Begin(problem, nat.u_in, common_options().time_limit_s);
  if (has_bounds()) {
    tnlp.SetSolveBounds(&lower_bounds(), &upper_bounds());
  } else {
    tnlp.SetSolveBounds(nullptr, nullptr);
  }
  // ReOptimizeTNLP keeps the bound structure (which variables have finite
  // bounds) of the last solve: a change of it needs a fresh optimisation.
  if (tnlp.bounded() != nat.last_bounded) nat.can_reoptimize = false;
  nat.last_bounded = tnlp.bounded();
  const bool infeasible_usable = infeasible_use_if_bounded_ && tnlp.bounded();
  const Ipopt::SmartPtr<Ipopt::TNLP> as_tnlp = GetRawPtr(nat.tnlp);
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  try {
    status = nat.can_reoptimize ? nat.app->ReOptimizeTNLP(as_tnlp)
                                : nat.app->OptimizeTNLP(as_tnlp);
  } catch (...) {
    status = Ipopt::Unrecoverable_Exception;
  }
  tnlp.End();
  nat.can_reoptimize = status >= Ipopt::Maximum_CpuTime_Exceeded;
  Verdict verdict = MapStatus(status);
  StopTest test = verdict.status == SolveStatus::kDiverged
                      ? StopTest::kFailure
                      : StopTestOf(verdict.status);
  if (tnlp.failed()) {
    verdict.status = SolveStatus::kEvaluationFailed;
    test = StopTest::kFailure;
  } else if (status == Ipopt::User_Requested_Stop && tnlp.residual_reached()) {
    verdict = {SolveStatus::kConverged, "residual below tolerance"};
    test = StopTest::kResidual;
  } else if (status == Ipopt::User_Requested_Stop && !tnlp.timed_out()) {
    verdict.status = SolveStatus::kNumericalFailure;
    test = StopTest::kFailure;
  } else if (status == Ipopt::Infeasible_Problem_Detected &&
             infeasible_usable) {
    verdict.status = SolveStatus::kStalled;  // inside the box: best effort
    test = StopTest::kLibrary;
  } else if (status == Ipopt::Solve_Succeeded ||
             status == Ipopt::Solved_To_Acceptable_Level ||
             status == Ipopt::Feasible_Point_Found) {
    test = StopTest::kLibrary;  // Ipopt's own optimality test
  }
  report.status = verdict.status;
  report.stopped_by = test;
  report.native_code = static_cast<int>(status);
  report.native_message = verdict.message;
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = nat.app->Statistics();
  report.iterations = IsValid(stats) ? stats->IterationCount() : 0;
  u = tnlp.solution();
  if (has_bounds()) {
    // Ipopt relaxes bounds by bound_relax_factor while it iterates and
    // projects only its final point (honor_original_bounds): an iterate kept
    // after a failure can lie a hair outside.
    u = u.cwiseMax(lower_bounds()).cwiseMin(upper_bounds());
  }
}

}  // namespace herdbench
