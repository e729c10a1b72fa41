// Uses the installed herdbench package: builds a herding problem whose root
// is planted (the reference is chosen so that h(x, u*) = 0), registers the
// consumer's own backend, then solves the problem through RootSolver with
// two built-in backends and the registered one from a start 0.2 m away.
// Exit 0 only when all converge to ||h|| <= 1e-9 and land on a root, and
// the registry lists the registered backend after the built-in ones.
#include <cstdio>
#include <memory>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include <herdbench/control/herding_residual.h>
#include "damped_newton.h"
#include <herdbench/models/herding_problem.h>
#include <herdbench/models/static_reference.h>
#include <herdbench/solvers/solver_registry.h>

int main() {
  consumer::RegisterDampedNewton();
  if (herdbench::RegisteredSolverNames().back() != "consumer-newton") {
    std::fprintf(stderr, "consumer: registered backend not listed last\n");
    return 1;
  }
  using herdbench::EvaderModelKind;
  using herdbench::EvaderParameters;
  const double k_f = 0.5;
  std::vector<EvaderParameters> evaders(2);
  evaders[1].kind = EvaderModelKind::kExponential;
  const herdbench::Herd herd(evaders);

  Eigen::VectorXd x(4), u_star(4);
  x << 0.0, 0.0, 3.0, 0.5;
  u_star << -1.0, -0.3, 4.0, 1.2;
  // f(x, u*) from a problem with any reference, then x* = x + f / K_f makes
  // f*(x) = -K_f (x - x*) = f(x, u*): u* is a root.
  Eigen::VectorXd f(4), h(4);
  {
    herdbench::HerdingProblem probe(
        herd, 2,
        std::make_shared<herdbench::StaticReference>(
            std::vector<double>(4, 0.0)),
        k_f);
    probe.SetSample(x, 0.0);
    if (!probe.Evaluate(u_star.data(), h.data(), nullptr, nullptr, f.data())) {
      std::fprintf(stderr, "consumer: evaluation failed\n");
      return 1;
    }
  }
  const Eigen::VectorXd target = x + f / k_f;
  herdbench::HerdingProblem problem(
      herd, 2,
      std::make_shared<herdbench::StaticReference>(
          std::vector<double>(target.data(), target.data() + target.size())),
      k_f);
  problem.SetSample(x, 0.0);

  int failures = 0;
  for (const char* name : {"lm-adaptive", "eigen-hybrid", "consumer-newton"}) {
    auto solver = herdbench::MakeRootSolverOrThrow(name);
    herdbench::CommonOptions common;
    common.residual_tolerance = 1e-9;
    common.step_tolerance = 1e-14;
    common.max_iterations = 200;
    solver->Setup({problem.action_size(), problem.state_size()}, common);
    herdbench::HerdingResidual residual(problem);
    Eigen::VectorXd u = u_star + Eigen::VectorXd::Constant(4, 0.1);
    const herdbench::SolveReport report = solver->Solve(residual, u);
    problem.Evaluate(u.data(), h.data());
    const bool ok =
        report.status == herdbench::SolveStatus::kConverged && h.norm() <= 1e-9;
    const std::string_view status = herdbench::ToString(report.status);
    std::printf("%-16s %-10.*s iterations %3d  ||h|| %.3g  |u - u*| %.3g\n",
                name, static_cast<int>(status.size()), status.data(),
                report.iterations, h.norm(), (u - u_star).norm());
    if (!ok) ++failures;
  }
  return failures == 0 ? 0 : 1;
}
