#include "solvers/ceres_tiny_root_solver.h"

#include <ceres/tiny_solver.h>
#include <ceres/version.h>

#include <limits>

#include "solvers/warm_start_settings.h"

namespace herdbench {
namespace ceres_tiny_detail {
namespace {

bool AllFinite(const double* v, int size) {
  return Eigen::Map<const Eigen::VectorXd>(v, size).allFinite();
}

}  // namespace

/// Bookkeeping shared by the functor and its engine for one solve.
struct AdapterState {
  ResidualFunction* problem = nullptr;
  int m = 0;
  int n = 0;
  Eigen::VectorXd last_good;  // last x whose residual + Jacobian succeeded
  bool has_last_good = false;
  bool fatal_failure = false;  // failed at an accepted iterate (h + J)
  int trial_failures = 0;      // failed at a trial point (h only)

  void Reset(ResidualFunction& p) {
    problem = &p;
    has_last_good = false;
    fatal_failure = false;
    trial_failures = 0;
  }

  /// TinySolver's callback. TinySolver ignores the return value, so a
  /// failure is turned into outputs that make it do the right thing (see
  /// ceres_tiny_root_solver.h): +inf residual at a trial point (rejected),
  /// h = 0 and J = 0 at an accepted iterate (immediate stop).
  bool Evaluate(const double* x, double* r, double* J) {
    const bool full = J != nullptr;
    const bool ok = AllFinite(x, n) && problem->Evaluate(x, r, J) &&
                    AllFinite(r, m) && (!full || AllFinite(J, m * n));
    if (ok) {
      if (full) {
        last_good = Eigen::Map<const Eigen::VectorXd>(x, n);
        has_last_good = true;
      }
      return true;
    }
    if (full) {
      fatal_failure = true;
      Eigen::Map<Eigen::VectorXd>(r, m).setZero();
      Eigen::Map<Eigen::VectorXd>(J, m * n).setZero();
    } else {
      ++trial_failures;
      Eigen::Map<Eigen::VectorXd>(r, m).setZero();
      r[0] = std::numeric_limits<double>::infinity();
    }
    return false;
  }
};

/// The TinySolver "Function" concept, with compile-time sizes M x N (or
/// Eigen::Dynamic), forwarding to AdapterState.
template <int M, int N>
struct Functor {
  using Scalar = double;
  enum { NUM_RESIDUALS = M, NUM_PARAMETERS = N };
  AdapterState* state = nullptr;
  int NumResiduals() const { return state->m; }
  int NumParameters() const { return state->n; }
  bool operator()(const double* x, double* r, double* J) const {
    return state->Evaluate(x, r, J);
  }
};

/// TinySolver options for one solve.
struct Settings {
  double cost_threshold = 0;
  double function_tolerance = 0;
  double gradient_tolerance = 0;
  double parameter_tolerance = 0;
  int max_num_iterations = 0;
  double initial_trust_region_radius = 0;
};

/// What a solve returns besides u.
struct Outcome {
  int status = 0;          // TinySolver::Status
  int linear_solves = 0;   // trial steps
};

/// A TinySolver instantiation that lives as long as the backend, so its
/// workspaces are allocated once.
class Engine {
 public:
  virtual ~Engine() = default;
  virtual bool fixed_size() const = 0;
  /// Runs TinySolver from u (in/out). Allocation-free when fixed_size().
  virtual Outcome Run(const Settings& settings,
                      Eigen::Ref<Eigen::VectorXd> u) = 0;
  AdapterState state;
};

namespace {

template <int M, int N>
class EngineImpl final : public Engine {
 public:
  EngineImpl(int m, int n) {
    state.m = m;
    state.n = n;
    state.last_good.resize(n);
    functor_.state = &state;
    x_.resize(n);
  }
  bool fixed_size() const override { return N != Eigen::Dynamic; }

  Outcome Run(const Settings& s, Eigen::Ref<Eigen::VectorXd> u) override {
    auto& o = solver_.options;
    o.max_num_iterations = s.max_num_iterations;
    o.gradient_tolerance = s.gradient_tolerance;
    o.parameter_tolerance = s.parameter_tolerance;
    o.function_tolerance = s.function_tolerance;
    o.cost_threshold = s.cost_threshold;
    o.initial_trust_region_radius = s.initial_trust_region_radius;
    x_ = u;
    const auto& summary = solver_.Solve(functor_, &x_);
    u = x_;
    Outcome out;
    out.status = static_cast<int>(summary.status);
    // Loop index at a break = linear solves; a completed loop ends one past.
    out.linear_solves = summary.status == Solver::HIT_MAX_ITERATIONS
                            ? summary.iterations - 1
                            : summary.iterations;
    return out;
  }

 private:
  using Solver = ceres::TinySolver<Functor<M, N>>;
  Solver solver_;
  Functor<M, N> functor_;
  typename Solver::Parameters x_;
};

template <int M, int N>
void TryMake(int m, int n, std::unique_ptr<Engine>& engine) {
  if (!engine && m == M && n == N) {
    engine = std::make_unique<EngineImpl<M, N>>(m, n);
  }
}

/// Each code is 100 * m + n.
template <int... Codes>
void TryAll(int m, int n, std::unique_ptr<Engine>& engine) {
  (TryMake<Codes / 100, Codes % 100>(m, n, engine), ...);
}

/// Compile-time sizes where available (allocation-free), else dynamic.
std::unique_ptr<Engine> MakeEngine(int m, int n) {
  std::unique_ptr<Engine> e;
  TryAll<404, 606, 808, 1010>(m, n, e);
  if (!e) e = std::make_unique<EngineImpl<Eigen::Dynamic, Eigen::Dynamic>>(m, n);
  return e;
}

SolveStatus MapStatus(int status) {
  using S = ceres::TinySolver<Functor<Eigen::Dynamic, Eigen::Dynamic>>;
  switch (status) {
    case S::COST_TOO_SMALL:
      return SolveStatus::kConverged;
    case S::HIT_MAX_ITERATIONS:
      return SolveStatus::kMaxIterations;
    default:  // GRADIENT_TOO_SMALL, RELATIVE_STEP_SIZE_TOO_SMALL, COST_CHANGE
      return SolveStatus::kStalled;
  }
}

StopTest StopTestOf(int status) {
  using S = ceres::TinySolver<Functor<Eigen::Dynamic, Eigen::Dynamic>>;
  switch (status) {
    case S::COST_TOO_SMALL:
      return StopTest::kResidual;  // cost_threshold = 1/2 tol^2
    case S::HIT_MAX_ITERATIONS:
      return StopTest::kMaxIterations;
    case S::RELATIVE_STEP_SIZE_TOO_SMALL:
      return StopTest::kStep;
    default:  // GRADIENT_TOO_SMALL, COST_CHANGE_TOO_SMALL
      return StopTest::kLibrary;
  }
}

const char* StatusMessage(int status) {
  static constexpr const char* kNames[] = {
      "GRADIENT_TOO_SMALL", "RELATIVE_STEP_SIZE_TOO_SMALL", "COST_TOO_SMALL",
      "HIT_MAX_ITERATIONS", "COST_CHANGE_TOO_SMALL"};
  return status >= 0 && status < 5 ? kNames[status] : "unknown status";
}

// Native code used when the adapter saw a failure at an accepted iterate.
constexpr int kEvaluationFailedCode = 5;

}  // namespace
}  // namespace ceres_tiny_detail

CeresTinyRootSolver::CeresTinyRootSolver() = default;
CeresTinyRootSolver::~CeresTinyRootSolver() = default;

CapabilitySet CeresTinyRootSolver::capabilities() const {
  const CapabilitySet declared = kCeresTinyIdentity.capabilities;
  return !engine_ || fixed_size() ? declared
                                  : declared.Without(Capability::kAllocationFree);
}

bool CeresTinyRootSolver::fixed_size() const {
  return engine_ && engine_->fixed_size();
}

static std::string CeresTinyVersion() {
  return std::string("Ceres Solver ") + CERES_VERSION_STRING +
         " TinySolver";
}
std::string CeresTinyRootSolver::library_version() const { return CeresTinyVersion(); }

void CeresTinyRootSolver::DoSetup(const ProblemSize& size,
                                  const CommonOptions& common,
                                  BackendOptions& options) {
  const bool warm = common.profile == SettingsProfile::kWarmStart;
  using Defaults = ceres::TinySolver<
      ceres_tiny_detail::Functor<Eigen::Dynamic, Eigen::Dynamic>>::Options;
  const Defaults defaults;
  // warm-start: TinySolver's absolute cost-change test (a known pitfall:
  // the 2.1 code compares |2 delta cost| with function_tolerance) is off,
  // the step test is in units of u, and the first damping is 1 instead of
  // 1e-4, so the first step from a far warm start is not a Newton step.
  gradient_tolerance_ = options.GetDouble(
      "gradient_tolerance",
      warm ? CeresTinyWarmStart::kGradientTolerance
           : defaults.gradient_tolerance,
      0.0, 1.0);
  function_tolerance_ = options.GetDouble(
      "function_tolerance",
      warm ? CeresTinyWarmStart::kFunctionTolerance
           : defaults.function_tolerance,
      0.0, 1e300);
  initial_radius_ = options.GetDouble(
      "initial_trust_region_radius",
      warm ? CeresTinyWarmStart::kInitialTrustRegionRadius
           : defaults.initial_trust_region_radius,
      1e-12, 1e32);
  relative_step_tolerance_ = warm ? -1.0 : defaults.parameter_tolerance;
  if (options.Has("parameter_tolerance")) {
    relative_step_tolerance_ =
        options.GetDouble("parameter_tolerance", 0.0, 0.0, 1.0);
  }
  engine_ = ceres_tiny_detail::MakeEngine(size.num_equations,
                                          size.num_unknowns);
}

void CeresTinyRootSolver::DoSolve(ResidualFunction& problem,
                                  Eigen::Ref<Eigen::VectorXd> u,
                                  SolveReport& report) {
  using namespace ceres_tiny_detail;
  const CommonOptions& opt = common_options();
  Settings s;
  s.cost_threshold = 0.5 * opt.residual_tolerance * opt.residual_tolerance;
  s.gradient_tolerance = gradient_tolerance_;
  s.function_tolerance = function_tolerance_;
  s.parameter_tolerance = relative_step_tolerance_ >= 0
                              ? relative_step_tolerance_
                              : opt.step_tolerance / (u.norm() + 1.0);
  s.max_num_iterations = opt.max_iterations + 1;
  s.initial_trust_region_radius = initial_radius_;

  AdapterState& state = engine_->state;
  state.Reset(problem);
  const Outcome out = engine_->Run(s, u);
  report.iterations = out.linear_solves;
  if (state.fatal_failure) {
    if (state.has_last_good) u = state.last_good;
    report.status = SolveStatus::kEvaluationFailed;
    report.native_code = kEvaluationFailedCode;
    report.native_message = "evaluation failed at an accepted iterate";
    report.stopped_by = StopTest::kFailure;
    return;
  }
  report.stopped_by = StopTestOf(out.status);
  report.status = MapStatus(out.status);
  report.native_code = out.status;
  report.native_message = StatusMessage(out.status);
}

const BackendDescriptor& CeresTinyBackendDescriptor() {
  static const BackendDescriptor descriptor = WithLibrary<CeresTinyRootSolver>(
      kCeresTinyIdentity, &CeresTinyVersion, &MakeDirectCeresTiny);
  return descriptor;
}

}  // namespace herdbench
