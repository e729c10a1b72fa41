#pragma once

#include <Eigen/Core>

#include <herdbench/solvers/residual_function.h>
#include <herdbench/solvers/solve_report.h>

namespace herdbench {

/// The tall residual of a root solve regularised towards an anchor a:
///
///   r(u) = [ h(u) ; sqrt(mu) (u - a) ]   (m + n equations, n unknowns),
///   dr/du = [ J ; sqrt(mu) I ],
///
/// whose least-squares minimiser trades ||h|| against the distance from a
/// (a Tikhonov / proximal term). Only backends with tall_systems take it;
/// for mu -> 0 its minimiser tends to the root of h nearest the path the
/// solver takes from a, and for mu > 0 it is generally not a root: callers
/// judge convergence on ||h|| alone (the implicit controller does).
///
/// Evaluate forwards to h (one call) and never allocates; it returns false
/// exactly when h's Evaluate does.
class PenalizedResidual final : public ResidualFunction {
 public:
  /// `inner` outlives this object; mu >= 0 (std::invalid_argument else).
  PenalizedResidual(ResidualFunction& inner, double mu);
  int num_unknowns() const override { return n_; }
  int num_equations() const override { return m_ + n_; }
  bool JacobianComesWithResidual() const override {
    return inner_.JacobianComesWithResidual();
  }
  bool Evaluate(const double* u, double* r, double* J) override;

  /// The anchor a (n entries) of the next evaluations.
  void SetAnchor(const Eigen::Ref<const Eigen::VectorXd>& anchor) {
    anchor_ = anchor;
  }
  const Eigen::VectorXd& anchor() const { return anchor_; }
  double mu() const { return mu_; }

 private:
  ResidualFunction& inner_;
  int m_, n_;
  double mu_, sqrt_mu_;
  Eigen::VectorXd anchor_;
  Eigen::MatrixXd inner_jacobian_;  // m x n, h's J before stacking
};

/// The verdict of a penalised solve on h alone: residual_norm becomes
/// `h_norm` (||h|| at the returned point; NaN or infinity when it could not
/// be evaluated) and the status kConverged when h_norm <= tolerance; a
/// solve the library called converged that is no root becomes kStalled
/// (it ended on the penalty's compromise). Other statuses stay.
void JudgeOnTheResidualAlone(SolveReport& report, double h_norm,
                             double tolerance);

}  // namespace herdbench
