#pragma once

// Why a backend cannot take a problem (RootSolver::CannotSolve): a typed
// cause (the backend is not built in, a size is not positive, or a missing
// Capability), from which the user-facing prose is derived.

#include <string>

#include <herdbench/solvers/capability.h>

namespace herdbench {

/// Sizes of the systems a solver instance will be given.
struct ProblemSize {
  int num_unknowns = 0;   ///< n
  int num_equations = 0;  ///< m: 1 <= m <= n, or m > n for a least-squares
                          ///< backend (Capability::kTallSystems)
};

struct SolveRefusal {
  enum class Cause {
    kNotBuiltIn,       ///< the backend's library was left out of the build
    kNonPositiveSize,  ///< n < 1 or m < 1
    kMissingCapability,
  };
  Cause cause = Cause::kMissingCapability;
  /// Meaningful for kMissingCapability: kWideSystems (m < n) or
  /// kTallSystems (m > n).
  Capability missing = Capability::kWideSystems;
  std::string solver;         ///< registry name
  ProblemSize size;           ///< the refused sizes
  std::string how_to_enable;  ///< kNotBuiltIn: e.g. "reconfigure with ..."

  /// The prose: "solver 'kinsol' solves square systems only, but ...". For
  /// kTallSystems it lists the registered backends that take m > n.
  std::string Message() const;
};

}  // namespace herdbench
