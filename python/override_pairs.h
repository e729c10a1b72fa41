#pragma once

// Python values as the command line's text: scenario overrides (--set
// PATH=VALUE and the shorthand flags) and backend options.

#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

#include <herdbench/sim/scenario/scenario_override.h>

namespace herdbench::python {

/// `value` as --set takes it: a bool as true/false, an int in decimal, a
/// float as Python's repr (the shortest text that reads back the same), a
/// str as it is; numpy scalars through int or float. Anything else throws
/// std::invalid_argument naming `name` (ValueError in Python).
std::string ValueText(const std::string& name, pybind11::handle value);

/// The overrides in the order the command line applies them: the
/// shorthands given (not None) as controller.design, solver.name,
/// controller.integrator, controller.jacobian, then `overrides` (None or a
/// dict of dotted paths to values) in its order.
std::vector<ScenarioOverride> OverridesOf(pybind11::handle controller,
                                          pybind11::handle solver,
                                          pybind11::handle integrator,
                                          pybind11::handle jacobian,
                                          pybind11::handle overrides);

}  // namespace herdbench::python
