#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace herdbench {

/// A small dense, strictly convex quadratic program
///
///   minimise  1/2 x^T H x + g^T x   subject to   A x <= b
///
/// with H (n x n) symmetric positive definite, A (m x n), b (m). Only
/// inequality constraints; m may be 0. Sized for the barrier certificates
/// (n <= 2N, m = N(N-1)/2 for N robots), not for large sparse problems.
struct DenseQp {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;

  int num_variables() const { return static_cast<int>(g.size()); }
  int num_constraints() const { return static_cast<int>(b.size()); }
  /// Resizes every member for n variables and m constraints (contents
  /// unspecified afterwards; no allocation when the sizes are unchanged).
  void Resize(int n, int m);
  /// At least one variable, H n x n, A m x n, every entry finite: what
  /// every backend checks before solving (kNumericalFailure otherwise).
  bool IsWellFormed() const;
};

enum class QpStatus {
  kOptimal,           ///< converged; x (and, if the backend has them, lambda)
  kInfeasible,        ///< the constraints admit no point (proved by the method)
  kIterationLimit,    ///< stopped before convergence; x is the last iterate
  kNumericalFailure,  ///< H not positive definite, non-finite data, or the
                      ///< backend failed otherwise; x is unspecified
  kUnavailable,       ///< the backend's library was not built in
};

std::string_view QpStatusName(QpStatus status);

/// Output of a solve. `x` has n entries; `lambda` has m entries when the
/// backend returns Lagrange multipliers (lambda >= 0, lambda_i = 0 for
/// inactive rows, H x + g + A^T lambda = 0) and is empty otherwise.
struct QpSolution {
  QpStatus status = QpStatus::kNumericalFailure;
  Eigen::VectorXd x;
  Eigen::VectorXd lambda;
  int iterations = 0;          ///< backend's own count (active-set changes, SQP
                               ///< iterations, ...)
  int active_constraints = 0;  ///< rows with lambda > 0 (or, without
                               ///< multipliers, |A x - b| <= 1e-9 (1+|b|))
};

/// A dense QP backend. One instance may be reused for many solves (it keeps
/// its workspaces); instances are not thread-safe, distinct instances are.
class DenseQpSolver {
 public:
  virtual ~DenseQpSolver() = default;
  /// Registry name: "active-set", "nlopt-slsqp", "dlib".
  virtual std::string_view name() const = 0;
  /// False for a stub whose library was not built in (Solve then returns
  /// kUnavailable).
  virtual bool available() const { return true; }
  /// Solves `qp` into `solution` (resized as needed). Never throws.
  /// Accuracy target: KKT conditions to ~1e-10 relative for the built-in
  /// method, ~1e-9 for the packaged ones (see docs/robotarium.md).
  virtual void Solve(const DenseQp& qp, QpSolution* solution) noexcept = 0;
};

/// Rows with |A_i x - b_i| <= 1e-9 (1 + |b_i|): the active-set size for
/// backends without multipliers.
int CountActiveRows(const DenseQp& qp, const Eigen::VectorXd& x);

/// Every QP backend name in a stable order, whether built in or not.
const std::vector<std::string>& RegisteredQpSolverNames();

/// A fresh solver; nullptr for an unknown name. Stubs of libraries that were
/// not built are returned (available() == false).
std::unique_ptr<DenseQpSolver> MakeQpSolver(std::string_view name);

/// As MakeQpSolver, but throws std::invalid_argument for an unknown name
/// (listing the known ones) or an unavailable backend (naming its
/// HERDBENCH_WITH_* option).
std::unique_ptr<DenseQpSolver> MakeQpSolverOrThrow(std::string_view name);

}  // namespace herdbench
