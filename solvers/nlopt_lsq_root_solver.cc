#include "solvers/nlopt_lsq_root_solver.h"

#include <cmath>
#include <nlopt.hpp>

#include "solvers/backend_factories.h"
#include "solvers/nlopt_slsqp_root_solver.h"  // nlopt_internal helpers

namespace herdbench {
namespace {

nlopt::algorithm AlgorithmFromName(const std::string& name) {
  if (name == "lbfgs") return nlopt::LD_LBFGS;
  if (name == "tnewton-precond-restart") {
    return nlopt::LD_TNEWTON_PRECOND_RESTART;
  }
  return nlopt::LD_SLSQP;
}

}  // namespace

NloptLsqRootSolver::NloptLsqRootSolver() = default;
NloptLsqRootSolver::~NloptLsqRootSolver() = default;

std::string NloptLsqRootSolver::library_version() const {
  return nlopt_internal::LibraryVersion();
}

void NloptLsqRootSolver::DoSetup(const ProblemSize& size,
                                 const CommonOptions& common,
                                 BackendOptions& options) {
  algorithm_ = options.GetChoice("algorithm", "slsqp",
                                 {"slsqp", "lbfgs", "tnewton-precond-restart"});
  const int max_evaluations =
      options.GetInt("max_evaluations", 0, 0, 1000000000);
  const int vector_storage = options.GetInt("vector_storage", 20, 1, 10000);
  const int m = size.num_equations;
  const int n = size.num_unknowns;
  // Behind a pointer: nlopt::opt's callback data point at the opt itself.
  opt_ = std::make_unique<nlopt::opt>(AlgorithmFromName(algorithm_), n);
  opt_->set_min_objective(&Objective, this);
  opt_->set_stopval(0.5 * common.residual_tolerance *
                    common.residual_tolerance);
  opt_->set_xtol_abs(common.step_tolerance);
  opt_->set_maxeval(max_evaluations > 0 ? max_evaluations
                                        : common.max_iterations);
  opt_->set_maxtime(common.time_limit_s);
  // NLopt's default storage for LBFGS/TNEWTON grows with maxeval (up to
  // ~10 MB / n doubles, tens of ms to allocate per solve): always set it.
  opt_->set_vector_storage(vector_storage);
  x_.assign(n, 0.0);
  last_good_.resize(n);
  h_.resize(m);
  J_.resize(m, n);
}

double NloptLsqRootSolver::Objective(unsigned n, const double* x, double* grad,
                                     void* data) {
  auto* self = static_cast<NloptLsqRootSolver*>(data);
  double* J = grad != nullptr ? self->J_.data() : nullptr;
  bool ok = false;
  try {
    ok = !self->evaluation_failed_ &&
         self->problem_->Evaluate(x, self->h_.data(), J) &&
         self->h_.allFinite() && (J == nullptr || self->J_.allFinite());
  } catch (...) {
    ok = false;
  }
  if (!ok) {
    self->evaluation_failed_ = true;
    self->opt_->force_stop();
    return HUGE_VAL;
  }
  self->last_good_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  if (grad != nullptr) {
    Eigen::Map<Eigen::VectorXd>(grad, n).noalias() =
        self->J_.transpose() * self->h_;
  }
  return 0.5 * self->h_.squaredNorm();
}

void NloptLsqRootSolver::DoSolve(ResidualFunction& problem,
                                 Eigen::Ref<Eigen::VectorXd> u,
                                 SolveReport& report) {
  problem_ = &problem;
  evaluation_failed_ = false;
  last_good_ = u;
  Eigen::Map<Eigen::VectorXd>(x_.data(), u.size()) = u;
  const int code = nlopt_internal::RunOptimize(*opt_, x_);
  problem_ = nullptr;
  const auto verdict = nlopt_internal::MapResult(code, evaluation_failed_);
  report.status = verdict.status;
  report.native_code = code;
  report.native_message = verdict.message;
  report.iterations = opt_->get_numevals();
  const Eigen::Map<const Eigen::VectorXd> x(x_.data(), u.size());
  if (evaluation_failed_ || !x.allFinite()) {
    u = last_good_;
  } else {
    u = x;
  }
}

std::unique_ptr<RootSolver> MakeNloptLsqRootSolver() {
  return std::make_unique<NloptLsqRootSolver>();
}

}  // namespace herdbench
