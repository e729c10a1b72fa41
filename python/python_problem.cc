#include "python/python_problem.h"

#include <stdexcept>
#include <utility>

namespace herdbench::python {

PythonProblem::PythonProblem(std::unique_ptr<HerdingProblem> problem,
                             Eigen::VectorXd u0, std::string origin)
    : problem_(std::move(problem)),
      u0_(std::move(u0)),
      origin_(std::move(origin)) {}

void PythonProblem::CheckAction(const Eigen::Ref<const Eigen::VectorXd>& u,
                                const char* what) const {
  if (u.size() != num_unknowns()) {
    throw std::invalid_argument(
        std::string(what) + ": expected " + std::to_string(num_unknowns()) +
        " herder coordinates (2n, x and y of each herder), got " +
        std::to_string(u.size()));
  }
}

Eigen::VectorXd PythonProblem::Residual(
    const Eigen::Ref<const Eigen::VectorXd>& u) {
  CheckAction(u, "u");
  Eigen::VectorXd h(num_equations());
  if (!problem_->Evaluate(u.data(), h.data())) {
    throw std::domain_error("the residual is not finite at this u");
  }
  return h;
}

Eigen::MatrixXd PythonProblem::Jacobian(
    const Eigen::Ref<const Eigen::VectorXd>& u) {
  CheckAction(u, "u");
  Eigen::VectorXd h(num_equations());
  Eigen::MatrixXd J(num_equations(), num_unknowns());
  if (!problem_->Evaluate(u.data(), h.data(), J.data())) {
    throw std::domain_error("the Jacobian is not finite at this u");
  }
  return J;
}

}  // namespace herdbench::python
