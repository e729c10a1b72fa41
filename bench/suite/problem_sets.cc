#include "bench/suite/problem_sets.h"

#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

#include <herdbench/control/implicit_controller.h>
#include <herdbench/models/static_reference.h>
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::bench {

const ReferenceSequence& GetReferenceSequence(const std::string& stem) {
  static std::map<std::string, ReferenceSequence> cache;
  const auto it = cache.find(stem);
  if (it != cache.end()) return it->second;

  ReferenceSequence seq;
  seq.scenario = LoadScenario(ResolveScenarioPath("paper/" + stem),
                              {{"controller.design", "implicit"},
                               {"solver.name", "lm"}});
  const ExperimentResult run = RunExperiment(seq.scenario);
  const Trajectory& tr = run.trajectory;
  seq.samples.reserve(tr.steps);
  for (int k = 0; k < tr.steps; ++k) {
    seq.samples.push_back({tr.evaders.col(k), tr.herders.col(k), tr.t[k]});
  }
  return cache.emplace(stem, std::move(seq)).first->second;
}

std::unique_ptr<HerdingProblem> MakeScenarioProblem(const Scenario& s) {
  return std::make_unique<HerdingProblem>(MakeModelHerd(s), s.num_herders(),
                                          MakeReference(s), s.controller.k_f,
                                          JacobianMethod::kAnalytic);
}

CommonOptions PerSolveOptions(const Scenario& s, int iteration_cap) {
  CommonOptions o;
  o.residual_tolerance = s.solver.residual_tolerance;
  o.step_tolerance = s.solver.step_tolerance;
  o.max_iterations = iteration_cap;
  return o;
}

std::string CannotRunReason(const RootSolver& solver, int m, int n) {
  const auto refusal = solver.CannotSolve({kDim * n, kDim * m});
  return refusal ? refusal->Message() : "";
}

std::optional<Scenario> LoadRunnableScenario(
    benchmark::State& state, const std::string& path,
    const std::vector<ScenarioOverride>& overrides) {
  std::string resolved;
  try {
    resolved = ResolveScenarioPath(path);
    Scenario scenario = LoadScenario(resolved, overrides);
    if (scenario.controller.design == ControllerDesign::kImplicit) {
      const auto solver = MakeRootSolverOrThrow(scenario.solver.name);
      const std::string reason = CannotRunReason(
          *solver, scenario.num_evaders(), scenario.num_herders());
      if (!reason.empty()) {
        state.SkipWithError(reason.c_str());
        return std::nullopt;
      }
    }
    return scenario;
  } catch (const std::exception& e) {
    // Results files are shared: name the scenario file from the repository
    // root (scenarios/...), never by this machine's absolute path.
    std::string message = e.what();
    const std::size_t root = resolved.rfind("/scenarios/");
    const std::size_t at = resolved.empty() ? std::string::npos
                                            : message.find(resolved);
    if (root != std::string::npos && at != std::string::npos) {
      message.replace(at, resolved.size(), resolved.substr(root + 1));
    }
    state.SkipWithError(message.c_str());
    return std::nullopt;
  }
}

RandomHerdProblem MakeRandomHerdProblem(int m, int n, std::uint32_t seed) {
  if (m < 1 || n < m) {
    throw std::invalid_argument("random herd: need 1 <= m <= n");
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double kPi = 3.14159265358979323846;
  // Evaders on a jittered grid with 3 m spacing; herder i sits 0.8-1.2 m
  // from evader (i mod m) (wide herds: the extra herders on the far side of
  // the same evader), so each evader is mostly pushed by its own herders and
  // J_u is well conditioned.
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(m))));
  Eigen::VectorXd x(kDim * m);
  for (int j = 0; j < m; ++j) {
    x[2 * j] = 3.0 * (j % cols) + 0.5 * (2 * unit(rng) - 1);
    x[2 * j + 1] = 3.0 * (j / cols) + 0.5 * (2 * unit(rng) - 1);
  }
  Eigen::VectorXd root(kDim * n), start(kDim * n);
  std::vector<double> angle(m);
  for (int i = 0; i < n; ++i) {
    const int j = i % m;
    if (i < m) angle[j] = 2 * kPi * unit(rng);
    const double a = angle[j] + (i < m ? 0.0 : kPi * (0.75 + 0.5 * unit(rng)));
    const double r = 0.8 + 0.4 * unit(rng);
    root[2 * i] = x[2 * j] + r * std::cos(a);
    root[2 * i + 1] = x[2 * j + 1] + r * std::sin(a);
    const double b = 2 * kPi * unit(rng);
    start[2 * i] = root[2 * i] + 0.1 * std::cos(b);
    start[2 * i + 1] = root[2 * i + 1] + 0.1 * std::sin(b);
  }
  EvaderParameters inverse;
  inverse.kind = EvaderModelKind::kInverse;
  inverse.gamma = 1.0;
  Herd herd(std::vector<EvaderParameters>(m, inverse));
  const double k_f = 0.25;
  Eigen::VectorXd f(kDim * m);
  herd.Velocities(x.data(), root.data(), n, f.data());
  const Eigen::VectorXd target = x + f / k_f;
  auto reference = std::make_shared<StaticReference>(
      std::vector<double>(target.data(), target.data() + target.size()));
  RandomHerdProblem out;
  out.problem = std::make_unique<HerdingProblem>(std::move(herd), n, reference,
                                                 k_f, JacobianMethod::kAnalytic);
  out.problem->SetSample(x, 0.0);
  out.root = root;
  out.start = start;
  return out;
}

}  // namespace herdbench::bench
