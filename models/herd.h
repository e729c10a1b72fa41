#pragma once

#include <vector>

#include <herdbench/models/dimension.h>
#include <herdbench/models/evader_parameters.h>

namespace herdbench {

/// A heterogeneous herd: m evaders, each with its own model and parameters,
/// reacting to n herders. x = [p_1; ...; p_m] (kDim*m), u = [h_1; ...; h_n]
/// (kDim*n), d_ij = p_j - h_i.
///
/// EvaluateAnalytic computes f(x, u) and the exact Jacobians in one pass:
///   d f_j / d h_i = -B_ij,  d f_j / d p_j = sum_i B_ij,  d f_j / d p_k = 0
/// with, for d = d_ij and r = |d|,
///   inverse:      B = gamma (I / r^3 - 3 d d^T / r^5)
///   exponential:  B = g exp(-r^2/sigma^2) (I - 2 d d^T / sigma^2)
/// where g is alpha or beta*alpha by the scared switch evaluated at (x, u)
/// and held constant (docs/mathematics.md §2).
class Herd {
 public:
  Herd() = default;
  explicit Herd(std::vector<EvaderParameters> evaders);

  int num_evaders() const { return static_cast<int>(evaders_.size()); }
  const EvaderParameters& evader(int j) const { return evaders_[j]; }
  const std::vector<EvaderParameters>& evaders() const { return evaders_; }

  /// Scared switch of every evader at (x, u) into flags[0..m).
  void ScaredFlags(const double* x, const double* u, int num_herders,
                   bool* flags) const;

  /// f(x, u) into f (kDim*m); the switch evaluated at (x, u).
  void Velocities(const double* x, const double* u, int num_herders,
                  double* f) const;

  /// f and, when non-null, dfdu (kDim*m x kDim*n) and dfdx (kDim*m x kDim*m),
  /// both column-major with leading dimension kDim*m. Returns false when any
  /// output is non-finite (a herder on top of an inverse evader).
  bool EvaluateAnalytic(const double* x, const double* u, int num_herders,
                        double* f, double* dfdu, double* dfdx) const;

 private:
  std::vector<EvaderParameters> evaders_;
};

}  // namespace herdbench
