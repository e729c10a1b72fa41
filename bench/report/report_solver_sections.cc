// The solver sections of REPORT.md: replay speed, the performance profile,
// the Jacobian methods, scaling against the floor, the floor, the wrapper
// overhead.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bench/benchmark_names.h"
#include "bench/report/floor_data.h"
#include "bench/report/markdown_table.h"
#include "bench/report/report_format.h"
#include "bench/report/report_sections.h"

namespace herdbench::report {
std::string Replay(const ResultsIndex& index) {
  std::string out =
      "## Replay: solve speed and reliability on identical inputs\n\n";
  out +=
      "Every backend solves the same recorded sequence (x_k, u_k) of the "
      "reference run (implicit `lm`, the paper's protocol), each solve "
      "warm-started from the recorded u_k, with the comparison's convergence "
      "test and k_max removed (the iteration cap of Table II), under both "
      "settings profiles. Identical inputs make this the place to "
      "compare solvers; the closed loops above add each backend's own "
      "trajectory. Only the solve call is timed. SGM: shifted geometric mean "
      "exp(mean(log(τ + 10 µs))) − 10 µs, an unconverged solve counted at "
      "1 s (the one failure cost of every family, so failing fast does not "
      "look fast); ratio: SGM over the fastest SGM of the scenario. At the "
      "test set's accuracy levels (`mid` is Table II's tolerances): a solve "
      "converges when ‖h‖₂ is within the level's tolerance, with the step "
      "tolerance set so the residual test binds.\n\n";
  const double floor_5x5 = FloorSeconds(index, 5, 5);  // both are 5 x 5
  // The levels in the file; a file written before the levels has the
  // mid level's protocol under names without a level.
  std::vector<std::pair<std::string, const bench_names::AccuracyLevel*>> levels;
  const std::vector<std::string> names =
      index.WithPrefix(bench_names::kReplayFamily);
  for (const bench_names::AccuracyLevel& level : bench_names::kAccuracyLevels) {
    const std::string end = std::string("/") + level.name;
    const bool present =
        std::any_of(names.begin(), names.end(), [&](const std::string& n) {
          return n.size() > end.size() &&
                 n.compare(n.size() - end.size(), end.size(), end) == 0;
        });
    if (present) levels.emplace_back(level.name, &level);
  }
  if (levels.empty()) levels.emplace_back("", nullptr);
  for (const auto& [level_name, level] : levels) {
    if (level != nullptr) {
      char tolerances[96];
      std::snprintf(tolerances, sizeof tolerances, "‖h‖₂ ≤ %g m/s, ε = %g m",
                    level->residual_tolerance, level->step_tolerance);
      out += "### Accuracy level `" + level_name + "` (" + tolerances +
             ")\n\n";
    }
    for (const char* stem : {"table1-inverse", "table1-exponential"}) {
      out += (level != nullptr ? "#### " : "### ") + ScenarioTitle(stem) +
             "\n\n";
      out += Header({"backend", "profile", "median τ (µs)", "SGM τ (µs)",
                     "mean τ (µs)", "ratio to fastest", "success rate",
                     "iterations", "residual evals", "Jacobian evals",
                     "per iteration (µs)", "× floor", "stopped by"});
      double fastest = std::numeric_limits<double>::infinity();
      for (const std::string& solver : index.solvers()) {
        for (const std::string& profile : Profiles()) {
          const BenchmarkSummary& s =
              index.Get(bench_names::Replay(stem, solver, profile, level_name));
          if (s.ok && s.Get(bench_names::counter::kTauSgm) > 0) {
            fastest = std::min(fastest, s.Get(bench_names::counter::kTauSgm));
          }
        }
      }
      for (const std::string& solver : index.solvers()) {
        for (const std::string& profile : Profiles()) {
          const BenchmarkSummary& s =
              index.Get(bench_names::Replay(stem, solver, profile, level_name));
          if (!s.ok) {
            out += Row({"`" + solver + "`", profile, NotRun(s), "", "", "", "",
                        "", "", "", "", "", ""});
            continue;
          }
          out += Row({"`" + solver + "`", profile,
                      Us(s.Get(bench_names::counter::kTauMedian)),
                      Us(s.Get(bench_names::counter::kTauSgm)),
                      Us(s.Get(bench_names::counter::kTauMean)),
                      Ratio(s.Get(bench_names::counter::kTauSgm) / fastest),
                      Num(s.Get(bench_names::counter::kSuccessRate)),
                      Num(s.Get(bench_names::counter::kSolverIterations)),
                      Num(s.Get(bench_names::counter::kResidualEvals)),
                      Num(s.Get(bench_names::counter::kJacobianEvals)),
                      Us(PerIterationSeconds(s)),
                      Ratio(PerIterationSeconds(s) / floor_5x5), StoppedBy(s)});
        }
      }
      out += "\n";
      if (level != nullptr) {
        const std::string quality = ReplayQuality(index, *level, stem);
        if (!quality.empty()) {
          out += "Quality of the returned points (" + ScenarioTitle(stem) +
                 ", `" + level_name + "`; columns as in the test set's "
                 "quality tables, over one pass, u₀ = the recorded u_k, "
                 "best over the entries of this table per sample; n/a "
                 "where the results file lacks the per-sample "
                 "residuals):\n\n" + quality;
        }
      }
    }
  }
  return out;
}

std::string Profile(const ResultsIndex& index, const ReportLinks& links) {
  const PerformanceProfile p = ComputePerformanceProfile(index);
  std::string out = "## Performance profile\n\n";
  if (p.problems.empty()) {
    return out + "No Table II closed-loop benchmarks in this file.\n\n";
  }
  out +=
      "Dolan–Moré profile over the " + std::to_string(p.problems.size()) +
      " Table II problems (scenario, T), one entry per backend and settings "
      "profile: cost = τ̄; a run that misses the success criterion, or that "
      "was not run in this mode (counted in brackets), counts as not solved "
      "(ratio ∞). ρ(f) is the fraction of problems an entry solves within f "
      "times the best entry's τ̄. " +
      std::to_string(p.problems.size()) +
      " single closed-loop runs per entry: a ranking of speed, not a verdict "
      "on reliability.\n\n";
  const std::vector<double> factors = {1, 2, 4, 10, 100};
  std::vector<std::string> head = {"backend", "profile", "solved"};
  for (double f : factors) head.push_back("ρ(" + Int(f) + ")");
  out += Header(head);
  for (const std::string& entry : ProfileEntries(index)) {
    const auto& r = p.ratio.at(entry);
    const long solved = std::count_if(
        r.begin(), r.end(), [](double x) { return std::isfinite(x); });
    const auto slash = entry.find('/');
    std::vector<std::string> row = {
        "`" + entry.substr(0, slash) + "`", entry.substr(slash + 1),
        std::to_string(solved) + " / " + std::to_string(r.size()) +
            (p.not_run.at(entry) > 0
                 ? " (" + std::to_string(p.not_run.at(entry)) + " not run)"
                 : "")};
    for (double f : factors) row.push_back(Num(p.Fraction(entry, f)));
    out += Row(row);
  }
  if (links.figures && CsvHasRows(FormatProfileCsv(p, ProfileEntries(index)))) {
    out += "\n![Performance profile](" + links.figures_dir +
           "/performance-profile.png)\n\n*Performance profile: fraction of "
           "the Table II problems each backend solves within a factor of the "
           "fastest τ̄.*\n";
  }
  return out + "\n";
}

std::string Jacobians(const ResultsIndex& index) {
  std::string out = "## Jacobian methods\n\n";
  out +=
      "One evaluation of f, ∂f/∂u and ∂f/∂x per call on a random herd "
      "(m evaders, n herders). `numeric` is central differences (as the "
      "paper's MATLAB), `autodiff` Ceres Jets; max error is the largest "
      "absolute difference from the analytic Jacobians.\n\n";
  out += Header({"model", "m, n", "analytic (µs)", "numeric (µs)",
                 "numeric / analytic", "autodiff (µs)", "autodiff / analytic",
                 "numeric max error", "autodiff max error"});
  std::vector<std::string> seen;
  for (const std::string& name :
       index.WithPrefix(bench_names::kJacobianFamily)) {
    // jacobian/<model>/<method>/m:<m>,n:<n>
    constexpr std::size_t kStart = sizeof(bench_names::kJacobianFamily) - 1;
    const auto a = name.find('/', kStart);
    const auto b = name.find('/', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    const std::string model = name.substr(kStart, a - kStart);
    const std::string size = name.substr(b + 1);
    const std::string key = model + "/" + size;
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
    seen.push_back(key);
    auto get = [&](const char* method) -> const BenchmarkSummary& {
      return index.Get("jacobian/" + model + "/" + method + "/" + size);
    };
    const BenchmarkSummary &an = get("analytic"), &nu = get("numeric"),
                           &ad = get("autodiff");
    auto time = [](const BenchmarkSummary& s) {
      return s.ok ? Us(s.real_time_s) : NotRun(s);
    };
    auto rel = [&](const BenchmarkSummary& s) {
      return s.ok && an.ok ? Ratio(s.real_time_s / an.real_time_s) : "n/a";
    };
    auto err = [](const BenchmarkSummary& s) {
      return s.ok ? Num(s.Get(bench_names::counter::kMaxError)) : "n/a";
    };
    std::string mn = size;
    std::replace(mn.begin(), mn.end(), ',', ' ');
    out += Row({model, mn, time(an), time(nu), rel(nu), time(ad), rel(ad),
                err(nu), err(ad)});
  }
  return out + "\n";
}

namespace {

/// The scaling runs' cost per iteration beside the floor of their size.
std::string ScalingAgainstFloor(const ResultsIndex& index,
                                const std::vector<std::pair<int, int>>& sizes) {
  std::string out =
      "\n### Per iteration against the floor\n\n"
      "Mean solve time over mean iterations per solve (µs), and in brackets "
      "that cost over the floor of the size (one h + J_u evaluation and one "
      "dense solve by the fastest path, see \"The floor\" below).\n\n";
  std::vector<std::string> head = {"backend"};
  std::vector<double> floors;
  for (const auto& [m, n] : sizes) {
    head.push_back("m=" + std::to_string(m) + " n=" + std::to_string(n));
    floors.push_back(FloorSeconds(index, m, n));
  }
  out += Header(head);
  for (const std::string& solver : index.solvers()) {
    std::vector<std::string> row = {"`" + solver + "`"};
    for (std::size_t c = 0; c < sizes.size(); ++c) {
      const auto& [m, n] = sizes[c];
      const BenchmarkSummary& s = index.Get(bench_names::Scaling(solver, m, n));
      if (!s.ok) {
        row.push_back("—");
        continue;
      }
      const double per_it = PerIterationSeconds(s);
      row.push_back(Us(per_it) + " (" + Ratio(per_it / floors[c]) + ")");
    }
    out += Row(row);
  }
  return out;
}

}  // namespace

/// The floor family: every path's time per size and the fastest.
std::string Floor(const ResultsIndex& index) {
  const auto sizes = FloorSizes(index);
  std::string out = "## The floor\n\n";
  if (sizes.empty()) return out + "No floor benchmarks in this file.\n\n";
  out +=
      "What one iteration of a Newton-type backend cannot go below on this "
      "machine: one evaluation of h and J_u of a random herd of m evaders "
      "and n herders plus one dense solve of that size (λ = 0.1), nothing "
      "else. Median time per evaluation + solve (µs) by each path: `lu` "
      "Eigen's partial-pivoting LU of J (square) or of J Jᵀ + λI (wide); "
      "`llt`, `ldlt` Eigen's Cholesky factorisations of the damped normal "
      "matrix (JᵀJ + λI, or J Jᵀ + λI when wide) formed by Eigen's product; "
      "`llt-syrk` the same formed by Eigen's symmetric rank-k update; "
      "`-fixed` with compile-time-sized Eigen types; `kernel` lm's own "
      "fixed-size step. `evaluation` is h and J_u alone. The floor is the "
      "fastest path; the tables above divide each backend's cost per "
      "iteration by it (× floor).\n\n";
  const auto paths = FloorPaths(index);
  std::vector<std::string> head = {"m, n"};
  for (const std::string& p : paths) head.push_back("`" + p + "` (µs)");
  head.push_back("fastest path");
  head.push_back("floor (µs)");
  out += Header(head);
  for (const auto& [m, n] : sizes) {
    std::vector<std::string> row = {std::to_string(m) + ", " +
                                    std::to_string(n)};
    for (const std::string& p : paths) {
      const BenchmarkSummary& s = index.Get(bench_names::Floor(p, m, n));
      row.push_back(!s.present ? "—" : s.ok ? Us(s.real_time_s) : NotRun(s));
    }
    std::string best;
    const double floor = FloorSeconds(index, m, n, &best);
    row.push_back(best.empty() ? "n/a" : "`" + best + "`");
    row.push_back(Us(floor));
    out += Row(row);
  }
  return out + "\n";
}

std::string Scaling(const ResultsIndex& index, const ReportLinks& links) {
  const auto sizes = ScalingSizes(index);
  std::string out = "## Scaling with herd size\n\n";
  out +=
      "Seeded random herds of m Inverse evaders and n herders (a 2m × 2n "
      "system) with a root 0.1 m per herder from the start; converged when "
      "‖h‖ ≤ 1e-6. Median solve time in µs; † marks sizes where not every "
      "solve converged (success rate in brackets).\n\n";
  std::vector<std::string> head = {"backend"};
  for (const auto& [m, n] : sizes) {
    head.push_back("m=" + std::to_string(m) + " n=" + std::to_string(n));
  }
  out += Header(head);
  for (const std::string& solver : index.solvers()) {
    std::vector<std::string> row = {"`" + solver + "`"};
    for (const auto& [m, n] : sizes) {
      const BenchmarkSummary& s = index.Get(bench_names::Scaling(solver, m, n));
      if (!s.ok) {
        row.push_back(NotRun(s));
        continue;
      }
      const double rate = s.Get(bench_names::counter::kSuccessRate);
      row.push_back(Us(s.Get(bench_names::counter::kTauMedian)) +
                    (rate < 1 ? " † (" + Num(rate) + ")" : ""));
    }
    out += Row(row);
  }
  out += ScalingAgainstFloor(index, sizes);
  if (links.figures && CsvHasRows(FormatScalingCsv(index))) {
    out += "\n![Scaling](" + links.figures_dir +
           "/scaling.png)\n\n*Median solve time against system size 2m "
           "(log–log); solid: square herds (n = m), dashed: wide herds "
           "(n = 2m); hollow markers: not every solve converged.*\n";
  }
  return out + "\n";
}

std::string WrapperOverhead(const ResultsIndex& index) {
  std::string out = "## Wrapper overhead: direct library calls\n\n";
  const auto names = index.WithPrefix(bench_names::kDirectFamily);
  if (names.empty()) {
    return out + "No direct-call benchmarks in this file.\n\n";
  }
  out +=
      "The same library called directly (set up once, the same residual, "
      "Jacobian, algorithm, tolerances and budget) against the backend "
      "through `RootSolver`, on every 10th sample of the table1-inverse "
      "reference sequence. Time per pass (ms), median over repetitions. The "
      "direct calls mirror each backend's warm-start configuration, options, "
      "stopping callbacks and iteration count (a test checks that both "
      "halves take the same iterations per solve); a row whose iteration "
      "counts still differ is marked not comparable.\n\n";
  out += Header({"backend", "direct (ms)", "wrapped (ms)", "wrapped / direct",
                 "iterations direct", "iterations wrapped", "success direct",
                 "success wrapped"});
  for (const std::string& name : names) {
    // <backend>/<scenario>
    const std::string rest =
        name.substr(std::string(bench_names::kDirectFamily).size());
    const std::string backend = rest.substr(0, rest.find('/'));
    const BenchmarkSummary& d = index.Get(name);
    const BenchmarkSummary& w = index.Get(bench_names::kWrappedFamily + rest);
    if (!d.ok || !w.ok) {
      out += Row({"`" + backend + "`", d.ok ? Ms(d.real_time_s) : NotRun(d),
                  w.ok ? Ms(w.real_time_s) : NotRun(w), "", "", "", "", ""});
      continue;
    }
    const bool same_work = d.Get(bench_names::counter::kSolverIterations) ==
                           w.Get(bench_names::counter::kSolverIterations);
    out += Row({"`" + backend + "`", Ms(d.real_time_s), Ms(w.real_time_s),
                same_work ? Ratio(w.real_time_s / d.real_time_s)
                          : "not comparable (iterations differ)",
                Num(d.Get(bench_names::counter::kSolverIterations)),
                Num(w.Get(bench_names::counter::kSolverIterations)),
                Num(d.Get(bench_names::counter::kSuccessRate)),
                Num(w.Get(bench_names::counter::kSuccessRate))});
  }
  return out + "\n";
}

}  // namespace herdbench::report
