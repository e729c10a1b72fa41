// direct/nlopt-slsqp and direct/nlopt-lsq: NLopt 2.7 through its C API (no
// exceptions to catch), configured as solvers/nlopt_slsqp_root_solver.cc and
// solvers/nlopt_lsq_root_solver.cc with their default options. Iterations
// are NLopt's evaluation counts, as in the backends.

#include "bench/suite/direct_call.h"

#if HERDBENCH_HAVE_NLOPT
#include <nlopt.h>

#include <cmath>
#include <stdexcept>
#include <vector>
#endif

namespace herdbench::bench {

#if HERDBENCH_HAVE_NLOPT
namespace {

/// Owns an nlopt_opt; the derived classes configure it.
class DirectNlopt : public DirectSolver {
 public:
  DirectNlopt(HerdingResidual& residual, nlopt_algorithm algorithm)
      : DirectSolver(residual),
        opt_(nlopt_create(algorithm, residual.num_unknowns())),
        x_(residual.num_unknowns()),
        J_(residual.num_equations(), residual.num_unknowns()) {
    if (opt_ == nullptr) throw std::runtime_error("nlopt_create failed");
  }
  ~DirectNlopt() override { nlopt_destroy(opt_); }

  void Solve(Eigen::Ref<Eigen::VectorXd> u, SolveReport& report) override {
    residual_.ResetCounts();
    BeginSolve(u);
    x_ = u;
    double f = 0.0;
    nlopt_optimize(opt_, x_.data(), &f);
    u = x_;
    report.iterations = nlopt_get_numevals(opt_);
    ReportCounts(report);
  }

 protected:
  /// Per-solve data the objective needs (the anchor of `nlopt-slsqp`).
  virtual void BeginSolve(const Eigen::Ref<Eigen::VectorXd>&) {}

  static void Check(nlopt_result result, const char* what) {
    if (result < 0) throw std::runtime_error(std::string("nlopt: ") + what);
  }

  nlopt_opt opt_;
  Eigen::VectorXd x_;
  Eigen::MatrixXd J_;  // column-major m x n scratch
};

// ---- nlopt-slsqp: min 1/2 ||u - u_k||^2 s.t. h(u) = 0, LD_SLSQP ----------
// Equality tolerance residual_tolerance / sqrt(m) per component, xtol_abs =
// step_tolerance, stopval = 1/2 step_tolerance^2, maxeval = max_iterations.

class DirectNloptSlsqp final : public DirectNlopt {
 public:
  DirectNloptSlsqp(HerdingResidual& residual, const CommonOptions& common)
      : DirectNlopt(residual, NLOPT_LD_SLSQP),
        anchor_(residual.num_unknowns()) {
    const int m = residual.num_equations();
    Check(nlopt_set_min_objective(opt_, &Objective, this), "objective");
    const std::vector<double> tol(
        m, common.residual_tolerance / std::sqrt(double(m)));
    Check(
        nlopt_add_equality_mconstraint(opt_, m, &Constraints, this, tol.data()),
        "constraints");
    Check(nlopt_set_xtol_abs1(opt_, common.step_tolerance), "xtol_abs");
    Check(nlopt_set_stopval(
              opt_, common.step_tolerance > 0
                        ? 0.5 * common.step_tolerance * common.step_tolerance
                        : -HUGE_VAL),
          "stopval");
    Check(nlopt_set_maxeval(opt_, common.max_iterations), "maxeval");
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
      return;
    }
    // NLopt's row-major m x n gradient is the column-major n x m J^T.
    if (grad != nullptr)
      Eigen::Map<Eigen::MatrixXd>(grad, n, m) = self->J_.transpose();
  }

  Eigen::VectorXd anchor_;
};

// ---- nlopt-lsq: min 1/2 ||h(u)||^2, LD_SLSQP unconstrained ---------------
// stopval = 1/2 residual_tolerance^2, xtol_abs = step_tolerance, maxeval =
// max_iterations, vector storage 20 (the backend's defaults).

class DirectNloptLsq final : public DirectNlopt {
 public:
  DirectNloptLsq(HerdingResidual& residual, const CommonOptions& common)
      : DirectNlopt(residual, NLOPT_LD_SLSQP), h_(residual.num_equations()) {
    Check(nlopt_set_min_objective(opt_, &Objective, this), "objective");
    Check(nlopt_set_stopval(opt_, 0.5 * common.residual_tolerance *
                                      common.residual_tolerance),
          "stopval");
    Check(nlopt_set_xtol_abs1(opt_, common.step_tolerance), "xtol_abs");
    Check(nlopt_set_maxeval(opt_, common.max_iterations), "maxeval");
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
    HerdingResidual& residual, const CommonOptions& common) {
  return std::make_unique<DirectNloptSlsqp>(residual, common);
}

std::unique_ptr<DirectSolver> MakeDirectNloptLsq(HerdingResidual& residual,
                                                 const CommonOptions& common) {
  return std::make_unique<DirectNloptLsq>(residual, common);
}

#else  // !HERDBENCH_HAVE_NLOPT

std::unique_ptr<DirectSolver> MakeDirectNloptSlsqp(HerdingResidual&,
                                                   const CommonOptions&) {
  return nullptr;
}
std::unique_ptr<DirectSolver> MakeDirectNloptLsq(HerdingResidual&,
                                                 const CommonOptions&) {
  return nullptr;
}

#endif  // HERDBENCH_HAVE_NLOPT

}  // namespace herdbench::bench
