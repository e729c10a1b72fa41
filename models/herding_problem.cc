#include <herdbench/models/herding_problem.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace herdbench {

HerdingProblem::HerdingProblem(Herd herd, int num_herders,
                               std::shared_ptr<const Reference> reference,
                               double k_f, JacobianMethod method)
    : num_herders_(num_herders),
      reference_(std::move(reference)),
      k_f_(k_f),
      evaluator_(std::move(herd), num_herders, method) {
  if (num_evaders() < 1) {
    throw std::invalid_argument("herding problem: at least one evader needed");
  }
  if (num_herders_ < 1) {
    throw std::invalid_argument("herding problem: at least one herder needed");
  }
  if (!reference_ || reference_->num_evaders() != num_evaders()) {
    throw std::invalid_argument(
        "herding problem: the reference must give one target per evader (" +
        std::to_string(num_evaders()) + ")");
  }
  if (!(k_f_ > 0)) {
    throw std::invalid_argument("herding problem: K_f must be > 0");
  }
  const int s = state_size();
  x_ = Eigen::VectorXd::Zero(s);
  ref_pos_ = ref_vel_ = ref_acc_ = f_star_ = dh_dt_ = f_work_ = x_;
}

void HerdingProblem::SetSample(const Eigen::Ref<const Eigen::VectorXd>& x,
                               double t) {
  x_ = x;
  t_ = t;
  reference_->Evaluate(t, ref_pos_.data(), ref_vel_.data(), ref_acc_.data());
  f_star_ = ref_vel_ - k_f_ * (x_ - ref_pos_);
  dh_dt_ = -ref_acc_ - k_f_ * ref_vel_;
}

bool HerdingProblem::Evaluate(const double* u, double* h, double* J_u,
                              double* J_x, double* f) {
  double* fv = f != nullptr ? f : f_work_.data();
  const bool ok = evaluator_.Evaluate(x_.data(), u, fv, J_u, J_x);
  const int s = state_size();
  for (int r = 0; r < s; ++r) h[r] = fv[r] - f_star_[r];
  if (J_x != nullptr) {
    for (int r = 0; r < s; ++r) J_x[r * s + r] += k_f_;
  }
  return ok;
}

}  // namespace herdbench
