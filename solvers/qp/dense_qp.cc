#include <herdbench/solvers/qp/dense_qp.h>

#include <stdexcept>
#include <string>

#include <herdbench/solvers/qp/goldfarb_idnani_qp.h>
#include <herdbench/solvers/qp/qp_backend_factories.h>

namespace herdbench {

bool DenseQp::IsWellFormed() const {
  const int n = num_variables();
  const int m = num_constraints();
  return n > 0 && H.rows() == n && H.cols() == n && A.rows() == m &&
         (m == 0 || A.cols() == n) && H.allFinite() && g.allFinite() &&
         A.allFinite() && b.allFinite();
}

void DenseQp::Resize(int n, int m) {
  if (H.rows() != n || H.cols() != n) H.resize(n, n);
  if (g.size() != n) g.resize(n);
  if (A.rows() != m || A.cols() != n) A.resize(m, n);
  if (b.size() != m) b.resize(m);
}

std::string_view QpStatusName(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kIterationLimit:
      return "iteration-limit";
    case QpStatus::kNumericalFailure:
      return "numerical-failure";
    case QpStatus::kUnavailable:
      return "unavailable";
  }
  return "unknown";
}

const std::vector<std::string>& RegisteredQpSolverNames() {
  static const std::vector<std::string> names = {"active-set", "nlopt-slsqp",
                                                 "dlib"};
  return names;
}

std::unique_ptr<DenseQpSolver> MakeQpSolver(std::string_view name) {
  if (name == "active-set") return std::make_unique<GoldfarbIdnaniQpSolver>();
  if (name == "nlopt-slsqp") return MakeNloptSlsqpQpSolver();
  if (name == "dlib") return MakeDlibQpSolver();
  return nullptr;
}

std::unique_ptr<DenseQpSolver> MakeQpSolverOrThrow(std::string_view name) {
  std::unique_ptr<DenseQpSolver> solver = MakeQpSolver(name);
  if (!solver) {
    std::string known;
    for (const std::string& n : RegisteredQpSolverNames()) {
      known += known.empty() ? n : ", " + n;
    }
    throw std::invalid_argument("unknown QP solver '" + std::string(name) +
                                "' (expected one of: " + known + ")");
  }
  if (!solver->available()) {
    throw std::invalid_argument("QP solver '" + std::string(name) +
                                "' is not available in this build (" +
                                std::string(name == "dlib"
                                                ? "HERDBENCH_WITH_DLIB"
                                                : "HERDBENCH_WITH_NLOPT") +
                                "=OFF)");
  }
  return solver;
}

int CountActiveRows(const DenseQp& qp, const Eigen::VectorXd& x) {
  int count = 0;
  for (int i = 0; i < qp.num_constraints(); ++i) {
    if (std::abs(qp.A.row(i).dot(x) - qp.b(i)) <=
        1e-9 * (1.0 + std::abs(qp.b(i))))
      ++count;
  }
  return count;
}

}  // namespace herdbench
