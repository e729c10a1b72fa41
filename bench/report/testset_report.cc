#include "bench/report/testset_report.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "bench/benchmark_names.h"
#include "bench/report/markdown_table.h"
#include "bench/report/report_sections.h"
#include "bench/report/testset_rankings.h"
#include "bench/testset/test_set.h"
#include "bench/testset/test_set_results.h"
#include "bench/testset/test_set_runner.h"
#include <herdbench/sim/metrics/metric_schema.h>

namespace herdbench::report {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Fmt(const char* format, double v) {
  if (std::isnan(v)) return "n/a";
  char b[48];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

struct Entry {
  std::string solver, profile;
  const BenchmarkSummary* summary;
};

std::vector<Entry> TestSetEntries(const ResultsIndex& index) {
  std::vector<Entry> out;
  for (const std::string& profile : Profiles()) {
    for (const std::string& solver : index.solvers()) {
      const BenchmarkSummary& s = TestSetSummary(index, solver, profile);
      if (s.present) out.push_back({solver, profile, &s});
    }
  }
  return out;
}

std::string Percent(double share) {
  return Fmt("%.0f %%", 100 * share);
}

/// "rate · SGM" of one class, "n/a" when nothing of it was applicable.
std::string ClassCell(const BenchmarkSummary& s, const std::string& prefix) {
  using metrics::CounterSuffix;
  using metrics::Metric;
  if (!(s.Get(prefix + CounterSuffix(Metric::kClassApplicable)) > 0)) {
    return "n/a";
  }
  return Percent(s.Get(prefix + CounterSuffix(Metric::kClassSuccessRate))) +
         " · " +
         Fmt("%.3g",
             s.Get(prefix + CounterSuffix(Metric::kClassSgmTime)) * 1e6);
}

}  // namespace

PerformanceProfile ComputeTestSetProfile(const ResultsIndex& index) {
  PerformanceProfile p;
  std::map<std::string, std::map<int, double>> cost;  // entry -> index -> s
  std::map<int, int> present;  // index -> entries that can take it
  int entries = 0;
  for (const Entry& e : TestSetEntries(index)) {
    if (!e.summary->ok) continue;
    testset::LabelledResults lr;
    std::string error;
    if (!testset::ParseResultsLabel(e.summary->label, &lr, &error)) continue;
    ++entries;
    auto& c = cost[e.solver + "/" + e.profile];
    for (const testset::ProblemResult& r : lr.results) {
      c[r.index] = r.applicable && r.solved ? std::max(r.time_s, 1e-9) : kInf;
      if (r.applicable) ++present[r.index];
    }
  }
  std::vector<int> problems;
  for (const auto& [i, count] : present) {
    if (count == entries) problems.push_back(i);
  }
  for (const int i : problems) {
    char id[16];
    std::snprintf(id, sizeof id, "%03d", i);
    p.problems.push_back(id);
  }
  for (const auto& [entry, c] : cost) {
    auto& ratios = p.ratio[entry];
    for (const int i : problems) {
      double best = kInf;
      for (const auto& [other, oc] : cost) best = std::min(best, oc.at(i));
      ratios.push_back(std::isfinite(c.at(i)) ? c.at(i) / best : kInf);
    }
  }
  return p;
}

std::string TestSetSection(const ResultsIndex& index,
                           const ReportLinks& links) {
  const std::vector<Entry> entries = TestSetEntries(index);
  if (entries.empty()) return "";
  const auto& r = index.results();
  std::string out = "## Test set\n\n";
  out += "Every backend under both settings profiles on the `" +
         r.Context("testset", "herd-v1") +
         "` test set (docs/testset.md): seeded root problems h(u) = 0 — "
         "planted roots and snapshots of closed loops of random herds; "
         "Inverse, Exponential and mixed herds; m = n ∈ {2, 3, 5, 10, 20, 50} "
         "and wide n = 2m for m ∈ {2, 5, 10}; warm starts near (≤ 0.1 m), "
         "mid (0.1–0.5 m) and far (0.5–3 m) from a verified root. Each solve "
         "starts cold from the problem's warm start with the comparison's "
         "protocol (‖h‖₂ ≤ 1e-3, ε = 1e-6, k_max removed: the iteration cap, "
         "1 s per solve). Success rate = solved / applicable; problems a "
         "backend cannot take (wide herds for square-only backends) are "
         "**n/a**, not failures. SGM = shifted geometric mean with shifts "
         "10 µs (time) and 1 (iterations); a failure enters at the 1 s time "
         "limit and at the iteration cap.";
  if (r.Context("suite_mode", "") == "quick") {
    out +=
        " Quick run: instance 0 of every label combination only (162 "
        "of the 324 problems).";
  }
  out += "\n\n";
  out += Header({"backend", "profile", "solved / applicable", "n/a",
                 "success rate", "SGM time (µs)", "SGM time, solved (µs)",
                 "SGM iterations"});
  for (const Entry& e : entries) {
    const BenchmarkSummary& s = *e.summary;
    if (!s.ok) {
      out += Row({"`" + e.solver + "`", e.profile, "not run: " + s.error, "",
                  "", "", "", ""});
      continue;
    }
    out += Row({"`" + e.solver + "`", e.profile,
                Fmt("%.0f", s.Get(bench_names::counter::kSolved)) + " / " +
                    Fmt("%.0f", s.Get(bench_names::counter::kApplicable)),
                Fmt("%.0f", s.Get(bench_names::counter::kNotApplicable)),
                Percent(s.Get(bench_names::counter::kSuccessRate)),
                Fmt("%.3g", s.Get(bench_names::counter::kSgmTimeS) * 1e6),
                Fmt("%.3g", s.Get(bench_names::counter::kSgmTimeSolvedS) * 1e6),
                Fmt("%.3g", s.Get(bench_names::counter::kSgmIterations))});
  }
  out +=
      "\n### By distance class and model (success rate · SGM time in µs)\n\n";
  std::vector<std::string> head = {"backend", "profile"};
  const std::vector<std::string> distances = {"near", "mid", "far"};
  const std::vector<std::string> models = {"inverse", "exponential", "mixed"};
  const std::vector<std::string> origins = {"planted", "snapshot"};
  for (const auto& d : distances) head.push_back(d);
  for (const auto& m : models) head.push_back(m);
  for (const auto& o : origins) head.push_back(o);
  out += Header(head);
  for (const Entry& e : entries) {
    if (!e.summary->ok) continue;
    std::vector<std::string> row = {"`" + e.solver + "`", e.profile};
    for (const auto& d : distances)
      row.push_back(ClassCell(*e.summary, "distance:" + d + ":"));
    for (const auto& m : models)
      row.push_back(ClassCell(*e.summary, "model:" + m + ":"));
    for (const auto& o : origins)
      row.push_back(ClassCell(*e.summary, "origin:" + o + ":"));
    out += Row(row);
  }
  out += "\n### By size m × n (success rate · SGM time in µs)\n\n";
  head = {"backend", "profile"};
  for (const auto& [m, n] : testset::HerdV1Sizes()) {
    head.push_back(std::to_string(m) + "×" + std::to_string(n));
  }
  out += Header(head);
  for (const Entry& e : entries) {
    if (!e.summary->ok) continue;
    std::vector<std::string> row = {"`" + e.solver + "`", e.profile};
    for (const auto& [m, n] : testset::HerdV1Sizes()) {
      row.push_back(ClassCell(*e.summary, "size:" + std::to_string(m) + "x" +
                                              std::to_string(n) + ":"));
    }
    out += Row(row);
  }
  out += "\n" + TestSetRankings(index);
  out += TestSetQuality(index);
  const PerformanceProfile p = ComputeTestSetProfile(index);
  out += "### Performance profile over the test set\n\n";
  out += "Dolan–Moré profile over the " + std::to_string(p.problems.size()) +
         " problems every entry ran and can take (the square ones when a "
         "square-only backend is among the entries; wide herds are left out, "
         "never counted as failures): cost = the problem's solve time, an "
         "unsolved problem has ratio ∞; ρ(f) = fraction of the problems an "
         "entry solves within f times the fastest entry's time.\n\n";
  const std::vector<double> factors = {1, 2, 4, 10, 100};
  head = {"backend", "profile"};
  for (double f : factors) head.push_back("ρ(" + Fmt("%.0f", f) + ")");
  out += Header(head);
  for (const Entry& e : entries) {
    const std::string key = e.solver + "/" + e.profile;
    if (p.ratio.count(key) == 0) continue;
    std::vector<std::string> row = {"`" + e.solver + "`", e.profile};
    for (double f : factors) row.push_back(Fmt("%.2f", p.Fraction(key, f)));
    out += Row(row);
  }
  if (links.figures) {
    out += "\n![Test-set performance profile](" + links.figures_dir +
           "/testset-profile.png)\n\n*Performance profile over the test set: "
           "fraction of the problems each backend and profile solves within "
           "a factor of the fastest solve time.*\n";
  }
  return out + "\n";
}

}  // namespace herdbench::report
