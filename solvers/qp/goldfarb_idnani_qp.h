#pragma once

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <herdbench/solvers/qp/dense_qp.h>

namespace herdbench {

/// Dense dual active-set method of Goldfarb and Idnani (1983) for DenseQp,
/// registry name "active-set" (docs/robotarium.md).
///
/// Starts from the unconstrained minimum x = -H^{-1} g, which is dual
/// feasible, and repeatedly adds the most violated constraint, dropping
/// active ones whose multiplier would turn negative, so every iterate is the
/// optimum of the QP restricted to its active set. The active set is
/// represented by J = L^{-T} Q and the upper-triangular R with
/// J^T N_active = [R; 0] (H = L L^T), both updated by Givens rotations.
/// Needs no starting point and no library besides Eigen; allocation-free
/// after the first solve of a given size. Returns multipliers. Proves
/// infeasibility (kInfeasible) when a violated constraint cannot be added;
/// stops with kIterationLimit after 10 (n + m) + 10 additions and drops.
/// A constraint counts as satisfied when
/// A_i x - b_i <= 1e-12 (1 + |b_i| + |A_i|_1) (1 + |x|_inf).
class GoldfarbIdnaniQpSolver final : public DenseQpSolver {
 public:
  GoldfarbIdnaniQpSolver() = default;
  std::string_view name() const override { return "active-set"; }
  void Solve(const DenseQp& qp, QpSolution* solution) noexcept override;

 private:
  void Resize(int n, int m);
  // Adds constraint `p` (normal in np_, d_ = J^T np_ current) at position q_.
  void AddToActiveSet(int p);
  // Removes the active constraint at position k (0 <= k < q_); the
  // multiplier vector u_ (q_ + 1 entries) shifts with it.
  void DropFromActiveSet(int k);

  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd J_;  // n x n
  Eigen::MatrixXd R_;  // n x n, upper triangular in its first q_ columns
  Eigen::VectorXd x_, d_, z_, r_, u_, np_, tol_;
  std::vector<int> active_;
  std::vector<char> is_active_;
  int n_ = -1;
  int m_ = -1;
  int q_ = 0;
};

}  // namespace herdbench
