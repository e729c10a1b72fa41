#include <herdbench/solvers/ipopt_adapter.h>

#include <stdexcept>

namespace herdbench::ipopt_detail {
namespace {

void SetOption(Ipopt::IpoptApplication& app, const std::string& name,
               const std::string& value) {
  if (!app.Options()->SetStringValue(name, value)) {
    throw std::invalid_argument("ipopt: cannot set " + name + " = " + value);
  }
}
void SetOption(Ipopt::IpoptApplication& app, const std::string& name,
               double value) {
  if (!app.Options()->SetNumericValue(name, value)) {
    throw std::invalid_argument("ipopt: cannot set " + name);
  }
}
void SetOption(Ipopt::IpoptApplication& app, const std::string& name,
               int value) {
  if (!app.Options()->SetIntegerValue(name, value)) {
    throw std::invalid_argument("ipopt: cannot set " + name);
  }
}

}  // namespace

Ipopt::SmartPtr<Ipopt::IpoptApplication> MakeApplication(
    int m, const CommonOptions& common, const Settings& settings) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> owner = IpoptApplicationFactory();
  Ipopt::IpoptApplication& app = *owner;
  SetOption(app, "print_level", 0);  // before Initialize: console journal
  SetOption(app, "sb", "yes");
  if (app.Initialize("") != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("ipopt: IpoptApplication::Initialize failed");
  }
  SetOption(app, "nlp_scaling_method", settings.nlp_scaling_method);
  if (settings.residual_tolerances) {
    // Ipopt's own tests imply ||h||_2 <= tol (max-norm <= tol / sqrt(m)), so
    // they never end a solve the residual test would not.
    const double viol = common.residual_tolerance / std::sqrt(double(m));
    SetOption(app, "tol", viol);
    SetOption(app, "constr_viol_tol", viol);
    SetOption(app, "acceptable_constr_viol_tol", viol);
  }
  SetOption(app, "max_iter", common.max_iterations);
  if (common.time_limit_s > 0) {
    SetOption(app, "max_cpu_time", common.time_limit_s);
  }
  SetOption(app, "hessian_approximation",
            std::string(settings.exact_hessian ? "exact" : "limited-memory"));
  // Workspace only (see ipopt_root_solver.h): Ipopt retries a factorization
  // that runs out of it with twice the value, so the iterates do not change.
  SetOption(app, "mumps_mem_percent", settings.mumps_mem_percent);
  return owner;
}

}  // namespace herdbench::ipopt_detail
