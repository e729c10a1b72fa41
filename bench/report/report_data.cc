#include "bench/report/report_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "bench/benchmark_names.h"

namespace herdbench::report {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(),
                         [](double x) { return std::isnan(x); }),
          v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t mid = v.size() / 2;
  return v.size() % 2 == 1 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
}

std::vector<std::string> SplitComma(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

BenchmarkSummary Summarize(
    const std::string& name,
    const std::vector<const results::BenchmarkEntry*>& repetitions) {
  BenchmarkSummary s;
  s.name = name;
  s.present = true;
  std::vector<double> times;
  std::map<std::string, std::vector<double>> counters;
  for (const results::BenchmarkEntry* e : repetitions) {
    if (e->error_occurred) {
      if (s.error.empty()) s.error = e->error_message;
      continue;
    }
    times.push_back(e->real_time_s);
    for (const auto& [key, value] : e->counters) counters[key].push_back(value);
    if (s.label.empty()) s.label = e->label;
  }
  s.repetitions = static_cast<int>(times.size());
  s.ok = !times.empty();
  if (s.ok) {
    s.error.clear();
    s.real_time_s = Median(times);
    s.real_time_min_s = *std::min_element(times.begin(), times.end());
    s.real_time_max_s = *std::max_element(times.begin(), times.end());
    for (const auto& [key, values] : counters) {
      s.counters[key] = Median(values);
      std::pair<double, double> range{kNaN, kNaN};
      for (double v : values) {
        if (std::isnan(v)) continue;
        range.first = std::isnan(range.first) ? v : std::min(range.first, v);
        range.second = std::isnan(range.second) ? v : std::max(range.second, v);
      }
      s.counter_ranges[key] = range;
    }
  }
  return s;
}

}  // namespace

double BenchmarkSummary::Get(const std::string& key) const {
  const auto it = counters.find(key);
  return it == counters.end() ? kNaN : it->second;
}

std::pair<double, double> BenchmarkSummary::Range(
    const std::string& key) const {
  const auto it = counter_ranges.find(key);
  return it == counter_ranges.end() ? std::make_pair(kNaN, kNaN) : it->second;
}

ResultsIndex::ResultsIndex(const results::BenchmarkResults& results)
    : results_(&results) {
  // One pass over the entries: asking results.Repetitions(name) for each
  // name would scan the whole file once per benchmark (quadratic).
  std::map<std::string, std::vector<const results::BenchmarkEntry*>> groups;
  for (const results::BenchmarkEntry& e : results.entries) {
    auto [it, fresh] = groups.try_emplace(e.base_name);
    if (fresh) order_.push_back(e.base_name);
    if (!e.is_aggregate()) it->second.push_back(&e);
  }
  for (auto& [name, repetitions] : groups) {
    by_name_.emplace(name, Summarize(name, repetitions));
  }
  solvers_ = SplitComma(results.Context("solvers"));
  if (solvers_.empty()) {
    // Older or foreign files: the backends that appear in replay names.
    std::set<std::string> seen;
    for (const std::string& name : order_) {
      if (name.rfind(bench_names::kReplayFamily, 0) != 0) continue;
      // replay/<scenario>/<solver>[/<profile>]
      const auto a = name.find('/', sizeof(bench_names::kReplayFamily) - 1);
      if (a == std::string::npos) continue;
      const auto b = name.find('/', a + 1);
      const std::string solver = name.substr(
          a + 1, b == std::string::npos ? std::string::npos : b - a - 1);
      if (seen.insert(solver).second) solvers_.push_back(solver);
    }
  }
  missing_.present = false;
  missing_.error = "missing from the results file";
}

const BenchmarkSummary& ResultsIndex::Get(const std::string& name) const {
  const auto it = by_name_.find(name);
  return it == by_name_.end() ? missing_ : it->second;
}

std::vector<std::string> ResultsIndex::WithPrefix(
    const std::string& prefix) const {
  std::vector<std::string> out;
  for (const std::string& name : order_) {
    if (name.rfind(prefix, 0) == 0) out.push_back(name);
  }
  return out;
}

const std::vector<PaperTableIIRow>& PaperTableII() {
  static const std::vector<PaperTableIIRow> rows = {
      {"table1-inverse", 10, 1.8, 2.4, 5.4, 0.7, 0.6, false},
      {"table1-inverse", 100, 3.9, 8.2, 28.9, 0.9, 1.2, false},
      {"table1-inverse", 500, 28.1, 57.7, 144.9, 8.2, 25.7, false},
      {"table1-exponential", 10, 6.6, 15.9, 77.1, 23.5, 10.2, false},
      {"table1-exponential", 100, 89.3, 264.5, 413.2, 32.9, 23.9, false},
      {"table1-exponential", 500, 279.4, 930.3, 276.2, 1140.8, 633.5, true},
  };
  return rows;
}

std::string TableIIName(const std::string& scenario, const std::string& solver,
                        const std::string& profile, int T_ms) {
  return bench_names::TableII(scenario, solver, profile, T_ms);
}

const std::vector<std::string>& Profiles() {
  static const std::vector<std::string> profiles(
      std::begin(bench_names::kProfiles), std::end(bench_names::kProfiles));
  return profiles;
}

std::vector<std::string> ProfileEntries(const ResultsIndex& index) {
  std::vector<std::string> out;
  for (const std::string& solver : index.solvers()) {
    for (const std::string& profile : Profiles()) {
      out.push_back(solver + "/" + profile);
    }
  }
  return out;
}

namespace {

/// (share, label) of every counter `<prefix><label>`, largest first.
std::vector<std::pair<double, std::string>> Shares(const BenchmarkSummary& s,
                                                   const std::string& prefix) {
  std::vector<std::pair<double, std::string>> out;
  for (const auto& [key, value] : s.counters) {
    if (key.rfind(prefix, 0) == 0 && value > 0) {
      out.push_back({value, key.substr(prefix.size())});
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  return out;
}

std::string Percent(double share) {
  char text[32];
  if (share >= 1.0) {
    std::snprintf(text, sizeof text, "100 %%");
  } else if (share >= 0.99) {
    std::snprintf(text, sizeof text, "%.1f %%", 100 * share);
  } else if (share < 0.01) {
    std::snprintf(text, sizeof text, "%.2g %%", 100 * share);
  } else {
    std::snprintf(text, sizeof text, "%.0f %%", 100 * share);
  }
  return text;
}

}  // namespace

std::string StoppedBy(const BenchmarkSummary& run) {
  std::string out;
  for (const auto& [share, label] :
       Shares(run, bench_names::kStoppedByPrefix)) {
    if (share < 0.005) continue;
    if (!out.empty()) out += ", ";
    out += label + " " + Percent(share);
  }
  return out.empty() ? "n/a" : out;
}

std::string WhyItFails(const BenchmarkSummary& run) {
  if (!run.ok || run.Get(bench_names::counter::kSuccess) == 1.0) return "";
  std::string out;
  const double error = run.Get(bench_names::counter::kFinalErrorMax);
  char text[96];
  if (std::isfinite(error)) {
    std::snprintf(text, sizeof text,
                  "ends with an evader %.3g m from its target (success: "
                  "5 cm)",
                  error);
    out = text;
  } else {
    out = "the run ended without a finite final error";
  }
  std::string unconverged;
  double total = 0;
  for (const auto& [share, status] : Shares(run, bench_names::kStatusPrefix)) {
    if (status == "converged") continue;
    total += share;
    if (!unconverged.empty()) unconverged += ", ";
    unconverged += status + " " + Percent(share);
  }
  if (total > 0) {
    out += "; " + Percent(total) + " of the solves did not converge (" +
           unconverged + ")";
    std::string tests;
    for (const auto& [share, label] :
         Shares(run, bench_names::kStoppedByPrefix)) {
      if (label == "residual" || share < 0.005) continue;
      if (!tests.empty()) tests += ", ";
      tests += label + " " + Percent(share);
    }
    if (!tests.empty()) out += ", stopped by " + tests;
  } else {
    out +=
        "; every solve converged, so the miss comes from the closed loop "
        "(speed saturation, the path the herd took), not from the solver";
  }
  return out;
}

double PerformanceProfile::Fraction(const std::string& solver,
                                    double factor) const {
  const auto it = ratio.find(solver);
  if (it == ratio.end() || it->second.empty()) return 0.0;
  int within = 0;
  for (double r : it->second) within += std::isfinite(r) && r <= factor ? 1 : 0;
  return static_cast<double>(within) / static_cast<double>(it->second.size());
}

PerformanceProfile ComputePerformanceProfile(const ResultsIndex& index) {
  PerformanceProfile p;
  const std::vector<std::string> entries = ProfileEntries(index);
  std::vector<std::vector<double>> cost;  // [problem][entry]
  for (const PaperTableIIRow& row : PaperTableII()) {
    std::vector<double> c;
    std::vector<bool> ran;
    for (const std::string& solver : index.solvers()) {
      for (const std::string& profile : Profiles()) {
        const BenchmarkSummary& s =
            index.Get(TableIIName(row.scenario, solver, profile, row.T_ms));
        const double tau = s.Get(bench_names::counter::kTauMean);
        const bool solved =
            s.ok && s.Get(bench_names::counter::kSuccess) == 1.0 && tau > 0;
        c.push_back(solved ? tau : kInf);
        ran.push_back(s.ok);
      }
    }
    // A problem of a filtered run that nothing ran on is not a problem.
    if (std::find(ran.begin(), ran.end(), true) == ran.end()) continue;
    p.problems.push_back(std::string(row.scenario) +
                         " T=" + std::to_string(row.T_ms) + " ms");
    for (std::size_t k = 0; k < entries.size() && k < ran.size(); ++k) {
      p.not_run[entries[k]] += ran[k] ? 0 : 1;
    }
    cost.push_back(c);
  }
  for (std::size_t k = 0; k < entries.size(); ++k) {
    std::vector<double>& r = p.ratio[entries[k]];
    for (const std::vector<double>& c : cost) {
      const double best = *std::min_element(c.begin(), c.end());
      r.push_back(std::isfinite(best) && std::isfinite(c[k]) ? c[k] / best
                                                             : kInf);
    }
  }
  return p;
}

std::string FormatProfileCsv(const PerformanceProfile& profile,
                             const std::vector<std::string>& solvers) {
  std::string out = "solver,factor,fraction\n";
  char line[128];
  for (const std::string& solver : solvers) {
    const auto it = profile.ratio.find(solver);
    if (it == profile.ratio.end() || it->second.empty()) continue;
    std::vector<double> r = it->second;
    std::sort(r.begin(), r.end());
    // The step function starts at factor 1; one point per distinct ratio.
    std::snprintf(line, sizeof line, "%s,1,%.6g\n", solver.c_str(),
                  profile.Fraction(solver, 1.0));
    out += line;
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (i + 1 < r.size() && r[i + 1] == r[i]) continue;
      if (std::isinf(r[i])) {
        std::snprintf(line, sizeof line, "%s,inf,%.6g\n", solver.c_str(),
                      profile.Fraction(solver, kInf));
      } else if (r[i] > 1.0) {
        std::snprintf(line, sizeof line, "%s,%.9g,%.6g\n", solver.c_str(), r[i],
                      profile.Fraction(solver, r[i]));
      } else {
        continue;
      }
      out += line;
    }
  }
  return out;
}

std::vector<std::pair<int, int>> ScalingSizes(const ResultsIndex& index) {
  std::set<std::pair<int, int>> square, wide;
  for (const std::string& name :
       index.WithPrefix(bench_names::kScalingFamily)) {
    int m = 0, n = 0;
    const auto pos = name.rfind("/m:");
    if (pos == std::string::npos ||
        std::sscanf(name.c_str() + pos, "/m:%d,n:%d", &m, &n) != 2) {
      continue;
    }
    (m == n ? square : wide).insert({m, n});
  }
  std::vector<std::pair<int, int>> out(square.begin(), square.end());
  out.insert(out.end(), wide.begin(), wide.end());
  return out;
}

std::string FormatScalingCsv(const ResultsIndex& index) {
  std::string out =
      "solver,m,n,tau_median_s,success_rate,tau_low_s,tau_high_s,"
      "repetitions\n";
  char line[200];
  for (const std::string& solver : index.solvers()) {
    for (const auto& [m, n] : ScalingSizes(index)) {
      const BenchmarkSummary& s = index.Get(bench_names::Scaling(solver, m, n));
      if (!s.ok) continue;
      const auto [low, high] = s.Range(bench_names::counter::kTauMedian);
      std::snprintf(
          line, sizeof line, "%s,%d,%d,%.9g,%.6g,%.9g,%.9g,%d\n",
          solver.c_str(), m, n, s.Get(bench_names::counter::kTauMedian),
          s.Get(bench_names::counter::kSuccessRate), low, high, s.repetitions);
      out += line;
    }
  }
  return out;
}

bool CsvHasRows(const std::string& csv) {
  const auto eol = csv.find('\n');
  return eol != std::string::npos && eol + 1 < csv.size();
}

}  // namespace herdbench::report
