#include <herdbench/solvers/root_solver.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>


namespace herdbench {
namespace {

/// Forwards to the user's problem and counts the evaluations the backend
/// asks for. Lives on the stack of RootSolver::Solve.
class CountingResidual final : public ResidualFunction {
 public:
  explicit CountingResidual(ResidualFunction& inner) : inner_(inner) {}
  int num_unknowns() const override { return inner_.num_unknowns(); }
  int num_equations() const override { return inner_.num_equations(); }
  bool JacobianComesWithResidual() const override {
    return inner_.JacobianComesWithResidual();
  }
  bool Evaluate(const double* u, double* h, double* J) override {
    if (h != nullptr) ++residual_evaluations;
    if (J != nullptr) ++jacobian_evaluations;
    return inner_.Evaluate(u, h, J);
  }
  int residual_evaluations = 0;
  int jacobian_evaluations = 0;

 private:
  ResidualFunction& inner_;
};

/// The stopping test implied by a status, for backends that do not name it.
StopTest DefaultStopTest(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged:
      return StopTest::kResidual;
    case SolveStatus::kMaxIterations:
      return StopTest::kMaxIterations;
    case SolveStatus::kTimeLimit:
      return StopTest::kTimeLimit;
    case SolveStatus::kStalled:
      return StopTest::kLibrary;
    case SolveStatus::kNotRun:
      return StopTest::kNone;
    default:
      return StopTest::kFailure;
  }
}

}  // namespace

std::optional<SolveRefusal> RootSolver::CannotSolve(
    const ProblemSize& size) const {
  SolveRefusal refusal;
  refusal.solver = std::string(name());
  refusal.size = size;
  if (!available()) {
    refusal.cause = SolveRefusal::Cause::kNotBuiltIn;
    refusal.how_to_enable = how_to_enable();
    return refusal;
  }
  if (size.num_equations < 1 || size.num_unknowns < 1) {
    refusal.cause = SolveRefusal::Cause::kNonPositiveSize;
    return refusal;
  }
  const CapabilitySet caps = capabilities();
  if (size.num_equations > size.num_unknowns &&
      !caps.Has(Capability::kTallSystems)) {
    refusal.missing = Capability::kTallSystems;
    return refusal;
  }
  if (size.num_equations < size.num_unknowns &&
      !caps.Has(Capability::kWideSystems)) {
    refusal.missing = Capability::kWideSystems;
    return refusal;
  }
  return std::nullopt;
}

void RootSolver::Setup(const ProblemSize& size, const CommonOptions& common,
                       BackendOptions backend_options) {
  set_up_ = false;
  if (const auto refusal = CannotSolve(size)) {
    throw CannotSolveError(refusal->Message());
  }
  ValidateCommonOptions(common);
  DoSetup(size, common, backend_options);
  backend_options.RejectUnknown(std::string(name()));
  effective_options_ = backend_options.effective();
  size_ = size;
  common_ = common;
  u_in_.resize(size.num_unknowns);
  residual_.resize(size.num_equations);
  lower_.resize(size.num_unknowns);
  upper_.resize(size.num_unknowns);
  has_bounds_ = false;
  set_up_ = true;
}

void RootSolver::SetBounds(const Eigen::Ref<const Eigen::VectorXd>& lower,
                           const Eigen::Ref<const Eigen::VectorXd>& upper) {
  // Called once per sample: the happy path builds no message.
  const auto fail = [this](const std::string& what) {
    throw std::invalid_argument("solver '" + std::string(name()) + "' " +
                                what);
  };
  if (!capabilities().Has(Capability::kBounds)) fail("does not take bounds");
  if (!set_up_) fail("got bounds before Setup");
  if (lower.size() != size_.num_unknowns ||
      upper.size() != size_.num_unknowns) {
    fail("needs bounds of " + std::to_string(size_.num_unknowns) +
         " entries each");
  }
  for (int j = 0; j < lower.size(); ++j) {
    if (!(lower[j] <= upper[j])) {  // also refuses NaN
      fail("got bound " + std::to_string(j) + " with lower > upper (or NaN)");
    }
  }
  lower_ = lower;
  upper_ = upper;
  has_bounds_ = true;
}

SolveReport RootSolver::Solve(ResidualFunction& problem,
                              Eigen::Ref<Eigen::VectorXd> u) noexcept {
  SolveReport report;
  if (!set_up_ || problem.num_unknowns() != size_.num_unknowns ||
      problem.num_equations() != size_.num_equations ||
      u.size() != size_.num_unknowns) {
    report.native_message = "solver not set up for this problem size";
    return report;
  }
  if (has_bounds_) {
    if (!capabilities().Has(Capability::kBounds)) {  // unreachable through SetBounds
      report.native_message = "solver does not take bounds";
      return report;
    }
    u = u.cwiseMax(lower_).cwiseMin(upper_);
  }
  u_in_ = u;
  CountingResidual counting(problem);
  const auto start = std::chrono::steady_clock::now();
  try {
    DoSolve(counting, u, report);
  } catch (...) {
    report.status = SolveStatus::kNumericalFailure;
    report.native_message = "exception escaped the backend";
  }
  const auto stop = std::chrono::steady_clock::now();
  report.solve_time_s = std::chrono::duration<double>(stop - start).count();
  report.residual_evaluations = counting.residual_evaluations;
  report.jacobian_evaluations = counting.jacobian_evaluations;

  if (!u.allFinite()) {
    u = u_in_;
    report.status = SolveStatus::kNumericalFailure;
    report.stopped_by = StopTest::kFailure;
  }
  if (report.status == SolveStatus::kDiverged) {
    u = u_in_;  // the library flagged its iterate: never used as a root
  }
  if (report.stopped_by == StopTest::kNone) {
    report.stopped_by = DefaultStopTest(report.status);
  }
  report.step_norm = (u - u_in_).norm();
  // The harness's own verdict: native stopping rules differ, and several
  // report success when h is not small. A returned point that passes the
  // convergence test is converged whatever the library said.
  bool evaluated = false;
  try {
    evaluated = problem.Evaluate(u.data(), residual_.data(), nullptr) &&
                residual_.allFinite();
  } catch (...) {
    evaluated = false;  // a throwing residual is treated as a failed one
  }
  report.residual_norm =
      evaluated ? residual_.norm() : std::numeric_limits<double>::quiet_NaN();
  const bool small = evaluated && std::isfinite(report.residual_norm) &&
                     report.residual_norm <= common_.residual_tolerance;
  if (small) {
    report.status = SolveStatus::kConverged;
  } else if (!evaluated) {
    report.status = SolveStatus::kEvaluationFailed;
  } else if (report.status == SolveStatus::kConverged) {
    report.status = SolveStatus::kStalled;
  }
  return report;
}

}  // namespace herdbench
