#include "bench/gate/instruction_workload.h"

#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "bench/suite/problem_sets.h"
#include <herdbench/control/herding_residual.h>
#include <herdbench/sim/text/json_input.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::gate {

std::string InstructionWorkloadDescription() {
  return std::string("RootSolver::Solve calls only: paper/") +
         kWorkloadScenario +
         " reference run (implicit lm, paper protocol) recorded, every " +
         std::to_string(kWorkloadStride) +
         "th sample solved in order, warm start = recorded herders, the "
         "scenario's tolerances, k_max and backend options, after one "
         "uncounted warm-up solve";
}

WorkloadSummary RunInstructionWorkload(const std::string& backend,
                                       MeasurementWindow& window) {
  const bench::ReferenceSequence& seq =
      bench::GetReferenceSequence(kWorkloadScenario);
  std::unique_ptr<HerdingProblem> problem =
      bench::MakeScenarioProblem(seq.scenario);
  std::unique_ptr<RootSolver> solver = MakeRootSolverOrThrow(backend);
  if (!solver->available()) {
    throw std::invalid_argument("solver '" + backend + "': not built in");
  }
  const auto& per_backend = seq.scenario.solver.options;
  const auto it = per_backend.find(backend);
  solver->Setup({problem->action_size(), problem->state_size()},
                bench::PerSolveOptions(seq.scenario, seq.scenario.solver.k_max),
                BackendOptions(it == per_backend.end()
                                   ? std::map<std::string, std::string>{}
                                   : it->second));

  std::vector<const bench::RecordedSample*> chosen;
  for (std::size_t k = 0; k < seq.samples.size(); k += kWorkloadStride) {
    chosen.push_back(&seq.samples[k]);
  }
  if (chosen.empty()) {
    throw std::invalid_argument(std::string("workload scenario ") +
                                kWorkloadScenario + ": no samples recorded");
  }
  HerdingResidual residual(*problem);
  Eigen::VectorXd u(problem->action_size());

  // Warm-up: first-call costs (lazy symbol binding, first-touch allocations
  // inside libraries) stay out of the count.
  problem->SetSample(chosen.front()->x, chosen.front()->t);
  u = chosen.front()->u;
  solver->Solve(residual, u);
  solver->ResetWarmState();

  WorkloadSummary summary;
  summary.backend = backend;
  for (const bench::RecordedSample* s : chosen) {
    problem->SetSample(s->x, s->t);
    u = s->u;
    window.Open();
    const SolveReport report = solver->Solve(residual, u);
    window.Close();
    ++summary.solves;
    summary.converged += report.status == SolveStatus::kConverged ? 1 : 0;
    summary.iterations += report.iterations;
    summary.residual_evaluations += report.residual_evaluations;
    summary.jacobian_evaluations += report.jacobian_evaluations;
  }
  return summary;
}

std::string WorkloadSummaryJson(const WorkloadSummary& s) {
  const nlohmann::ordered_json j = {
      {"backend", s.backend},
      {"solves", s.solves},
      {"converged", s.converged},
      {"iterations", s.iterations},
      {"residual_evaluations", s.residual_evaluations},
      {"jacobian_evaluations", s.jacobian_evaluations},
      {"herdbench_commit", s.herdbench_commit},
      {"compiler", s.compiler},
      {"build_type", s.build_type},
  };
  return j.dump();
}

WorkloadSummary ParseWorkloadSummaryJson(const std::string& text) {
  try {
    CheckJsonText(text, "the workload summary");
    const nlohmann::json j = nlohmann::json::parse(text);
    WorkloadSummary s;
    s.backend = j.at("backend").get<std::string>();
    s.solves = j.at("solves").get<int>();
    s.converged = j.at("converged").get<int>();
    s.iterations = j.at("iterations").get<long>();
    s.residual_evaluations = j.at("residual_evaluations").get<long>();
    s.jacobian_evaluations = j.at("jacobian_evaluations").get<long>();
    s.herdbench_commit = j.value("herdbench_commit", "");
    s.compiler = j.value("compiler", "");
    s.build_type = j.value("build_type", "");
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not a workload summary: ") +
                             e.what());
  } catch (const JsonInputError& e) {
    throw std::runtime_error(std::string("not a workload summary: ") +
                             e.what());
  }
}

}  // namespace herdbench::gate
