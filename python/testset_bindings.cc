// The herd-v1 test set for Python: every problem with its labels, its
// verified root and a Problem to evaluate or solve (docs/testset.md).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "bench/testset/test_problem.h"
#include "bench/testset/test_set.h"
#include "python/bindings.h"
#include "python/python_problem.h"

namespace py = pybind11;

namespace herdbench::python {
namespace {

py::list TestSetProblems(const std::string& name, std::uint64_t seed) {
  testset::TestSet set;
  {
    py::gil_scoped_release unlocked;
    set = testset::GenerateTestSet(name, seed);
  }
  py::list problems;
  for (const testset::TestProblem& p : set.problems) {
    py::dict item;
    item["id"] = p.id;
    item["index"] = p.index;
    item["model"] = testset::ToString(p.model);
    item["origin"] = testset::ToString(p.origin);
    item["distance_class"] = testset::ToString(p.distance_class);
    item["instance"] = p.instance;
    item["shape"] = p.shape();
    item["size_class"] = p.size_class();
    item["num_evaders"] = p.num_evaders();
    item["num_herders"] = p.num_herders;
    item["k_f"] = p.k_f;
    item["x"] = p.x;
    item["x_star"] = p.x_star;
    item["u0"] = p.u0;
    item["u_star"] = p.u_star;
    item["root_residual"] = p.root_residual;
    item["start_distance"] = p.start_distance;
    item["start_residual"] = p.start_residual;
    item["problem"] = PythonProblem(testset::MakeHerdingProblem(p), p.u0, p.id);
    problems.append(std::move(item));
  }
  return problems;
}

}  // namespace

void BindTestSet(py::module_& module) {
  module.def("testset_problems", &TestSetProblems, py::arg("name"),
             py::arg("seed"),
             "Every problem of the test set (name, seed), generated");
}

}  // namespace herdbench::python
