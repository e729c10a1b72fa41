#pragma once

#include <vector>

#include <herdbench/solvers/backend_descriptor.h>

namespace herdbench {

/// The backends of this library, in the registry's order: the one list
/// (solvers/builtin_backends.cc). Each descriptor is defined by its
/// backend's source file or, when its library is not built in, by the
/// backend's no_<library>.cc stub.
const std::vector<const BackendDescriptor*>& BuiltInBackends();

}  // namespace herdbench
