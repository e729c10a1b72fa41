#pragma once

namespace herdbench {

/// What a backend can do; reported by `herdbench list` and checked at setup
/// (RootSolver::CannotSolve).
struct SolverCapabilities {
  bool wide_systems = false;     ///< Accepts m < n (more unknowns).
  bool needs_jacobian = true;    ///< Calls Evaluate with J requested.
  bool thread_safe = true;       ///< Distinct instances may run concurrently.
  bool allocation_free = false;  ///< Solve() does not touch the heap.
  /// Takes per-solve bounds lower <= u <= upper (RootSolver::SetBounds) and
  /// never returns a point outside them.
  bool bounds = false;
  /// Accepts m > n (more equations than unknowns) and then minimises
  /// ||h||^2: a least-squares method, not only a root finder.
  bool tall_systems = false;
};

}  // namespace herdbench
