#include "solvers/ceres_root_solver.h"

#include <ceres/ceres.h>
#include <ceres/version.h>

#include <algorithm>
#include <limits>
#include <utility>
#include <stdexcept>

#include "solvers/warm_start_settings.h"

namespace herdbench {
namespace ceres_detail {
namespace {

using RowMajorMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// One residual block h(u) (m residuals) on one parameter block u (size n),
/// forwarding to the ResidualFunction set before each solve. Returns false
/// (and records it) when the function fails or returns non-finite values.
class ForwardingCost final : public ceres::CostFunction {
 public:
  ForwardingCost(int m, int n) : m_(m), n_(n), jacobian_(m, n) {
    set_num_residuals(m);
    mutable_parameter_block_sizes()->push_back(n);
  }

  void Begin(ResidualFunction& problem) {
    problem_ = &problem;
    failed_ = false;
  }
  bool failed() const { return failed_; }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double* u = parameters[0];
    const bool want_j = jacobians != nullptr && jacobians[0] != nullptr;
    double* J = want_j ? jacobian_.data() : nullptr;
    const bool ok =
        Eigen::Map<const Eigen::VectorXd>(u, n_).allFinite() &&
        problem_->Evaluate(u, residuals, J) &&
        Eigen::Map<const Eigen::VectorXd>(residuals, m_).allFinite() &&
        (!want_j || jacobian_.allFinite());
    if (!ok) {
      failed_ = true;
      return false;
    }
    if (want_j) Eigen::Map<RowMajorMatrix>(jacobians[0], m_, n_) = jacobian_;
    return true;
  }

 private:
  int m_;
  int n_;
  ResidualFunction* problem_ = nullptr;
  mutable Eigen::MatrixXd jacobian_;  // column-major, as ResidualFunction
  mutable bool failed_ = false;
};

/// Ends the solve successfully once 1/2 ||h||^2 <= cost_target.
class ResidualStop final : public ceres::IterationCallback {
 public:
  explicit ResidualStop(double cost_target) : cost_target_(cost_target) {}
  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& summary) override {
    return summary.cost <= cost_target_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                        : ceres::SOLVER_CONTINUE;
  }

 private:
  double cost_target_;
};

}  // namespace

/// Everything ceres::Solve needs, built once in Setup.
struct Workspace {
  Workspace(int m, int n, double cost_target)
      : x(Eigen::VectorXd::Zero(n)), stop(cost_target) {
    cost = new ForwardingCost(m, n);  // owned by `problem`
    problem.AddResidualBlock(cost, nullptr, x.data());
  }
  Eigen::VectorXd x;  // the parameter block; never resized
  ForwardingCost* cost = nullptr;
  ResidualStop stop;
  ceres::Problem problem;
  ceres::Solver::Options options;
  ceres::Solver::Summary summary;
};

}  // namespace ceres_detail

namespace {

SolveStatus MapTermination(const ceres::Solver::Summary& summary,
                           bool evaluation_failed) {
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS:
      return SolveStatus::kConverged;
    case ceres::NO_CONVERGENCE:
      return summary.message.rfind("Maximum solver time", 0) == 0
                 ? SolveStatus::kTimeLimit
                 : SolveStatus::kMaxIterations;
    case ceres::FAILURE:
      return evaluation_failed ? SolveStatus::kEvaluationFailed
                               : SolveStatus::kNumericalFailure;
    default:  // USER_FAILURE: no callback of ours asks for it
      return SolveStatus::kNumericalFailure;
  }
}

}  // namespace

CeresRootSolver::CeresRootSolver() = default;
CeresRootSolver::~CeresRootSolver() = default;

static std::string CeresVersion() {
  return std::string("Ceres Solver ") + CERES_VERSION_STRING;
}
std::string CeresRootSolver::library_version() const { return CeresVersion(); }

void CeresRootSolver::DoSetup(const ProblemSize& size,
                              const CommonOptions& common,
                              BackendOptions& options) {
  const bool warm = common.profile == SettingsProfile::kWarmStart;
  const ceres::Solver::Options defaults;
  // Library defaults: what ceres::Solver::Options says (Debian's build:
  // SPARSE_NORMAL_CHOLESKY, LM, radius 1e4, the three tolerances below).
  const std::string linear = options.GetChoice(
      "linear_solver", warm ? "dense_qr" : "sparse_normal_cholesky",
      {"dense_qr", "dense_normal_cholesky", "sparse_normal_cholesky"});
  const std::string region =
      options.GetChoice("trust_region", "levenberg_marquardt",
                        {"levenberg_marquardt", "dogleg"});
  const double radius = options.GetDouble(
      "initial_trust_region_radius",
      warm ? CeresWarmStart::kInitialTrustRegionRadius
           : defaults.initial_trust_region_radius,
      1e-12, 1e32);
  const double function_tolerance = options.GetDouble(
      "function_tolerance",
      warm ? CeresWarmStart::kFunctionTolerance : defaults.function_tolerance,
      0.0, 1.0);
  const double gradient_tolerance = options.GetDouble(
      "gradient_tolerance",
      warm ? CeresWarmStart::kGradientTolerance : defaults.gradient_tolerance,
      0.0, 1.0);
  relative_step_tolerance_ = warm ? -1.0 : defaults.parameter_tolerance;
  if (options.Has("parameter_tolerance")) {
    relative_step_tolerance_ =
        options.GetDouble("parameter_tolerance", 0.0, 0.0, 1.0);
  }
  const double cost_target =
      0.5 * common.residual_tolerance * common.residual_tolerance;
  auto ws = std::make_unique<ceres_detail::Workspace>(
      size.num_equations, size.num_unknowns, cost_target);
  ceres::Solver::Options& o = ws->options;
  o.linear_solver_type = linear == "dense_qr" ? ceres::DENSE_QR
                         : linear == "dense_normal_cholesky"
                             ? ceres::DENSE_NORMAL_CHOLESKY
                             : ceres::SPARSE_NORMAL_CHOLESKY;
  o.trust_region_strategy_type = region == "dogleg"
                                     ? ceres::DOGLEG
                                     : ceres::LEVENBERG_MARQUARDT;
  o.initial_trust_region_radius = radius;
  o.max_trust_region_radius = std::max(o.max_trust_region_radius, radius);
  // Output only: nothing printed in either profile.
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.num_threads = 1;
  o.max_num_iterations = common.max_iterations;
  o.max_solver_time_in_seconds =
      common.time_limit_s > 0 ? common.time_limit_s : 1e9;
  o.function_tolerance = function_tolerance;
  o.gradient_tolerance = gradient_tolerance;
  o.parameter_tolerance = relative_step_tolerance_ >= 0
                              ? relative_step_tolerance_
                              : defaults.parameter_tolerance;
  o.callbacks.push_back(&ws->stop);
  std::string error;
  if (!o.IsValid(&error)) {
    throw std::invalid_argument("solver 'ceres': invalid Ceres options: " +
                                error);
  }
  ws_ = std::move(ws);
}

namespace {

/// The stopping test and a short name for Ceres' CONVERGENCE message.
std::pair<StopTest, const char*> ConvergenceTest(const std::string& message) {
  if (message.rfind("Parameter tolerance", 0) == 0) {
    return {StopTest::kStep, "parameter_tolerance"};
  }
  if (message.rfind("Gradient tolerance", 0) == 0) {
    return {StopTest::kLibrary, "gradient_tolerance"};
  }
  if (message.rfind("Function tolerance", 0) == 0) {
    return {StopTest::kLibrary, "function_tolerance"};
  }
  return {StopTest::kLibrary, "CONVERGENCE"};
}

}  // namespace

void CeresRootSolver::DoSolve(ResidualFunction& problem,
                              Eigen::Ref<Eigen::VectorXd> u,
                              SolveReport& report) {
  ceres_detail::Workspace& ws = *ws_;
  if (relative_step_tolerance_ < 0) {
    // warm-start: the step test in units of u (Ceres' test is relative:
    // ||dx|| <= (||x|| + ptol) ptol).
    ws.options.parameter_tolerance =
        common_options().step_tolerance / (u.norm() + 1.0);
  }
  ws.x = u;
  if (has_bounds() || bounded_) {
    // Per-solve bounds on the one parameter block (Ceres projects its
    // trust-region steps onto them); after a bounded solve, an unbounded
    // one clears them back to Ceres' "no bound".
    constexpr double kNone = std::numeric_limits<double>::max();
    for (int j = 0; j < u.size(); ++j) {
      ws.problem.SetParameterLowerBound(
          ws.x.data(), j, has_bounds() ? lower_bounds()[j] : -kNone);
      ws.problem.SetParameterUpperBound(
          ws.x.data(), j, has_bounds() ? upper_bounds()[j] : kNone);
    }
    bounded_ = has_bounds();
  }
  ws.cost->Begin(problem);
  ceres::Solve(ws.options, &ws.problem, &ws.summary);
  if (ws.summary.IsSolutionUsable()) u = ws.x;
  const ceres::Solver::Summary& s = ws.summary;
  report.status = MapTermination(s, ws.cost->failed());
  report.native_code = static_cast<int>(s.termination_type);
  report.native_message = s.message;
  switch (s.termination_type) {
    case ceres::USER_SUCCESS:
      report.stopped_by = StopTest::kResidual;
      report.native_message = "residual below tolerance";
      break;
    case ceres::CONVERGENCE: {
      const auto [test, name] = ConvergenceTest(s.message);
      report.stopped_by = test;
      report.native_message = name;
      break;
    }
    case ceres::NO_CONVERGENCE:
      report.stopped_by = report.status == SolveStatus::kTimeLimit
                              ? StopTest::kTimeLimit
                              : StopTest::kMaxIterations;
      break;
    default:
      report.stopped_by = StopTest::kFailure;
      report.native_message = ws.cost->failed() ? "evaluation_failed"
                                                : "FAILURE";
      break;
  }
  // Summary::iterations holds iteration 0 (the initial evaluation) too.
  report.iterations =
      std::max(0, static_cast<int>(s.iterations.size()) - 1);
}

const BackendDescriptor& CeresBackendDescriptor() {
  static const BackendDescriptor descriptor = WithLibrary<CeresRootSolver>(
      kCeresIdentity, &CeresVersion, &MakeDirectCeres);
  return descriptor;
}

}  // namespace herdbench
