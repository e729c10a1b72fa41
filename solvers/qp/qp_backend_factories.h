#pragma once

#include <memory>

#include <herdbench/solvers/qp/dense_qp.h>

namespace herdbench {

/// Factories of the optional QP backends. When the backend's library is off
/// (HERDBENCH_WITH_NLOPT / HERDBENCH_WITH_DLIB), its no_*_qp.cc stub defines
/// the same factory returning a solver with available() == false.
std::unique_ptr<DenseQpSolver> MakeNloptSlsqpQpSolver();  // "nlopt-slsqp"
std::unique_ptr<DenseQpSolver> MakeDlibQpSolver();        // "dlib"

}  // namespace herdbench
