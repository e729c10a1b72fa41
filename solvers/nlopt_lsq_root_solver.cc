#include <herdbench/solvers/nlopt_lsq_root_solver.h>

#include <cmath>

#include <nlopt.hpp>

#include <herdbench/solvers/nlopt_backend_workspace.h>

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
std::string NloptLsqRootSolver::library_version() const {
  return NloptLsqVersion();
}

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
  const double box_half_width =
      options.GetDouble("box_half_width", 0.0, 0.0,
                        1e9);  // no bounds in either profile
  const double xtol = options.GetDouble(
      "xtol_abs", warm ? common.step_tolerance : 0.0, 0.0, 1e9);
  nlopt_internal::Settings settings;
  settings.algorithm = AlgorithmFromName(algorithm_);
  settings.xtol_abs = xtol;
  settings.max_evaluations = max_evaluations;
  settings.vector_storage = vector_storage;
  // A fresh adapter each Setup (NLopt's callback data point into it).
  ws_ = std::make_unique<nlopt_internal::Workspace>(
      nlopt_internal::Formulation::kLeastSquares, size.num_equations,
      size.num_unknowns, common, settings, box_half_width);
}

void NloptLsqRootSolver::DoSolve(ResidualFunction& problem,
                                 Eigen::Ref<Eigen::VectorXd> u,
                                 SolveReport& report) {
  ws_->Solve(*this, problem, u, report);
}

const BackendDescriptor& NloptLsqBackendDescriptor() {
  static const BackendDescriptor descriptor = WithLibrary<NloptLsqRootSolver>(
      kNloptLsqIdentity, &NloptLsqVersion, &MakeDirectNloptLsq);
  return descriptor;
}

}  // namespace herdbench
