#include <herdbench/solvers/qp/goldfarb_idnani_qp.h>

#include <cmath>
#include <limits>

namespace herdbench {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Givens rotation (c, s) with c a + s b = hypot(a, b), -s a + c b = 0.
struct Givens {
  double c = 1.0;
  double s = 0.0;
  double h = 0.0;
};

Givens MakeGivens(double a, double b) {
  Givens g;
  g.h = std::hypot(a, b);
  if (g.h > 0.0) {
    g.c = a / g.h;
    g.s = b / g.h;
  }
  return g;
}

// Columns (i, j) of M <- (c M_i + s M_j, -s M_i + c M_j).
void RotateColumns(const Givens& g, int i, int j, Eigen::MatrixXd* m) {
  const int rows = static_cast<int>(m->rows());
  double* ci = m->col(i).data();
  double* cj = m->col(j).data();
  for (int r = 0; r < rows; ++r) {
    const double a = ci[r];
    const double b = cj[r];
    ci[r] = g.c * a + g.s * b;
    cj[r] = -g.s * a + g.c * b;
  }
}

}  // namespace

void GoldfarbIdnaniQpSolver::Resize(int n, int m) {
  if (n == n_ && m == m_) return;
  n_ = n;
  m_ = m;
  J_.resize(n, n);
  R_.resize(n, n);
  x_.resize(n);
  d_.resize(n);
  z_.resize(n);
  r_.resize(n);
  u_.resize(n + 1);
  np_.resize(n);
  tol_.resize(m);
  active_.assign(static_cast<size_t>(n), -1);
  is_active_.assign(static_cast<size_t>(m), 0);
}

void GoldfarbIdnaniQpSolver::AddToActiveSet(int p) {
  // Rotate d_ = J^T n_p so that its entries below q_ vanish; J follows.
  for (int j = n_ - 1; j > q_; --j) {
    if (d_(j) == 0.0) continue;
    const Givens g = MakeGivens(d_(j - 1), d_(j));
    d_(j - 1) = g.h;
    d_(j) = 0.0;
    RotateColumns(g, j - 1, j, &J_);
  }
  R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
  active_[static_cast<size_t>(q_)] = p;
  is_active_[static_cast<size_t>(p)] = 1;
  ++q_;
}

void GoldfarbIdnaniQpSolver::DropFromActiveSet(int k) {
  is_active_[static_cast<size_t>(active_[static_cast<size_t>(k)])] = 0;
  for (int j = k; j + 1 < q_; ++j) {
    active_[static_cast<size_t>(j)] = active_[static_cast<size_t>(j + 1)];
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
  }
  // u_ holds q_ active multipliers and the candidate's at position q_.
  for (int j = k; j < q_; ++j) u_(j) = u_(j + 1);
  // Columns k..q_-2 of R now have one sub-diagonal entry each: rotate rows.
  for (int j = k; j + 1 < q_; ++j) {
    const Givens g = MakeGivens(R_(j, j), R_(j + 1, j));
    R_(j, j) = g.h;
    R_(j + 1, j) = 0.0;
    for (int col = j + 1; col + 1 < q_; ++col) {
      const double a = R_(j, col);
      const double b = R_(j + 1, col);
      R_(j, col) = g.c * a + g.s * b;
      R_(j + 1, col) = -g.s * a + g.c * b;
    }
    RotateColumns(g, j, j + 1, &J_);
  }
  --q_;
}

void GoldfarbIdnaniQpSolver::Solve(const DenseQp& qp,
                                   QpSolution* solution) noexcept {
  QpSolution& out = *solution;
  const int n = qp.num_variables();
  const int m = qp.num_constraints();
  out.iterations = 0;
  out.active_constraints = 0;
  out.x.resize(n);
  out.lambda.resize(m);
  out.lambda.setZero();
  if (!qp.IsWellFormed()) {
    out.status = QpStatus::kNumericalFailure;
    out.x.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  Resize(n, m);
  llt_.compute(qp.H);
  if (llt_.info() != Eigen::Success) {
    out.status = QpStatus::kNumericalFailure;
    out.x.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  // J = L^{-T}; x = -H^{-1} g, the unconstrained minimum.
  J_.setIdentity();
  llt_.matrixU().solveInPlace(J_);
  x_ = -qp.g;
  llt_.solveInPlace(x_);
  q_ = 0;
  std::fill(is_active_.begin(), is_active_.end(), 0);
  for (int i = 0; i < m; ++i) {
    tol_(i) = 1e-12 * (1.0 + std::abs(qp.b(i)) + qp.A.row(i).lpNorm<1>());
  }

  const int max_steps = 10 * (n + m) + 10;
  int steps = 0;
  while (true) {
    // Step 1: the most violated inactive constraint.
    const double x_scale = x_.lpNorm<Eigen::Infinity>();
    int p = -1;
    double worst = 0.0;
    for (int i = 0; i < m; ++i) {
      if (is_active_[static_cast<size_t>(i)]) continue;
      const double violation = qp.A.row(i).dot(x_) - qp.b(i);
      if (violation > tol_(i) * (1.0 + x_scale) && violation > worst) {
        worst = violation;
        p = i;
      }
    }
    if (p < 0) {
      out.status = QpStatus::kOptimal;
      break;
    }
    np_ = -qp.A.row(p).transpose();  // constraint n_p^T x >= -b_p
    u_(q_) = 0.0;

    // Step 2: move towards satisfying constraint p.
    bool added = false;
    while (!added) {
      if (++steps > max_steps) {
        out.status = QpStatus::kIterationLimit;
        break;
      }
      d_.noalias() = J_.transpose() * np_;
      const int free_dims = n - q_;
      const double d_free2 = d_.tail(free_dims).squaredNorm();
      const bool dependent =
          free_dims == 0 || d_free2 <= 1e-24 * d_.squaredNorm();
      if (!dependent)
        z_.noalias() = J_.rightCols(free_dims) * d_.tail(free_dims);
      if (q_ > 0) {
        r_.head(q_) =
            R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solve(
                d_.head(q_));
      }
      // Partial step: the first active multiplier to reach zero.
      double t1 = kInf;
      int k = -1;
      for (int j = 0; j < q_; ++j) {
        if (r_(j) > 0.0) {
          const double t = u_(j) / r_(j);
          if (t < t1) {
            t1 = t;
            k = j;
          }
        }
      }
      // Full step: the one that makes constraint p active.
      double t2 = kInf;
      if (!dependent) {
        const double slack = qp.b(p) - qp.A.row(p).dot(x_);  // < 0: violated
        t2 = std::max(0.0, -slack / d_free2);
      }
      if (t1 == kInf && t2 == kInf) {
        out.status = QpStatus::kInfeasible;
        break;
      }
      if (t2 == kInf) {
        // Dual step only; constraint k leaves the active set.
        u_.head(q_) -= t1 * r_.head(q_);
        u_(q_) += t1;
        u_(k) = 0.0;
        DropFromActiveSet(k);
        continue;
      }
      const double t = std::min(t1, t2);
      x_ += t * z_;
      u_.head(q_) -= t * r_.head(q_);
      u_(q_) += t;
      if (t2 <= t1) {
        AddToActiveSet(p);
        added = true;
      } else {
        u_(k) = 0.0;
        DropFromActiveSet(k);
      }
    }
    if (!added) break;
  }
  out.iterations = steps;
  out.x = x_;
  for (int j = 0; j < q_; ++j) {
    const double u = std::max(0.0, u_(j));
    out.lambda(active_[static_cast<size_t>(j)]) = u;
    if (u > 0.0) ++out.active_constraints;
  }
}

}  // namespace herdbench
