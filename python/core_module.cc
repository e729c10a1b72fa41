// herdbench._core: the C++ side of the Python module `herdbench`. Bad input
// (a scenario field, a solver option, Monte Carlo settings, an output
// folder) raises ValueError with the message the command line prints.
#include <pybind11/pybind11.h>

#include <exception>

#include "bench/listing/listing.h"
#include "python/bindings.h"
#include <herdbench/sim/build_info.h>
#include <herdbench/sim/montecarlo/monte_carlo.h>
#include <herdbench/sim/output/output_error.h>
#include <herdbench/sim/scenario/scenario_error.h>
#include <herdbench/solvers/solver_errors.h>

namespace py = pybind11;

PYBIND11_MODULE(_core, module) {
  module.doc() = "C++ side of the herdbench Python module (docs/python.md)";
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const herdbench::ScenarioError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const herdbench::OptionError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const herdbench::MonteCarloError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const herdbench::OutputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  module.def("listing_json", &herdbench::listing::ListingJson,
             "`herdbench list --json` as text");
  module.def("version", &herdbench::BuildVersion);
  module.def("commit", &herdbench::BuildCommit);
  herdbench::python::BindSimulation(module);
  herdbench::python::BindSolvers(module);
  herdbench::python::BindTestSet(module);
}
