#pragma once

// The pieces of the Python extension herdbench._core (python/core_module.cc
// assembles them). Each registers its functions on the module; the pure
// Python package herdbench (python/herdbench/__init__.py) wraps them in
// the documented API (docs/python.md).

#include <pybind11/pybind11.h>

namespace herdbench::python {

/// simulate and montecarlo: runs into a folder, read back by the package.
void BindSimulation(pybind11::module_& module);

/// The backends: the listing, Problem and solve.
void BindSolvers(pybind11::module_& module);

/// The herd-v1 test set's problems.
void BindTestSet(pybind11::module_& module);

}  // namespace herdbench::python
