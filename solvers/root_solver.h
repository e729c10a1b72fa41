#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include <herdbench/solvers/residual_function.h>
#include <herdbench/solvers/solve_report.h>
#include <herdbench/solvers/capability.h>
#include <herdbench/solvers/solve_refusal.h>
#include <herdbench/solvers/solver_errors.h>
#include <herdbench/solvers/solver_options.h>

namespace herdbench {

/// A root finder for h(u) = 0 (see ResidualFunction), one instance per
/// problem size, reused across many warm-started solves.
///
/// Life cycle: Setup() once (allocates everything, validates options), then
/// Solve() any number of times with problems of that size.
///
/// The public methods are non-virtual (the NVI pattern): they do what must be
/// identical for every backend — size and option checks, timing, evaluation
/// counting, recomputing ||h|| and deciding the uniform status — and call the
/// private Do* hooks a backend implements.
class RootSolver {
 public:
  virtual ~RootSolver() = default;
  RootSolver(const RootSolver&) = delete;
  RootSolver& operator=(const RootSolver&) = delete;

  /// Registry name, e.g. "lm".
  virtual std::string_view name() const = 0;
  virtual CapabilitySet capabilities() const = 0;
  /// False for a stub whose library was not built in.
  virtual bool available() const { return true; }
  /// For a stub: how to build the library in (e.g. "reconfigure with
  /// -DHERDBENCH_WITH_CERES=ON"); "" for an available backend.
  virtual std::string how_to_enable() const { return ""; }
  /// The library and its version, e.g. "Ceres Solver 2.1.0"; "built-in" for
  /// backends written here.
  virtual std::string library_version() const = 0;

  /// Why this backend cannot take a problem of `size`, or nothing when it
  /// can: the backend is not built in, a size is not positive, m > n for a
  /// backend that is not a least-squares method (kTallSystems missing), or
  /// m < n for a square-only backend (kWideSystems missing). The one such
  /// check: Setup throws its Message(), and the scenario loader and the
  /// suite ask it before building anything.
  std::optional<SolveRefusal> CannotSolve(const ProblemSize& size) const;

  /// Validates and stores the options and allocates everything Solve needs.
  /// Throws CannotSolveError (the CannotSolve reason) or OptionError naming
  /// the offending option (unknown, unparsable or out of range); both are
  /// std::invalid_argument.
  void Setup(const ProblemSize& size, const CommonOptions& common,
             BackendOptions backend_options = {});

  /// Solves h(u) = 0 starting from u (warm start in, solution out); for a
  /// tall system (m > n) it minimises ||h||^2, and converges only when the
  /// minimum is a root. Never throws. On kNumericalFailure /
  /// kEvaluationFailed / non-finite output, u is the best finite iterate the
  /// backend returned, or the input if it returned none. Requires Setup()
  /// with the problem's sizes; a size mismatch returns kNotRun without
  /// touching u.
  ///
  /// With bounds set (SetBounds), the warm start is first projected onto the
  /// box, the backend searches only inside it, and the returned point lies
  /// in it (every returned u: also the input restored after a failure).
  SolveReport Solve(ResidualFunction& problem,
                    Eigen::Ref<Eigen::VectorXd> u) noexcept;

  /// Forgets state carried between solves (multipliers, damping, ...).
  void ResetWarmState() { DoResetWarmState(); }

  /// Bounds lower <= u <= upper (per coordinate) for the following solves,
  /// until ClearBounds; e.g. the reach of the herders in one sample. Needs
  /// Setup() and Capability::kBounds; the sizes must be n and lower <=
  /// upper everywhere (infinities allowed). Throws std::invalid_argument
  /// otherwise, leaving the bounds as they were.
  void SetBounds(const Eigen::Ref<const Eigen::VectorXd>& lower,
                 const Eigen::Ref<const Eigen::VectorXd>& upper);
  void ClearBounds() { has_bounds_ = false; }
  bool has_bounds() const { return has_bounds_; }
  /// The bounds of the next solve; meaningful only when has_bounds().
  const Eigen::VectorXd& lower_bounds() const { return lower_; }
  const Eigen::VectorXd& upper_bounds() const { return upper_; }

  bool is_set_up() const { return set_up_; }
  const ProblemSize& size() const { return size_; }
  const CommonOptions& common_options() const { return common_; }
  /// The backend options the last successful Setup ran with, given or
  /// defaulted (BackendOptions::effective): what a profile actually sets.
  const std::map<std::string, std::string>& effective_options() const {
    return effective_options_;
  }

 protected:
  RootSolver() = default;

 private:
  /// Backend setup: read options from `options` (the base calls
  /// RejectUnknown() afterwards), allocate workspaces. May throw
  /// std::invalid_argument.
  virtual void DoSetup(const ProblemSize& size, const CommonOptions& common,
                       BackendOptions& options) = 0;

  /// Backend solve. `problem` counts evaluations; the backend fills status
  /// (its own verdict), native code/message and iterations. It must not throw
  /// (the base catches anything that escapes and reports kNumericalFailure).
  virtual void DoSolve(ResidualFunction& problem, Eigen::Ref<Eigen::VectorXd> u,
                       SolveReport& report) = 0;

  virtual void DoResetWarmState() {}

  bool set_up_ = false;
  bool has_bounds_ = false;
  ProblemSize size_;
  CommonOptions common_;
  Eigen::VectorXd u_in_;      // copy of the warm start
  Eigen::VectorXd residual_;  // scratch for the harness's residual check
  Eigen::VectorXd lower_, upper_;  // SetBounds; sized n at Setup
  std::map<std::string, std::string> effective_options_;
};

}  // namespace herdbench
