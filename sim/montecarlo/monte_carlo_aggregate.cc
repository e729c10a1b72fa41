#include <herdbench/sim/montecarlo/monte_carlo_aggregate.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace herdbench {

ProportionInterval WilsonInterval(int successes, int n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double N = n;
  const double p = static_cast<double>(successes) / N;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / N;
  const double centre = (p + z2 / (2.0 * N)) / denominator;
  const double half =
      z / denominator * std::sqrt(p * (1.0 - p) / N + z2 / (4.0 * N * N));
  ProportionInterval out;
  out.low = std::max(0.0, centre - half);
  out.high = std::min(1.0, centre + half);
  // Exact at the ends (rounding can leave 1e-17 instead of 0).
  if (successes == 0) out.low = 0.0;
  if (successes == n) out.high = 1.0;
  return out;
}

ProportionInterval Wilson95(int successes, int n) {
  return WilsonInterval(successes, n, 1.959963984540054);
}

std::optional<double> MedianWorstLast(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  const double worst = std::numeric_limits<double>::infinity();
  for (double& v : values) {
    if (!std::isfinite(v)) v = worst;
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  const double median =
      n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  if (!std::isfinite(median)) return std::nullopt;
  return median;
}

MonteCarloAggregate AggregateMonteCarlo(
    const std::vector<MonteCarloRow>& rows) {
  MonteCarloAggregate a;
  a.runs = static_cast<int>(rows.size());
  const double never = std::numeric_limits<double>::infinity();
  std::vector<double> error, settle, k, eta, tau, jump, share, switches;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const MonteCarloRow& r : rows) {
    a.successes += r.success ? 1 : 0;
    a.stayed_successes += r.settled_and_stayed ? 1 : 0;
    a.stop_rule_successes += r.stopped_at_success_s ? 1 : 0;
    ++a.failure_classes[static_cast<std::size_t>(r.failure_class)];
    a.settled_runs += r.settling_time_s ? 1 : 0;
    a.cpu_limited_runs += r.cpu_limited ? 1 : 0;
    error.push_back(r.final_error_max);
    settle.push_back(r.settling_time_s ? *r.settling_time_s : never);
    k.push_back(r.k_mean);
    eta.push_back(r.eta_mean);
    tau.push_back(r.tau_mean_s);
    jump.push_back(r.root_jump_p95_m.value_or(nan));
    share.push_back(r.saturated_share.value_or(nan));
    switches.push_back(r.branch_switches ? *r.branch_switches : nan);
  }
  a.success_rate = a.runs > 0 ? static_cast<double>(a.successes) / a.runs : 0.0;
  a.success_ci95 = Wilson95(a.successes, a.runs);
  a.stayed_success_rate =
      a.runs > 0 ? static_cast<double>(a.stayed_successes) / a.runs : 0.0;
  a.stayed_success_ci95 = Wilson95(a.stayed_successes, a.runs);
  a.stop_rule_success_rate =
      a.runs > 0 ? static_cast<double>(a.stop_rule_successes) / a.runs : 0.0;
  a.stop_rule_success_ci95 = Wilson95(a.stop_rule_successes, a.runs);
  a.median_final_error_max = MedianWorstLast(std::move(error));
  a.median_settling_time_s = MedianWorstLast(std::move(settle));
  a.median_k_mean = MedianWorstLast(std::move(k));
  a.median_eta_mean = MedianWorstLast(std::move(eta));
  a.median_tau_mean_s = MedianWorstLast(std::move(tau));
  a.median_root_jump_p95_m = MedianWorstLast(std::move(jump));
  a.median_saturated_share = MedianWorstLast(std::move(share));
  a.median_branch_switches = MedianWorstLast(std::move(switches));
  return a;
}

}  // namespace herdbench
