#include <herdbench/solvers/penalized_residual.h>

#include <cmath>
#include <stdexcept>

namespace herdbench {

PenalizedResidual::PenalizedResidual(ResidualFunction& inner, double mu)
    : inner_(inner),
      m_(inner.num_equations()),
      n_(inner.num_unknowns()),
      mu_(mu),
      sqrt_mu_(std::sqrt(mu)),
      anchor_(Eigen::VectorXd::Zero(inner.num_unknowns())),
      inner_jacobian_(inner.num_equations(), inner.num_unknowns()) {
  if (!(mu >= 0) || !std::isfinite(mu)) {
    throw std::invalid_argument("penalized residual: mu must be >= 0 and finite");
  }
}

bool PenalizedResidual::Evaluate(const double* u, double* r, double* J) {
  if (!inner_.Evaluate(u, r, J != nullptr ? inner_jacobian_.data() : nullptr)) {
    return false;
  }
  const Eigen::Map<const Eigen::VectorXd> x(u, n_);
  if (r != nullptr) {
    Eigen::Map<Eigen::VectorXd>(r + m_, n_) = sqrt_mu_ * (x - anchor_);
  }
  if (J != nullptr) {
    Eigen::Map<Eigen::MatrixXd> stacked(J, m_ + n_, n_);
    stacked.topRows(m_) = inner_jacobian_;
    stacked.bottomRows(n_).setZero();
    stacked.bottomRows(n_).diagonal().setConstant(sqrt_mu_);
  }
  return true;
}

void JudgeOnTheResidualAlone(SolveReport& report, double h_norm,
                             double tolerance) {
  report.residual_norm = h_norm;
  if (h_norm <= tolerance) {
    report.status = SolveStatus::kConverged;
  } else if (report.status == SolveStatus::kConverged) {
    report.status = SolveStatus::kStalled;
  }
}

}  // namespace herdbench
