// Writing montecarlo.json (sim/montecarlo/monte_carlo_file.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include <herdbench/sim/build_info.h>
#include <herdbench/sim/montecarlo/monte_carlo_file.h>
#include <herdbench/sim/montecarlo/monte_carlo_json.h>

namespace herdbench {
namespace {

using metrics::Metric;
using monte_carlo_json::Json;
using monte_carlo_json::Key;
using monte_carlo_json::kFormat;
using monte_carlo_json::kIdentityKeys;

Json Optional(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json RowJson(const MonteCarloRow& r) {
  Json j;
  j["run"] = r.run;
  j["seed"] = r.seed;
  j[Key(Metric::kSuccess)] = r.success;
  j[Key(Metric::kFinalErrorMax)] = r.final_error_max;
  j[Key(Metric::kSettlingTime)] = Optional(r.settling_time_s);
  j[Key(Metric::kKMean)] = r.k_mean;
  j[Key(Metric::kEtaMean)] = r.eta_mean;
  j[Key(Metric::kTauMean)] = r.tau_mean_s;
  j[Key(Metric::kFailures)] = r.failures;
  j["cpu_limited"] = r.cpu_limited;
  j["failure_class"] = std::string(ToString(r.failure_class));
  j[Key(Metric::kSettledAndStayed)] = r.settled_and_stayed;
  j[Key(Metric::kRootJumpP95)] = Optional(r.root_jump_p95_m);
  j[Key(Metric::kSaturatedShare)] = Optional(r.saturated_share);
  j[Key(Metric::kBranchSwitches)] =
      r.branch_switches ? Json(*r.branch_switches) : Json(nullptr);
  j[Key(Metric::kStoppedAtSuccess)] = Optional(r.stopped_at_success_s);
  return j;
}

Json AggregateJson(const MonteCarloAggregate& a) {
  Json j;
  j[Key(Metric::kRuns)] = a.runs;
  j[Key(Metric::kSuccesses)] = a.successes;
  j[Key(Metric::kSuccessRate)] = a.success_rate;
  j["success_ci95"] = Json::array({a.success_ci95.low, a.success_ci95.high});
  j[Key(Metric::kStayedSuccesses)] = a.stayed_successes;
  j[Key(Metric::kStayedSuccessRate)] = a.stayed_success_rate;
  j["stayed_success_ci95"] =
      Json::array({a.stayed_success_ci95.low, a.stayed_success_ci95.high});
  j[Key(Metric::kStopRuleSuccesses)] = a.stop_rule_successes;
  j[Key(Metric::kStopRuleSuccessRate)] = a.stop_rule_success_rate;
  j["stop_rule_success_ci95"] = Json::array(
      {a.stop_rule_success_ci95.low, a.stop_rule_success_ci95.high});
  Json classes = Json::object();
  for (FailureClass c : kFailureClasses) {
    classes[std::string(ToString(c))] =
        a.failure_classes[static_cast<std::size_t>(c)];
  }
  j["failure_classes"] = std::move(classes);
  j[Key(Metric::kSettledRuns)] = a.settled_runs;
  j[Key(Metric::kCpuLimitedRuns)] = a.cpu_limited_runs;
  j[Key(Metric::kMedianFinalErrorMax)] = Optional(a.median_final_error_max);
  j[Key(Metric::kMedianSettlingTime)] = Optional(a.median_settling_time_s);
  j[Key(Metric::kMedianKMean)] = Optional(a.median_k_mean);
  j[Key(Metric::kMedianEtaMean)] = Optional(a.median_eta_mean);
  j[Key(Metric::kMedianTauMean)] = Optional(a.median_tau_mean_s);
  j[Key(Metric::kMedianRootJumpP95)] = Optional(a.median_root_jump_p95_m);
  j[Key(Metric::kMedianSaturatedShare)] = Optional(a.median_saturated_share);
  j[Key(Metric::kMedianBranchSwitches)] = Optional(a.median_branch_switches);
  return j;
}

Json SettingsJson(const Scenario& s) {
  const bool implicit = s.controller.design != ControllerDesign::kExplicit;
  Json j;
  j["controller"] = std::string(ToString(s.controller.design));
  j["solver"] = implicit ? s.solver.name : "none";
  j["profile"] = implicit ? std::string(ToString(s.solver.profile)) : "none";
  j["integrator"] =
      implicit ? "none" : std::string(ToString(s.controller.integrator));
  j["jacobian"] = std::string(ToString(s.controller.jacobian));
  j["T"] = s.T;
  j["duration"] = s.duration;
  j["steps"] = s.steps();
  j["v_max"] = s.v_max;
  j["success_radius"] = s.success_radius;
  j["K_f"] = s.controller.k_f;
  if (implicit) {
    j["predictor"] = std::string(ToString(s.controller.predictor));
    j["step_limit"] = std::string(ToString(s.controller.step_limit));
    if (s.controller.step_limit == StepLimit::kReachableBox) {
      j["step_limit_factor"] = s.controller.step_limit_factor;
    }
    if (s.controller.step_limit == StepLimit::kPenalty) {
      j["penalty_weight"] = s.controller.penalty_weight;
    }
    if (s.controller.predictor == Predictor::kNearest) {
      j["multistart_starts"] = s.controller.multistart_starts;
      j["multistart_radius"] = s.controller.multistart_radius;
    }
    j["k_max"] = s.solver.k_max;
    j["residual_tolerance"] = s.solver.residual_tolerance;
    j["step_tolerance"] = s.solver.step_tolerance;
    j["time_limit"] = s.solver.time_limit;
    j["solver_options"] = Json::object();
    for (const auto& [key, value] : s.solver.SelectedOptions()) {
      j["solver_options"][key] = value;
    }
  } else {
    j["K_h"] = s.controller.k_h;
    j["mu"] = s.controller.mu;
    j["integrator_abs_tol"] = s.controller.integrator_abs_tol;
    j["integrator_rel_tol"] = s.controller.integrator_rel_tol;
  }
  return j;
}

}  // namespace

namespace monte_carlo_json {

std::string Compose(const Json& identity, const MonteCarloShard& shard,
                    const MonteCarloRunRange& range,
                    const std::vector<MonteCarloRow>& rows) {
  Json j;
  j["format"] = kFormat;
  j["format_version"] = kMonteCarloFormatVersion;
  for (const char* key : kIdentityKeys) j[key] = identity.at(key);
  j["shard"] = Json{{"index", shard.index},
                    {"count", shard.count},
                    {"first_run", range.first},
                    {"end_run", range.end}};
  j["timing_keys"] = MonteCarloTimingKeys();
  j["rows"] = Json::array();
  for (const MonteCarloRow& r : rows) j["rows"].push_back(RowJson(r));
  j["aggregate"] = AggregateJson(AggregateMonteCarlo(rows));
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace monte_carlo_json

const std::vector<std::string>& MonteCarloTimingKeys() {
  // The timed metrics of the schema (sim/metrics/metric_schema.h).
  static const std::vector<std::string> keys = metrics::TimedMonteCarloKeys();
  return keys;
}

std::string FormatMonteCarloJson(const Scenario& scenario,
                                 const std::vector<ScenarioOverride>& overrides,
                                 const MonteCarloSettings& settings,
                                 const MonteCarloResult& result) {
  Json identity;
  identity["scenario"] = scenario.name;
  identity["settings"] = SettingsJson(scenario);
  identity["settings"]["run_cpu_limit_s"] = settings.run_cpu_limit_s;
  identity["overrides"] = Json::array();
  for (const ScenarioOverride& o : overrides) {
    identity["overrides"].push_back(o.path + "=" + o.value);
  }
  identity["seed"] = settings.seed;
  identity["runs"] = settings.runs;
  identity["perturb"] = settings.perturb;
  identity["herdbench_commit"] = BuildCommit();
  identity["solver_library"] = result.solver_library;
  return monte_carlo_json::Compose(identity, settings.shard,
                                   ShardRunRange(settings.runs, settings.shard),
                                   result.rows);
}

}  // namespace herdbench
