#include "bench/report/montecarlo_sweep.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "bench/benchmark_names.h"
#include "bench/report/markdown_table.h"
#include "bench/report/report_format.h"

namespace herdbench::report {
namespace {

constexpr char kPerturb[] = "/perturb:";

SweepPoint Point(const std::string& scenario, const std::string& method,
                 double radius, const BenchmarkSummary& s) {
  namespace c = bench_names::counter;
  SweepPoint p;
  p.scenario = scenario;
  p.method = method;
  p.radius = radius;
  p.runs = s.Get(c::kRuns);
  p.successes = s.Get(c::kSuccesses);
  p.rate = s.Get(c::kSuccessRate);
  p.ci_low = s.Get(c::kSuccessCiLow);
  p.ci_high = s.Get(c::kSuccessCiHigh);
  p.stayed_rate = s.Get(c::kStayedSuccessRate);
  return p;
}

}  // namespace

std::vector<SweepPoint> MonteCarloSweep(const ResultsIndex& index) {
  // Row name without the radius -> (scenario, method) in registration order.
  std::vector<std::string> bases;
  std::map<std::string, std::vector<std::pair<double, std::string>>> at;
  for (const std::string& name :
       index.WithPrefix(bench_names::kMonteCarloFamily)) {
    const std::size_t k = name.rfind(kPerturb);
    if (k == std::string::npos) continue;
    const std::string base = name.substr(0, k);
    const double r =
        std::strtod(name.c_str() + k + sizeof kPerturb - 1, nullptr);
    if (at.count(base) == 0) bases.push_back(base);
    at[base].push_back({r, name});
  }
  std::vector<SweepPoint> out;
  if (bases.empty()) return out;
  const double own = std::strtod(
      index.results().Context("montecarlo_perturb", "0.3").c_str(), nullptr);
  for (const std::string& base : bases) {
    // montecarlo/<scenario>/<design>/<method>[/<profile>]
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
      const std::size_t slash = base.find('/', start);
      parts.push_back(base.substr(start, slash - start));
      if (slash == std::string::npos) break;
      start = slash + 1;
    }
    if (parts.size() < 4) continue;
    const std::string method =
        parts[2] == "explicit" ? parts[3] + " (explicit)" : parts[3];
    auto rows = at[base];
    rows.push_back({own, base});
    std::sort(rows.begin(), rows.end());
    for (const auto& [r, name] : rows) {
      const BenchmarkSummary& s = index.Get(name);
      if (!s.ok) continue;
      out.push_back(Point(parts[1], method, r, s));
    }
  }
  return out;
}

std::string FormatMonteCarloSweepCsv(const std::vector<SweepPoint>& points) {
  std::string out =
      "scenario,method,radius,runs,successes,rate,ci_low,ci_high,stayed_rate\n";
  char line[256];
  for (const SweepPoint& p : points) {
    std::snprintf(line, sizeof line,
                  "%s,%s,%.9g,%.0f,%.0f,%.9g,%.9g,%.9g,%.9g\n",
                  p.scenario.c_str(), p.method.c_str(), p.radius, p.runs,
                  p.successes, p.rate, p.ci_low, p.ci_high, p.stayed_rate);
    out += line;
  }
  return out;
}

std::string MonteCarloSweepTable(const ResultsIndex& index,
                                 const std::string& figures_dir) {
  const std::vector<SweepPoint> points = MonteCarloSweep(index);
  if (points.empty()) return "";
  std::string out = "### Success rate against the perturbation radius\n\n";
  out +=
      "The same experiment with the start positions perturbed within discs "
      "of other radii: the explicit design and the fastest implicit "
      "backends (warm-start), the same N and seeds in every row. Cells: "
      "success rate [95 % Wilson interval] / settled and stayed.\n\n";
  std::vector<double> radii;
  for (const SweepPoint& p : points) {
    if (std::find(radii.begin(), radii.end(), p.radius) == radii.end()) {
      radii.push_back(p.radius);
    }
  }
  std::sort(radii.begin(), radii.end());
  std::vector<std::string> head = {"scenario", "method"};
  for (double r : radii) head.push_back(Num(r) + " m");
  out += Header(head);
  std::vector<std::pair<std::string, std::string>> keys;
  for (const SweepPoint& p : points) {
    const auto key = std::make_pair(p.scenario, p.method);
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      keys.push_back(key);
    }
  }
  for (const auto& [scenario, method] : keys) {
    std::vector<std::string> row = {ScenarioTitle(scenario),
                                    "`" + method + "`"};
    for (double r : radii) {
      std::string cell = "—";
      for (const SweepPoint& p : points) {
        if (p.scenario == scenario && p.method == method && p.radius == r) {
          cell = Num(p.rate) + " [" + Num(p.ci_low) + ", " + Num(p.ci_high) +
                 "] / " + Num(p.stayed_rate);
        }
      }
      row.push_back(cell);
    }
    out += Row(row);
  }
  if (!figures_dir.empty()) {
    out += "\n![Success rate against perturbation radius](" + figures_dir +
           "/montecarlo-sweep.png)\n\n*Monte Carlo success rate with its 95 % "
           "Wilson interval against the radius of the start perturbation "
           "(m), per method; left Inverse, right Exponential.*\n";
  }
  return out + "\n";
}

}  // namespace herdbench::report
