#pragma once

// The backends a program can run: the built-in ones
// (solvers/builtin_backends.cc), then those a project registers itself with
// RegisterRootSolver, in registration order.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/root_solver.h>

namespace herdbench {

/// Adds a backend to this process's registry, after the built-in ones, so
/// that MakeRootSolver, RegisteredSolverNames, `herdbench list` and the
/// conformance suite find it. The descriptor is copied (its strings and
/// option schema must outlive the program: string literals, static
/// arrays). Call it from main or a static initialiser, before solvers are
/// listed or made; calls are serialised by a mutex. Throws
/// std::invalid_argument for an empty name, a null make_solver or a name
/// already registered.
void RegisterRootSolver(const BackendDescriptor& descriptor);

/// Every backend, in a stable order: the built-in ones whether or not their
/// library was built in (stubs report available() == false), then the
/// registered ones.
std::vector<const BackendDescriptor*> RegisteredBackends();

/// The descriptor of `name`; nullptr for an unknown name.
const BackendDescriptor* FindBackend(std::string_view name);

/// The names of RegisteredBackends(), in its order. The reference stays
/// valid; a later RegisterRootSolver appends to it.
const std::vector<std::string>& RegisteredSolverNames();

/// Creates a fresh, not yet set-up solver; nullptr for an unknown name.
std::unique_ptr<RootSolver> MakeRootSolver(std::string_view name);

/// Creates the solver or throws std::invalid_argument listing the known names.
std::unique_ptr<RootSolver> MakeRootSolverOrThrow(std::string_view name);

}  // namespace herdbench
