#include "solvers/nlopt_lsq_root_solver.h"

#include <cmath>

#include <nlopt.hpp>

#include "solvers/nlopt_slsqp_root_solver.h"  // nlopt_internal helpers
#include "solvers/warm_start_settings.h"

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

static std::string NloptLsqVersion() {
  return nlopt_internal::LibraryVersion();
}
std::string NloptLsqRootSolver::library_version() const { return NloptLsqVersion(); }

void NloptLsqRootSolver::DoSetup(const ProblemSize& size,
                                 const CommonOptions& common,
                                 BackendOptions& options) {
  const bool warm = common.profile == SettingsProfile::kWarmStart;
  algorithm_ = options.GetChoice("algorithm", "slsqp",
                                 {"slsqp", "lbfgs", "tnewton-precond-restart"});
  const int max_evaluations =
      options.GetInt("max_evaluations", 0, 0, 1000000000);
  const int vector_storage = options.GetInt("vector_storage", 20, 1, 10000);
  // warm-start: bounds u_k +- 1 m and the step test in units of u; NLopt's
  // defaults have neither.
  box_half_width_ = options.GetDouble("box_half_width", 0.0, 0.0,
                                      1e9);  // no bounds in either profile
  const double xtol = options.GetDouble(
      "xtol_abs", warm ? common.step_tolerance : 0.0, 0.0, 1e9);
  const int m = size.num_equations;
  const int n = size.num_unknowns;
  // Behind a pointer: nlopt::opt's callback data point at the opt itself.
  opt_ = std::make_unique<nlopt::opt>(AlgorithmFromName(algorithm_), n);
  opt_->set_min_objective(&Objective, this);
  // NLopt's own stop value is the residual test exactly: f <= 1/2 tol^2.
  opt_->set_stopval(0.5 * common.residual_tolerance *
                    common.residual_tolerance);
  if (xtol > 0) opt_->set_xtol_abs(xtol);
  if (max_evaluations > 0) opt_->set_maxeval(max_evaluations);
  opt_->set_maxtime(common.time_limit_s);
  // NLopt's default storage for LBFGS/TNEWTON grows with maxeval (up to
  // ~10 MB / n doubles, tens of ms to allocate per solve): always set it.
  opt_->set_vector_storage(vector_storage);
  tests_.Setup(n, common.residual_tolerance, common.max_iterations);
  x_.assign(n, 0.0);
  lower_.assign(n, -HUGE_VAL);
  upper_.assign(n, HUGE_VAL);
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
         self->h_.allFinite() && std::isfinite(self->h_.squaredNorm()) &&
         (J == nullptr || self->J_.allFinite());
  } catch (...) {
    ok = false;
  }
  if (!ok) {
    self->evaluation_failed_ = true;
    self->opt_->force_stop();
    return HUGE_VAL;
  }
  self->last_good_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  if (self->tests_.Check(x, self->h_.norm(), grad != nullptr)) {
    self->opt_->force_stop();
  }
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
  tests_.Begin();
  last_good_ = u;
  Eigen::Map<Eigen::VectorXd>(x_.data(), u.size()) = u;
  nlopt_internal::SetSolveBox(*opt_, u, box_half_width_, *this, lower_,
                              upper_, bounded_);
  const int code = nlopt_internal::RunOptimize(*opt_, x_);
  problem_ = nullptr;
  nlopt_internal::FinishSolve(code, evaluation_failed_, tests_, x_, last_good_,
                              u, report);
}

const BackendDescriptor& NloptLsqBackendDescriptor() {
  static const BackendDescriptor descriptor = WithLibrary<NloptLsqRootSolver>(
      kNloptLsqIdentity, &NloptLsqVersion, &MakeDirectNloptLsq);
  return descriptor;
}

}  // namespace herdbench
