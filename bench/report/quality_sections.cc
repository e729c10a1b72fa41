// The report's "quality where no root is reached" tables: for the test set
// (from the per-problem results in the labels) and for the replay (from the
// quality counters and the per-sample residuals in the labels). Every
// number comes from the results file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "bench/benchmark_names.h"
#include "bench/report/markdown_table.h"
#include "bench/report/near_best.h"
#include "bench/report/report_format.h"
#include "bench/report/report_sections.h"
#include "bench/report/testset_rankings.h"
#include "bench/results/replay_label.h"
#include "bench/testset/quality_stats.h"
#include "bench/testset/test_set_layout.h"

namespace herdbench::report {
namespace {

std::string Tolerances(const bench_names::AccuracyLevel& level) {
  char text[96];
  std::snprintf(text, sizeof text, "‖h‖₂ ≤ %g m/s, ε = %g m",
                level.residual_tolerance, level.step_tolerance);
  return text;
}

std::string Near(const NearBestShare& s) {
  return std::to_string(s.near) + "/" + std::to_string(s.problems) + " = " +
         Num(s.share);
}

const std::vector<std::string> kQualityHead = {
    "backend",          "profile",          "unsolved",
    "SGM ‖h‖ (m/s)",    "median ‖h‖ unsolved", "median ‖Jᵀh‖ unsolved",
    "median ‖u − u₀‖ (m)", "within 1.1× best"};

}  // namespace

std::string TestSetQuality(const ResultsIndex& index) {
  std::string out;
  bool any = false;
  for (const bench_names::AccuracyLevel& level : bench_names::kAccuracyLevels) {
    const std::vector<EntryOutcomes> entries =
        ReadTestSetOutcomes(index, level.name);
    if (entries.empty()) continue;
    for (const bool wide : {false, true}) {
      const ClassRanking cr = RankTestSetClass(
          entries, wide ? "Wide problems" : "Square problems",
          [wide](const testset::ProblemClass& c) { return c.wide() == wide; },
          testset::RunSettings{}.time_limit_s);
      if (cr.problems.empty()) continue;
      // The entries that take every problem of the ranking, in report order.
      std::vector<const EntryOutcomes*> ranked;
      for (const EntryOutcomes& e : entries) {
        const std::string key = e.solver + "/" + e.profile;
        if (std::find(cr.excluded.begin(), cr.excluded.end(), key) ==
            cr.excluded.end()) {
          ranked.push_back(&e);
        }
      }
      std::vector<std::vector<double>> residuals;
      bool measured = false;
      for (const EntryOutcomes* e : ranked) {
        residuals.emplace_back();
        for (int i : cr.problems) {
          const double h = e->results.at(i).residual_norm;
          measured = measured || std::isfinite(h);
          residuals.back().push_back(h);
        }
      }
      if (!measured) continue;  // labels from before the quality existed
      if (!any) {
        out +=
            "### Quality where no root is reached\n\n"
            "Every solve's returned point, measured after the solve: ‖h‖₂, "
            "the stationarity ‖J_uᵀh‖₂ of min ½‖h‖² (small with a large "
            "‖h‖: a least-squares point, no root near it) and the distance "
            "from the warm start u₀. SGM ‖h‖: shifted geometric mean, shift "
            "1e-6 m/s. Within 1.1× best: the share of problems where the "
            "entry's ‖h‖ ≤ 1.1 × max(best ‖h‖ of any ranked entry, the "
            "level's tolerance), so a converged solve always counts and on "
            "problems without a root it says who got closest. Same problems "
            "and entries as the rankings above.\n\n";
        any = true;
      }
      out += "#### " + cr.title + " (" + std::to_string(cr.problems.size()) +
             "), `" + level.name + "` (" + Tolerances(level) + ")\n\n";
      out += Header(kQualityHead);
      const std::vector<NearBestShare> near =
          NearBestShares(residuals, level.residual_tolerance);
      for (std::size_t k = 0; k < ranked.size(); ++k) {
        testset::QualityStats q;
        int unsolved = 0;
        for (int i : cr.problems) {
          const testset::ProblemResult& r = ranked[k]->results.at(i);
          unsolved += !r.solved;
          q.Add(r.solved, r.residual_norm, r.stationarity, r.step_from_start);
        }
        out += Row({"`" + ranked[k]->solver + "`", ranked[k]->profile,
                    std::to_string(unsolved), Num(q.sgm_residual()),
                    Num(q.median_residual_unsolved()),
                    Num(q.median_stationarity_unsolved()),
                    Num(q.median_step_from_start()), Near(near[k])});
      }
      out += "\n";
    }
  }
  return out;
}

std::string ReplayQuality(const ResultsIndex& index,
                          const bench_names::AccuracyLevel& level,
                          const std::string& stem) {
  struct Line {
    std::string solver, profile;
    const BenchmarkSummary* summary;
    std::vector<double> residuals;  // one pass; empty when not known
  };
  std::vector<Line> lines;
  for (const std::string& solver : index.solvers()) {
    for (const std::string& profile : Profiles()) {
      const BenchmarkSummary& s =
          index.Get(bench_names::Replay(stem, solver, profile, level.name));
      if (!s.ok || s.counters.count(bench_names::counter::kResidualSgm) == 0) {
        continue;
      }
      Line line{solver, profile, &s, {}};
      // A converged sample stands in at the tolerance: it is near the best
      // whatever the best (the floor of NearBestShares).
      const double samples = s.Get(bench_names::counter::kQualitySolves);
      std::vector<std::pair<int, double>> unconverged;
      if (samples >= 1 && samples <= 1e8 &&
          results::ParseReplayUnconverged(s.label, &unconverged)) {
        line.residuals.assign(static_cast<std::size_t>(samples),
                              level.residual_tolerance);
        for (const auto& [k, h] : unconverged) {
          if (k >= 0 && static_cast<std::size_t>(k) < line.residuals.size()) {
            line.residuals[static_cast<std::size_t>(k)] = h;
          }
        }
      }
      lines.push_back(std::move(line));
    }
  }
  if (lines.empty()) return "";
  // The share needs every entry's residuals on the same samples.
  bool comparable = true;
  for (const Line& l : lines) {
    comparable = comparable && !l.residuals.empty() &&
                 l.residuals.size() == lines.front().residuals.size();
  }
  std::vector<NearBestShare> near(lines.size());
  if (comparable) {
    std::vector<std::vector<double>> residuals;
    for (const Line& l : lines) residuals.push_back(l.residuals);
    near = NearBestShares(residuals, level.residual_tolerance);
  }
  std::string out = Header(kQualityHead);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const BenchmarkSummary& s = *lines[k].summary;
    out += Row({"`" + lines[k].solver + "`", lines[k].profile,
                Int(s.Get(bench_names::counter::kQualityUnsolved)),
                Num(s.Get(bench_names::counter::kResidualSgm)),
                Num(s.Get(bench_names::counter::kMedianResidualUnsolved)),
                Num(s.Get(bench_names::counter::kMedianStationarityUnsolved)),
                Num(s.Get(bench_names::counter::kMedianStepFromStart)),
                comparable ? Near(near[k]) : "n/a"});
  }
  return out + "\n";
}

}  // namespace herdbench::report
