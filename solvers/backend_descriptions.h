#pragma once

// What each backend is, written once: its registry name, the CMake option
// that builds it in (empty for the backends written here, always built) and
// its capabilities. The real class and its stub (no_<library>.cc) both read
// these constants, so a build without the library reports exactly what a
// build with it would.

#include <array>
#include <string_view>

#include "solvers/solver_capabilities.h"

namespace herdbench {

struct BackendDescription {
  std::string_view name;          ///< registry name, e.g. "lm"
  std::string_view cmake_option;  ///< e.g. "HERDBENCH_WITH_CERES"; "" = always
  SolverCapabilities capabilities;
};

// wide_systems, needs_jacobian, thread_safe, allocation_free, bounds,
// tall_systems
inline constexpr BackendDescription kLmBackend{
    "lm", "", {true, true, true, true, true, true}};
inline constexpr BackendDescription kLmAdaptiveBackend{
    "lm-adaptive", "", {true, true, true, true, true, true}};
inline constexpr BackendDescription kEigenHybridBackend{
    "eigen-hybrid", "", {false, true, true, false, false, false}};
/// allocation_free holds for the sizes with a compile-time TinySolver; the
/// class refines it once set up (CeresTinyRootSolver::capabilities).
inline constexpr BackendDescription kCeresTinyBackend{
    "ceres-tiny", "HERDBENCH_WITH_CERES", {true, true, true, true, false, true}};
inline constexpr BackendDescription kCeresBackend{
    "ceres", "HERDBENCH_WITH_CERES", {true, true, true, false, true, true}};
inline constexpr BackendDescription kNloptSlsqpBackend{
    "nlopt-slsqp", "HERDBENCH_WITH_NLOPT", {true, true, true, false, true, false}};
inline constexpr BackendDescription kNloptLsqBackend{
    "nlopt-lsq", "HERDBENCH_WITH_NLOPT", {true, true, true, false, true, true}};
/// Ipopt's MUMPS linear solver keeps global state: one solve at a time.
inline constexpr BackendDescription kIpoptBackend{
    "ipopt", "HERDBENCH_WITH_IPOPT", {true, true, false, false, true, false}};
inline constexpr BackendDescription kKinsolBackend{
    "kinsol", "HERDBENCH_WITH_KINSOL", {false, true, true, false, false, false}};

/// Every backend, in the registry's order.
inline constexpr std::array<BackendDescription, 9> kAllBackends{
    kLmBackend,    kLmAdaptiveBackend, kCeresTinyBackend,
    kCeresBackend, kNloptSlsqpBackend, kNloptLsqBackend,
    kIpoptBackend, kKinsolBackend,     kEigenHybridBackend};

}  // namespace herdbench
