#pragma once

#include <vector>

#include <herdbench/models/herd.h>
#include <herdbench/models/jacobian_method.h>

namespace herdbench {

/// Evaluates f(x, u) and the Jacobians df/du, df/dx of a herd by one
/// JacobianMethod, with scratch buffers sized once (no allocation per call).
/// Whatever the method, the exponential model's scared switch is evaluated
/// at (x, u) and held fixed while differentiating (docs/mathematics.md §2),
/// so the three methods agree on both sides of the switch boundary.
///
/// The evaluator holds its own copy of the herd (a few parameters per
/// evader), so copies and moves of it, and of the HerdingProblem that
/// contains one, are self-contained.
///
/// Not thread safe (scratch); use one evaluator per thread.
class HerdEvaluator {
 public:
  /// Throws std::invalid_argument for an unavailable method.
  HerdEvaluator(Herd herd, int num_herders, JacobianMethod method);

  int num_evaders() const { return herd_.num_evaders(); }
  int num_herders() const { return num_herders_; }
  JacobianMethod method() const { return method_; }
  const Herd& herd() const { return herd_; }

  /// x: kDim*m, u: kDim*n. f (kDim*m) is required; dfdu (kDim*m x kDim*n)
  /// and dfdx (kDim*m x kDim*m) are optional, column-major, leading dimension
  /// kDim*m. Returns false when an output is not finite.
  bool Evaluate(const double* x, const double* u, double* f, double* dfdu,
                double* dfdx);

 private:
  bool EvaluateCentralDifference(const double* x, const double* u, double* f,
                                 double* dfdu, double* dfdx);
  bool EvaluateAutoDiff(const double* x, const double* u, double* f,
                        double* dfdu, double* dfdx);
  /// f with the switch frozen to flags_ (for perturbed points).
  void FrozenVelocities(const double* x, const double* u, double* f) const;

  Herd herd_;
  int num_herders_;
  JacobianMethod method_;
  std::vector<char> flags_;  // scared switch at the base point (0/1)
  std::vector<double> x_work_, u_work_, f_plus_, f_minus_;
};

}  // namespace herdbench
