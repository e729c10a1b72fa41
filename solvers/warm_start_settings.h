#pragma once

// The library settings the warm-start profile (SettingsProfile::kWarmStart,
// solver_options.h) picks for each library backend where the library's own
// default differs, one struct per backend. The backends' Setup uses them as
// the warm-start defaults of their backend options (docs/solvers.md explains
// each choice); the wrapper-overhead benchmark configures each library
// called directly from the same values (bench/suite/direct_call.h), so the
// two cannot drift apart. Settings derived from the common options
// (tolerances, budgets) are not here: each backend maps those itself.

namespace herdbench {

/// `ceres`: ceres::Solver::Options (linear solver DENSE_QR, LM).
struct CeresWarmStart {
  static constexpr double kInitialTrustRegionRadius = 1.0;
  static constexpr double kFunctionTolerance = 1e-15;
  static constexpr double kGradientTolerance = 1e-16;
};

/// `ceres-tiny`: ceres::TinySolver::Options.
struct CeresTinyWarmStart {
  static constexpr double kInitialTrustRegionRadius = 1.0;
  static constexpr double kFunctionTolerance = 0.0;  // off (absolute test)
  static constexpr double kGradientTolerance = 1e-14;
};

// No profile bounds the unknowns: every backend solves the same problem,
// h(u) = 0 over all of R^{2n}, under both profiles. Bounds are a
// formulation a scenario asks for explicitly (the `box_half_width` option of
// nlopt-slsqp, nlopt-lsq and ipopt, default 0 = none, under both profiles).

/// `ipopt`: MUMPS' workspace.
struct IpoptWarmStart {
  static constexpr int kMumpsMemPercent = 100;
};

/// `kinsol`: exact Newton (msbset 1) and KINSOL's max_newton_step (m).
struct KinsolWarmStart {
  static constexpr int kMaxSetupCalls = 1;
  static constexpr double kMaxNewtonStep = 1.0;
};

/// The hybrj backend (eigen_hybrid_root_solver.h): its initial step bound
/// factor.
struct EigenHybridWarmStart {
  static constexpr double kFactor = 0.1;
};

}  // namespace herdbench
