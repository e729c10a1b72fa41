#include "python/override_pairs.h"

#include <stdexcept>

namespace py = pybind11;

namespace herdbench::python {

std::string ValueText(const std::string& name, py::handle value) {
  if (py::isinstance<py::bool_>(value)) {
    return value.cast<bool>() ? "true" : "false";
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
    return py::repr(value).cast<std::string>();
  }
  // numpy scalars and other numbers: through float or int
  if (py::hasattr(value, "__index__")) {
    return py::repr(py::int_(py::reinterpret_borrow<py::object>(value)))
        .cast<std::string>();
  }
  if (py::hasattr(value, "__float__")) {
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(value)))
        .cast<std::string>();
  }
  throw std::invalid_argument(
      name + ": expected a number, a bool or a string, got " +
      py::type::of(value).attr("__name__").cast<std::string>());
}

std::vector<ScenarioOverride> OverridesOf(py::handle controller,
                                          py::handle solver,
                                          py::handle integrator,
                                          py::handle jacobian,
                                          py::handle overrides) {
  std::vector<ScenarioOverride> out;
  const std::pair<const char*, py::handle> shorthands[] = {
      {kControllerDesignPath, controller},
      {kSolverNamePath, solver},
      {kIntegratorPath, integrator},
      {kJacobianPath, jacobian}};
  for (const auto& [path, value] : shorthands) {
    if (value.is_none()) continue;
    const std::string text = ValueText(path, value);
    // An empty value is applied too, so validation reports it (as the
    // command line does for --solver '').
    out.push_back({path, text.empty() ? "''" : text});
  }
  if (overrides.is_none()) return out;
  if (!py::isinstance<py::dict>(overrides)) {
    throw std::invalid_argument(
        "overrides: expected a dict of dotted scenario paths to values, got " +
        py::type::of(overrides).attr("__name__").cast<std::string>());
  }
  for (const auto& [key, value] : overrides.cast<py::dict>()) {
    if (!py::isinstance<py::str>(key)) {
      throw std::invalid_argument(
          "overrides: expected dotted scenario paths as keys, got " +
          py::repr(key).cast<std::string>());
    }
    const std::string path = key.cast<std::string>();
    out.push_back({path, ValueText(path, value)});
  }
  return out;
}

}  // namespace herdbench::python
