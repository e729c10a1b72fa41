// direct/nlopt-slsqp and direct/nlopt-lsq: NLopt 2.7 through its C API (no
// exceptions to catch), configured as solvers/nlopt_slsqp_root_solver.cc and
// solvers/nlopt_lsq_root_solver.cc under the warm-start profile with their
// default backend options: LD_SLSQP, xtol_abs = step_tolerance, no
// evaluation budget, no time limit, bounds u_k +- 1 set before each solve,
// and the backends' callback tests (nlopt_internal::CallbackTests, shared
// with them): NLopt has neither the residual test ||h||_2 <= tol nor an
// iteration budget, so the callback force-stops the solve at the first
// point that passes the test or at the gradient evaluation of iterate k_max
// (plus the backends' guard against a line search that never completes an
// iteration). Iterations are gradient evaluations after the first, as in
// the backends; u is the point the tests stopped at, else NLopt's x.

#include "solvers/nlopt_lsq_root_solver.h"
#include "solvers/nlopt_slsqp_root_solver.h"

#include <nlopt.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "solvers/nlopt_slsqp_root_solver.h"  // nlopt_internal::CallbackTests

namespace herdbench {

namespace {

/// Owns an nlopt_opt; the derived classes add the objective and constraints.
class DirectNlopt : public DirectSolver {
 public:
  DirectNlopt(const DirectResidual& residual, const CommonOptions& common)
      : DirectSolver(residual),
        opt_(nlopt_create(NLOPT_LD_SLSQP, residual.num_unknowns)),
        x_(residual.num_unknowns),
        J_(residual.num_equations, residual.num_unknowns) {
    if (opt_ == nullptr) throw std::runtime_error("nlopt_create failed");
    if (common.step_tolerance > 0) {
      Check(nlopt_set_xtol_abs1(opt_, common.step_tolerance), "xtol_abs");
    }
    tests_.Setup(residual.num_unknowns, common.residual_tolerance,
                 common.max_iterations);
  }
  ~DirectNlopt() override { nlopt_destroy(opt_); }

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    tests_.Begin();
    BeginSolve(u);
    Eigen::Map<Eigen::VectorXd>(x_.data(), u.size()) = u;
    double f = 0.0;
    nlopt_optimize(opt_, x_.data(), &f);
    if (tests_.residual_reached() || tests_.budget_reached() ||
        tests_.looping()) {
      u = tests_.stop_point();
    } else {
      u = Eigen::Map<const Eigen::VectorXd>(x_.data(), u.size());
    }
    report.iterations = tests_.iterations();
  }

 protected:
  /// Per-solve data the objective needs (the anchor of `nlopt-slsqp`).
  virtual void BeginSolve(const Eigen::Ref<Eigen::VectorXd>&) {}

  static void Check(nlopt_result result, const char* what) {
    if (result < 0) throw std::runtime_error(std::string("nlopt: ") + what);
  }

  /// The callback tests after an evaluation at x with residual h.
  void Test(const double* x, const double* h, bool with_gradient) {
    const double h_norm =
        Eigen::Map<const Eigen::VectorXd>(h, residual_.num_equations).norm();
    if (tests_.Check(x, h_norm, with_gradient)) nlopt_force_stop(opt_);
  }

  nlopt_opt opt_;
  std::vector<double> x_;
  Eigen::MatrixXd J_;  // column-major m x n scratch
  nlopt_internal::CallbackTests tests_;
};

// ---- nlopt-slsqp: min 1/2 ||u - u_k||^2 s.t. h(u) = 0 ---------------------
// Equality tolerance residual_tolerance / sqrt(m) per component.

class DirectNloptSlsqp final : public DirectNlopt {
 public:
  DirectNloptSlsqp(const DirectResidual& residual, const CommonOptions& common)
      : DirectNlopt(residual, common), anchor_(residual.num_unknowns) {
    const int m = residual.num_equations;
    Check(nlopt_set_min_objective(opt_, &Objective, this), "objective");
    const std::vector<double> tol(
        m, common.residual_tolerance / std::sqrt(double(m)));
    Check(
        nlopt_add_equality_mconstraint(opt_, m, &Constraints, this, tol.data()),
        "constraints");
  }

 private:
  void BeginSolve(const Eigen::Ref<Eigen::VectorXd>& u) override {
    anchor_ = u;
  }

  static double Objective(unsigned n, const double* x, double* grad,
                          void* data) {
    const auto* self = static_cast<const DirectNloptSlsqp*>(data);
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    if (grad != nullptr) {
      Eigen::Map<Eigen::VectorXd>(grad, n) = xv - self->anchor_;
    }
    return 0.5 * (xv - self->anchor_).squaredNorm();
  }

  static void Constraints(unsigned m, double* result, unsigned n,
                          const double* x, double* grad, void* data) {
    auto* self = static_cast<DirectNloptSlsqp*>(data);
    double* J = grad != nullptr ? self->J_.data() : nullptr;
    if (!self->residual_(x, result, J)) {
      nlopt_force_stop(self->opt_);
      for (unsigned i = 0; i < m; ++i) result[i] = HUGE_VAL;
      return;
    }
    self->Test(x, result, grad != nullptr);
    // NLopt's row-major m x n gradient is the column-major n x m J^T.
    if (grad != nullptr) {
      Eigen::Map<Eigen::MatrixXd>(grad, n, m) = self->J_.transpose();
    }
  }

  Eigen::VectorXd anchor_;
};

// ---- nlopt-lsq: min 1/2 ||h(u)||^2 ----------------------------------------
// stopval = 1/2 residual_tolerance^2 and vector storage 20 (the backend's
// defaults).

class DirectNloptLsq final : public DirectNlopt {
 public:
  DirectNloptLsq(const DirectResidual& residual, const CommonOptions& common)
      : DirectNlopt(residual, common), h_(residual.num_equations) {
    Check(nlopt_set_min_objective(opt_, &Objective, this), "objective");
    Check(nlopt_set_stopval(opt_, 0.5 * common.residual_tolerance *
                                      common.residual_tolerance),
          "stopval");
    Check(nlopt_set_vector_storage(opt_, 20), "vector_storage");
  }

 private:
  static double Objective(unsigned n, const double* x, double* grad,
                          void* data) {
    auto* self = static_cast<DirectNloptLsq*>(data);
    double* J = grad != nullptr ? self->J_.data() : nullptr;
    if (!self->residual_(x, self->h_.data(), J)) {
      nlopt_force_stop(self->opt_);
      return HUGE_VAL;
    }
    self->Test(x, self->h_.data(), grad != nullptr);
    if (grad != nullptr) {
      Eigen::Map<Eigen::VectorXd>(grad, n).noalias() =
          self->J_.transpose() * self->h_;
    }
    return 0.5 * self->h_.squaredNorm();
  }

  Eigen::VectorXd h_;
};

}  // namespace

std::unique_ptr<DirectSolver> MakeDirectNloptSlsqp(
    const DirectResidual& residual, const CommonOptions& common) {
  RequireMirroredOptions(common, "nlopt-slsqp");
  return std::make_unique<DirectNloptSlsqp>(residual, common);
}

std::unique_ptr<DirectSolver> MakeDirectNloptLsq(const DirectResidual& residual,
                                                 const CommonOptions& common) {
  RequireMirroredOptions(common, "nlopt-lsq");
  return std::make_unique<DirectNloptLsq>(residual, common);
}


}  // namespace herdbench
