#include "solvers/solver_registry.h"

#include <stdexcept>
#include <utility>

#include "solvers/backend_descriptions.h"
#include "solvers/backend_factories.h"

namespace herdbench {
namespace {

using Factory = std::unique_ptr<RootSolver> (*)();

const std::vector<std::pair<std::string_view, Factory>>& Entries() {
  static const std::vector<std::pair<std::string_view, Factory>> entries = {
      {kLmBackend.name, &MakeLmRootSolver},
      {kLmAdaptiveBackend.name, &MakeLmAdaptiveRootSolver},
      {kCeresTinyBackend.name, &MakeCeresTinyRootSolver},
      {kCeresBackend.name, &MakeCeresRootSolver},
      {kNloptSlsqpBackend.name, &MakeNloptSlsqpRootSolver},
      {kNloptLsqBackend.name, &MakeNloptLsqRootSolver},
      {kIpoptBackend.name, &MakeIpoptRootSolver},
      {kKinsolBackend.name, &MakeKinsolRootSolver},
      {kEigenHybridBackend.name, &MakeEigenHybridRootSolver},
  };
  return entries;
}

}  // namespace

const std::vector<std::string>& RegisteredSolverNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : Entries()) out.emplace_back(entry.first);
    return out;
  }();
  return names;
}

std::unique_ptr<RootSolver> MakeRootSolver(std::string_view name) {
  for (const auto& [entry_name, factory] : Entries()) {
    if (entry_name == name) return factory();
  }
  return nullptr;
}

std::unique_ptr<RootSolver> MakeRootSolverOrThrow(std::string_view name) {
  auto solver = MakeRootSolver(name);
  if (solver) return solver;
  std::string list;
  for (const auto& n : RegisteredSolverNames()) {
    list += (list.empty() ? "" : ", ") + n;
  }
  throw std::invalid_argument("unknown solver '" + std::string(name) +
                              "' (known: " + list + ")");
}

}  // namespace herdbench
