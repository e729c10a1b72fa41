#pragma once

#include <limits>
#include <string>
#include <utility>

#include <herdbench/solvers/qp/dense_qp.h>

namespace herdbench {

/// Stand-in for a QP backend whose library was not built in: reports
/// available() == false and every Solve returns kUnavailable.
class UnavailableQpSolver final : public DenseQpSolver {
 public:
  explicit UnavailableQpSolver(std::string name) : name_(std::move(name)) {}
  std::string_view name() const override { return name_; }
  bool available() const override { return false; }
  void Solve(const DenseQp& qp, QpSolution* solution) noexcept override {
    solution->status = QpStatus::kUnavailable;
    solution->iterations = 0;
    solution->active_constraints = 0;
    solution->x.setConstant(qp.num_variables(),
                            std::numeric_limits<double>::quiet_NaN());
    solution->lambda.resize(0);
  }

 private:
  std::string name_;
};

}  // namespace herdbench
