// `herdbench list`: scenarios, solvers (with capabilities and library
// versions), integrators and Jacobian methods; `herdbench list --metrics`:
// the metric schema; `--json`: all of it as one JSON document.
#include <cstdio>
#include <memory>

#include "apps/cli_commands.h"
#include "bench/listing/listing.h"
#include <herdbench/models/jacobian_method.h>
#include <herdbench/sim/metrics/metric_schema.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/sim/text/text_safety.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::cli {
namespace {

void ListScenarios() {
  const std::string dir = ScenariosDirectory();
  std::printf("Scenarios (in %s):\n", dir.c_str());
  for (const listing::ScenarioEntry& entry : listing::FindScenarios(dir)) {
    const std::string description =
        entry.valid ? entry.description : "INVALID: " + entry.description;
    std::printf("  %-36s %s\n", Excerpt(entry.name, 120).c_str(),
                Excerpt(description, 300).c_str());
  }
}

void ListSolvers() {
  std::printf("\nRoot solvers (implicit design):\n");
  std::printf("  %-13s %-9s %-6s %-6s %-11s %-10s %-7s %-6s %s\n", "name",
              "available", "wide", "thread", "alloc-free", "jacobian", "bounds",
              "tall", "library");
  for (const std::string& name : RegisteredSolverNames()) {
    auto solver = MakeRootSolver(name);
    const CapabilitySet c = solver->capabilities();
    const auto has = [&](Capability capability, const char* yes,
                         const char* no) {
      return c.Has(capability) ? yes : no;
    };
    std::printf("  %-13s %-9s %-6s %-6s %-11s %-10s %-7s %-6s %s\n",
                name.c_str(), solver->available() ? "yes" : "no",
                has(Capability::kWideSystems, "yes", "square"),
                has(Capability::kThreadSafe, "safe", "no"),
                has(Capability::kAllocationFree, "yes", "no"),
                has(Capability::kNeedsJacobian, "needed", "no"),
                has(Capability::kBounds, "yes", "no"),
                has(Capability::kTallSystems, "yes", "no"),
                solver->library_version().c_str());
  }
}

}  // namespace

Command AddListCommand(CLI::App& app) {
  CLI::App* list = app.add_subcommand(
      "list",
      "List scenarios, root solvers (capabilities, library versions), "
      "integrators and Jacobian methods");
  auto metrics_only = std::make_shared<bool>(false);
  CLI::Option* metrics_flag = list->add_flag(
      "--metrics", *metrics_only,
      "print the metric schema instead (sim/metrics/metric_schema.h): one "
      "tab-separated line per metric, after a header line");
  auto json = std::make_shared<bool>(false);
  CLI::Option* json_flag = list->add_flag(
      "--json", *json,
      "print everything as one JSON document (version, scenarios, "
      "solvers with capabilities and options, integrators, "
      "Jacobian methods, metrics)");
  json_flag->excludes(metrics_flag);
  return [metrics_only, json]() {
    if (*json) {
      std::printf("%s\n", listing::ListingJson().c_str());
      return 0;
    }
    if (*metrics_only) {
      std::fputs(metrics::MetricSchemaTable().c_str(), stdout);
      return 0;
    }
    ListScenarios();
    ListSolvers();
    std::printf(
        "\nExplicit-design integrators: euler (reference protocol), "
        "rk4, adaptive (Dormand-Prince 5(4), Boost.Odeint)\n");
    std::printf(
        "Jacobian methods: analytic (default), numeric (central "
        "differences), autodiff (Ceres Jets)%s\n",
        IsJacobianMethodAvailable(JacobianMethod::kAutoDiff)
            ? ""
            : " [autodiff not built: HERDBENCH_WITH_CERES=OFF]");
    return 0;
  };
}

}  // namespace herdbench::cli
