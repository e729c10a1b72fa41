#pragma once

// What a backend is, written once, in the backend's own source file (and,
// for a backend whose library can be left out, in its no_<library>.cc
// stub): the registry, `herdbench list`, the docs' backend table, the
// wrapper-overhead benchmark and the package config all derive from these
// descriptors (solvers/builtin_backends.cc lists the built-in ones; a
// project adds its own with RegisterRootSolver, solvers/solver_registry.h).

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include <herdbench/solvers/capability.h>
#include <herdbench/solvers/direct_solver.h>

namespace herdbench {

class RootSolver;

/// One backend option, as the backend's DoSetup reads it with the
/// BackendOptions getters: enough to list and check the options.
struct OptionSpec {
  std::string_view name;  ///< e.g. "lambda"
  std::string_view type;  ///< "double", "int", "bool" or "choice"
  /// The accepted values: "[min, max]" or "a | b | c".
  std::string_view range;
  /// The default under each profile, as text ("" = not read unless given).
  std::string_view warm_start_default;
  std::string_view library_default;
  /// A valid value (the conformance of the schema is tested with it).
  std::string_view example;
};

/// A contiguous list of option specs (a pointer and a count, constexpr).
struct OptionSchema {
  const OptionSpec* specs = nullptr;
  std::size_t size = 0;
  const OptionSpec* begin() const { return specs; }
  const OptionSpec* end() const { return specs + size; }

  template <std::size_t N>
  static constexpr OptionSchema Of(const OptionSpec (&specs)[N]) {
    return {specs, N};
  }
};

/// One backend.
struct BackendDescriptor {
  std::string_view name;  ///< registry name, e.g. "lm"
  /// The library it calls, e.g. "Ceres Solver"; "" for code written here.
  std::string_view library;
  /// The CMake option that builds it in, e.g. "HERDBENCH_WITH_CERES"; ""
  /// for a backend that is always built.
  std::string_view cmake_option;
  /// What it can do; a problem that needs another capability is refused
  /// (RootSolver::CannotSolve) with RefusalReason's text.
  CapabilitySet capabilities;
  /// The library and its version, e.g. "Ceres Solver 2.1.0"; "built-in"
  /// for code written here. Null when the library is not built in.
  std::string (*version)() = nullptr;
  /// A fresh, not yet set-up solver. Null when the library is not built in:
  /// the registry then makes an UnavailableRootSolver of this descriptor.
  std::unique_ptr<RootSolver> (*make_solver)() = nullptr;
  /// The backend's options.
  OptionSchema options;
  /// The library called directly (the wrapper-overhead benchmark); null for
  /// code written here (no library to call) and when the library is not
  /// built in.
  DirectSolverFactory make_direct = nullptr;

  bool available() const { return make_solver != nullptr; }
  /// "reconfigure with -D<option>=ON"; "" for an available backend.
  std::string HowToEnable() const;
  /// version(), or "not built (<option>=OFF)".
  std::string LibraryVersion() const;
};

/// A fresh `Solver` as a RootSolver (a make_solver for a backend's class).
template <typename Solver>
std::unique_ptr<RootSolver> MakeSolverOf() {
  return std::make_unique<Solver>();
}

/// `identity` (a library backend's fields that need no library, shared with
/// its stub) completed with the factories of the built-in library.
template <typename Solver>
BackendDescriptor WithLibrary(BackendDescriptor identity,
                              std::string (*version)(),
                              DirectSolverFactory make_direct) {
  identity.version = version;
  identity.make_solver = &MakeSolverOf<Solver>;
  identity.make_direct = make_direct;
  return identity;
}

}  // namespace herdbench
