#pragma once

// The system a root solver works on: h(u) = 0 with h: R^n -> R^m, m <= n
// (or m > n, least squares, for the backends that take tall systems).
// solvers/ knows nothing of herding; any user can implement this interface.

namespace herdbench {

/// A residual h(u) with an optional dense Jacobian J = dh/du.
///
/// Contract:
///  - Sizes are fixed for the lifetime of the object: num_equations() = m,
///    num_unknowns() = n, with 1 <= m <= n (square when m == n, wide when m <
///    n); m > n (tall) only for least-squares backends
///    (Capability::kTallSystems).
///  - Evaluate(u, h, J): u has n entries. When h is non-null it receives the m
///    residuals; when J is non-null it receives the m x n Jacobian in
///    column-major order (leading dimension m, so Eigen::Map<MatrixXd>(J, m, n)
///    views it). At least one of h and J is non-null.
///  - Returns false when h cannot be evaluated at u (outside the domain, a
///    non-finite result the implementation detects, ...). Solvers treat false
///    as an evaluation failure, never as a crash.
///  - Must not throw. Must not allocate if the caller wants an allocation-free
///    solve.
class ResidualFunction {
 public:
  virtual ~ResidualFunction() = default;
  virtual int num_unknowns() const = 0;
  virtual int num_equations() const = 0;
  virtual bool Evaluate(const double* u, double* h, double* J) = 0;
  /// True when Evaluate(u, h, J) costs little more than Evaluate(u, h,
  /// nullptr): J comes from the residual's own intermediate values (an
  /// analytic Jacobian), not from extra evaluations (finite differences).
  /// A solver may then ask for J at every trial point instead of
  /// evaluating again once a trial is accepted. Default false.
  virtual bool JacobianComesWithResidual() const { return false; }
};

}  // namespace herdbench
