#pragma once

#include <Eigen/Core>
#include <memory>

#include <herdbench/models/herd.h>
#include <herdbench/models/herd_evaluator.h>
#include <herdbench/models/reference.h>

namespace herdbench {

/// The herding problem (docs/mathematics.md §3) for one herd model, n
/// herders, a reference and a gain K_f (times the identity):
///   f*(x, t) = dx*/dt - K_f (x - x*(t))
///   h(x, u, t) = f(x, u) - f*(x, t)
///   J_u = df/du,   J_x = df/dx + K_f I,   dh/dt|_(x,u) = -d2x*/dt2 - K_f dx*/dt
///
/// Usage per control sample: SetSample(x_k, t_k) caches the reference and f*,
/// then Evaluate(u, ...) any number of times. Holds evaluation scratch: not
/// thread safe, one instance per controller. Copies and moves are
/// independent problems (the herd lives in the evaluator; the immutable
/// reference is shared).
class HerdingProblem {
 public:
  /// Throws std::invalid_argument when sizes disagree, K_f <= 0, or the
  /// Jacobian method is unavailable.
  HerdingProblem(Herd herd, int num_herders,
                 std::shared_ptr<const Reference> reference, double k_f,
                 JacobianMethod method = JacobianMethod::kAnalytic);

  int num_evaders() const { return evaluator_.num_evaders(); }
  int num_herders() const { return num_herders_; }
  int state_size() const { return kDim * num_evaders(); }
  int action_size() const { return kDim * num_herders_; }
  double k_f() const { return k_f_; }
  const Herd& herd() const { return evaluator_.herd(); }
  const Reference& reference() const { return *reference_; }
  JacobianMethod jacobian_method() const { return evaluator_.method(); }

  /// Fixes (x, t) for the following evaluations.
  void SetSample(const Eigen::Ref<const Eigen::VectorXd>& x, double t);
  const Eigen::VectorXd& x() const { return x_; }
  double t() const { return t_; }
  const Eigen::VectorXd& reference_position() const { return ref_pos_; }
  const Eigen::VectorXd& desired_velocity() const { return f_star_; }
  /// dh/dt at fixed (x, u): -d2x*/dt2 - K_f dx*/dt (zero for static references).
  const Eigen::VectorXd& residual_time_derivative() const { return dh_dt_; }

  /// At the current sample: h (required), optionally J_u (column-major
  /// 2m x 2n), J_x (2m x 2m) and the model velocity f(x, u) (2m). Returns
  /// false when a result is not finite.
  bool Evaluate(const double* u, double* h, double* J_u = nullptr,
                double* J_x = nullptr, double* f = nullptr);

 private:
  int num_herders_;
  std::shared_ptr<const Reference> reference_;
  double k_f_;
  HerdEvaluator evaluator_;
  double t_ = 0.0;
  Eigen::VectorXd x_, ref_pos_, ref_vel_, ref_acc_, f_star_, dh_dt_, f_work_;
};

}  // namespace herdbench
