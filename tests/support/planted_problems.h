#pragma once

// Seeded test problems with a root known by construction, plus the
// pathological ones every root-solver backend must survive (singular and
// near-singular Jacobians, failing evaluations, no root at all).
//
// Every generator takes an explicit seed and uses its own std::mt19937; no
// global random state. Evaluate never allocates (all scratch is allocated in
// the constructor), so the problems can be used in allocation tests.

#include <Eigen/Core>
#include <cstdint>

#include <herdbench/solvers/residual_function.h>

namespace herdbench::testing {

/// h(u) = A u + c tanh(B u) - b with b = A u* + c tanh(B u*), so the planted
/// u* is a root. m x n with 1 <= m <= n (square or wide).
///
/// A = [2 I_m | 0] + 0.5 G / sqrt(n) and B = G' / sqrt(n) (G, G' standard
/// normal), c = 0.3: sigma_min(A) >= ~1 and ||c diag(tanh') B|| <= ~0.6, so
/// J = A + c diag(1 - tanh^2(B u)) B has full row rank everywhere
/// (sigma_min(J) >= ~0.4) and, for square systems, u* is the only root.
class PlantedProblem final : public ResidualFunction {
 public:
  PlantedProblem(int num_equations, int num_unknowns, std::uint32_t seed,
                 double c = 0.3);

  int num_unknowns() const override { return static_cast<int>(root_.size()); }
  int num_equations() const override { return static_cast<int>(b_.size()); }
  bool Evaluate(const double* u, double* h, double* J) override;

  /// The planted root u*.
  const Eigen::VectorXd& root() const { return root_; }
  /// u* + distance * d for a seeded random unit direction d.
  Eigen::VectorXd StartAtDistance(double distance, std::uint32_t seed) const;
  /// Moves the root to u* + delta (b is recomputed): a drifting problem for
  /// warm-started sequences.
  void MoveRoot(const Eigen::Ref<const Eigen::VectorXd>& delta);

 private:
  Eigen::MatrixXd A_, B_;
  Eigen::VectorXd b_, root_;
  double c_;
  Eigen::VectorXd bu_;  // scratch: B u, then tanh(B u)
};

/// A square system whose Jacobian is exactly singular at its root u*:
/// with w = u - u*, h_1 = w_1^2 and h_i = (A w)_i + c tanh((B w))_i for
/// i >= 2 (A, B as in PlantedProblem). Row 1 of J is 2 w_1 e_1^T, zero at the
/// root; Newton-type methods converge only linearly on w_1.
class SingularAtRootProblem final : public ResidualFunction {
 public:
  SingularAtRootProblem(int n, std::uint32_t seed);
  int num_unknowns() const override { return static_cast<int>(root_.size()); }
  int num_equations() const override { return static_cast<int>(root_.size()); }
  bool Evaluate(const double* u, double* h, double* J) override;
  const Eigen::VectorXd& root() const { return root_; }
  Eigen::VectorXd StartAtDistance(double distance, std::uint32_t seed) const;

 private:
  PlantedProblem inner_;  // planted at 0, evaluated at w = u - u*
  Eigen::VectorXd root_, w_;
};

/// A square, nearly singular system: h(u) = M w + q (w .* w), w = u - u*,
/// M = Q diag(s) R^T with random orthogonal Q, R and singular values s
/// log-spaced from 1 down to 1 / condition (default 1e10), q = 0.05.
class NearSingularProblem final : public ResidualFunction {
 public:
  NearSingularProblem(int n, std::uint32_t seed, double condition = 1e10);
  int num_unknowns() const override { return static_cast<int>(root_.size()); }
  int num_equations() const override { return static_cast<int>(root_.size()); }
  bool Evaluate(const double* u, double* h, double* J) override;
  const Eigen::VectorXd& root() const { return root_; }
  Eigen::VectorXd StartAtDistance(double distance, std::uint32_t seed) const;

 private:
  Eigen::MatrixXd M_;
  Eigen::VectorXd root_, w_;
  double q_ = 0.05;
};

/// A PlantedProblem whose evaluations fail from the `fail_from_call`-th call
/// on (1 = every call, 3 = the first two succeed). kNaN: Evaluate returns true
/// with NaN in h (and J); kReturnFalse: Evaluate returns false and leaves h
/// and J untouched; kThrow: Evaluate throws std::runtime_error.
class FailingProblem final : public ResidualFunction {
 public:
  enum class Mode { kNaN, kReturnFalse, kThrow };
  FailingProblem(int num_equations, int num_unknowns, std::uint32_t seed,
                 Mode mode, int fail_from_call = 1);
  int num_unknowns() const override { return inner_.num_unknowns(); }
  int num_equations() const override { return inner_.num_equations(); }
  bool Evaluate(const double* u, double* h, double* J) override;

  const PlantedProblem& planted() const { return inner_; }
  int calls() const { return calls_; }
  void ResetCalls() { calls_ = 0; }

 private:
  PlantedProblem inner_;
  Mode mode_;
  int fail_from_call_;
  int calls_ = 0;
};

/// No root anywhere: h_i(u) = u_i^2 + 1 >= 1 (square; J = 2 diag(u)).
class UnreachableRootProblem final : public ResidualFunction {
 public:
  explicit UnreachableRootProblem(int n) : n_(n) {}
  int num_unknowns() const override { return n_; }
  int num_equations() const override { return n_; }
  bool Evaluate(const double* u, double* h, double* J) override;
  /// A seeded start with entries in [0.5, 2] (away from J's singular u = 0).
  Eigen::VectorXd Start(std::uint32_t seed) const;

 private:
  int n_;
};

}  // namespace herdbench::testing
