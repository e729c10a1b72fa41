#pragma once

#include <vector>

#include <Eigen/Core>

#include "solvers/qp/dense_qp.h"

namespace herdbench {

/// Dense dual active-set method of Goldfarb and Idnani (1983) for DenseQp,
/// registry name "active-set". Starts from the unconstrained minimum
/// x = -H^{-1} g and adds the most violated constraint at each step, keeping
/// dual feasibility, with the factorisation J = L^{-T} Q of the active set
/// updated by Givens rotations. Needs no starting point and no library
/// besides Eigen; allocation-free after the first solve of a given size.
/// Returns multipliers. Infeasibility is detected (kInfeasible); the
/// iteration limit is 10 (n + m) constraint additions and drops.
class GoldfarbIdnaniQpSolver final : public DenseQpSolver {
 public:
  GoldfarbIdnaniQpSolver() = default;
  std::string_view name() const override { return "active-set"; }
  void Solve(const DenseQp& qp, QpSolution* solution) noexcept override;

 private:
  Eigen::MatrixXd J_;  // n x n
  Eigen::MatrixXd R_;  // n x n upper triangular (first q columns used)
  Eigen::VectorXd d_, z_, r_, u_, np_, s_, x_old_, u_old_;
  Eigen::VectorXd x_;
  std::vector<int> active_, active_old_;
  std::vector<char> is_active_;
};

}  // namespace herdbench
