#include "bench/listing/listing.h"

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include <herdbench/models/jacobian_method.h>
#include <herdbench/sim/build_info.h>
#include <herdbench/sim/metrics/metric_schema.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/solvers/backend_descriptor.h>
#include <herdbench/solvers/solver_registry.h>

namespace herdbench::listing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kIntegrators[] = {"euler", "rk4", "adaptive"};

}  // namespace

std::vector<ScenarioEntry> FindScenarios(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (it->path().extension() != ".yaml") continue;
    // Lexically: fs::relative follows links and throws on a link that
    // loops, which must be listed as INVALID like any other bad entry.
    std::string rel =
        it->path().lexically_relative(dir).replace_extension().string();
    names.push_back(rel);
  }
  std::sort(names.begin(), names.end());
  std::vector<ScenarioEntry> entries;
  for (const std::string& name : names) {
    ScenarioEntry entry{name, "", true};
    try {
      entry.description = LoadScenario(ResolveScenarioPath(name)).description;
    } catch (const ScenarioError& e) {
      entry = {name, e.what(), false};
    } catch (const std::exception& e) {
      // Anything else about one entry (a file system error) is that
      // entry's problem too; the listing goes on.
      entry = {name, name + ": " + e.what(), false};
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

std::string ListingJson() {
  using Json = nlohmann::ordered_json;
  Json out;
  out["herdbench_version"] = BuildVersion();
  out["herdbench_commit"] = BuildCommit();
  const std::string dir = ScenariosDirectory();
  out["scenarios_directory"] = dir;
  Json scenarios = Json::array();
  for (const ScenarioEntry& entry : FindScenarios(dir)) {
    Json item{{"name", entry.name}, {"valid", entry.valid}};
    item[entry.valid ? "description" : "error"] = entry.description;
    scenarios.push_back(std::move(item));
  }
  out["scenarios"] = std::move(scenarios);
  Json solvers = Json::array();
  for (const BackendDescriptor* backend : RegisteredBackends()) {
    Json item;
    item["name"] = backend->name;
    item["available"] = backend->available();
    item["library"] = backend->library;
    item["library_version"] = backend->LibraryVersion();
    item["cmake_option"] = backend->cmake_option;
    Json capabilities = Json::object();
    for (const Capability capability : kAllCapabilities) {
      capabilities[std::string(ToString(capability))] =
          backend->capabilities.Has(capability);
    }
    item["capabilities"] = std::move(capabilities);
    Json options = Json::array();
    for (const OptionSpec& option : backend->options) {
      options.push_back({{"name", option.name},
                         {"type", option.type},
                         {"range", option.range},
                         {"warm_start_default", option.warm_start_default},
                         {"library_default", option.library_default}});
    }
    item["options"] = std::move(options);
    solvers.push_back(std::move(item));
  }
  out["solvers"] = std::move(solvers);
  out["integrators"] = kIntegrators;
  Json jacobians = Json::array();
  for (const JacobianMethod method :
       {JacobianMethod::kAnalytic, JacobianMethod::kCentralDifference,
        JacobianMethod::kAutoDiff}) {
    jacobians.push_back({{"name", ToString(method)},
                         {"available", IsJacobianMethodAvailable(method)}});
  }
  out["jacobian_methods"] = std::move(jacobians);
  Json metrics = Json::array();
  for (const metrics::MetricSpec& spec : metrics::kMetricSchema) {
    metrics.push_back({{"name", spec.name},
                       {"unit", spec.unit},
                       {"kind", metrics::ToString(spec.kind)},
                       {"summary_key", spec.summary_key},
                       {"montecarlo_key", spec.montecarlo_key},
                       {"counter", spec.counter},
                       {"gate", metrics::ToString(spec.gate)}});
  }
  out["metrics"] = std::move(metrics);
  // Scenario descriptions are user text: invalid UTF-8 is replaced, never
  // a reason to fail the listing.
  return out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace herdbench::listing
