#include <herdbench/solvers/ipopt_root_solver.h>

#include <IpoptConfig.h>

#include <string>

#include <herdbench/solvers/checked_residual.h>
#include <herdbench/solvers/ipopt_adapter.h>

namespace herdbench {
namespace ipopt_detail {

/// The backend's residual for the adapter (checked_residual.h): a failed
/// evaluation is answered false (the adapter then aborts Ipopt) and the
/// problem is not called again in that solve.
using CheckedResidual = checked_residual::StickyResidual;

/// The checked residual and the adapter, built in Setup.
struct Workspace {
  Workspace(int m, int n, const CommonOptions& common, const Settings& settings)
      : checked(m, n, /*refuse_overflowing_norm=*/false),
        adapter(m, n, common, settings),
        u_in(n) {}
  CheckedResidual checked;
  Adapter<CheckedResidual> adapter;
  Eigen::VectorXd u_in;
};

}  // namespace ipopt_detail

namespace {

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

IpoptRootSolver::IpoptRootSolver() = default;
IpoptRootSolver::~IpoptRootSolver() = default;

std::string IpoptRootSolver::library_version() const {
  return std::string("Ipopt ") + IPOPT_VERSION + " (MUMPS)";
}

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
  ipopt_detail::Settings settings;
  settings.exact_hessian = hessian == "exact";
  settings.fd_step = fd_step;
  settings.box_half_width = box;
  settings.mumps_mem_percent = mumps_mem_percent;
  settings.nlp_scaling_method = scaling;
  // library-defaults keeps Ipopt's tighter tolerances (tol 1e-8,
  // constr_viol_tol 1e-4).
  settings.residual_tolerances = warm;
  ws_ = std::make_unique<ipopt_detail::Workspace>(
      size.num_equations, size.num_unknowns, common, settings);
}

void IpoptRootSolver::DoSolve(ResidualFunction& problem,
                              Eigen::Ref<Eigen::VectorXd> u,
                              SolveReport& report) {
  ipopt_detail::Workspace& ws = *ws_;
  ipopt_detail::Tnlp<ipopt_detail::CheckedResidual>& tnlp = ws.adapter.tnlp();
  ipopt_detail::CheckedResidual& c = ws.checked;
  ws.u_in = u;
  c.Begin(problem, ws.u_in);
  if (has_bounds()) {
    tnlp.SetSolveBounds(&lower_bounds(), &upper_bounds());
  } else {
    tnlp.SetSolveBounds(nullptr, nullptr);
  }
  const bool infeasible_usable = infeasible_use_if_bounded_ && tnlp.bounded();
  const Ipopt::ApplicationReturnStatus status =
      ws.adapter.Solve(c, ws.u_in, common_options().time_limit_s);
  c.End();
  Verdict verdict = MapStatus(status);
  StopTest test = verdict.status == SolveStatus::kDiverged
                      ? StopTest::kFailure
                      : StopTestOf(verdict.status);
  if (c.failed()) {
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
  report.iterations = ws.adapter.iterations();
  u = c.failed() ? c.last_good() : tnlp.solution();
  if (has_bounds()) {
    // Ipopt relaxes bounds by bound_relax_factor while it iterates and
    // projects only its final point (honor_original_bounds): an iterate kept
    // after a failure can lie a hair outside.
    u = u.cwiseMax(lower_bounds()).cwiseMin(upper_bounds());
  }
}

}  // namespace herdbench
