// The closed-loop sections of REPORT.md: the environment, Table II, the
// closed-loop summary and the Monte Carlo success rates.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bench/benchmark_names.h"
#include "bench/report/floor_data.h"
#include "bench/report/markdown_table.h"
#include "bench/report/montecarlo_sweep.h"
#include "bench/report/report_format.h"
#include "bench/report/report_sections.h"
#include <herdbench/sim/closed_loop/failure_class.h>

namespace herdbench::report {
std::string Environment(const ResultsIndex& index, const ReportLinks& links) {
  const auto& r = index.results();
  std::string out = "## Environment\n\n";
  out += Header({"item", "value"});
  auto add = [&](const std::string& item, const std::string& key) {
    const std::string v = r.Context(key);
    if (!v.empty()) out += Row({item, "`" + v + "`"});
  };
  out += Row({"results file", "`" + links.results_file + "`"});
  add("date", "date");
  add("herdbench commit", "herdbench_commit");
  add("CPU", "cpu_model");
  add("CPUs", "num_cpus");
  add("MHz per CPU", "mhz_per_cpu");
  add("machine slug", "machine");
  add("load average at start", "load_avg");
  add("compiler", "compiler");
  add("flags", "cxx_flags");
  add("build type", "build_type");
  add("benchmark library", "benchmark_library");
  add("benchmark library build", "library_build_type");
  for (const std::string& solver : index.solvers()) {
    add("backend `" + solver + "`", "library:" + solver);
  }
  add("suite mode", "suite_mode");
  add("repetitions (per-solve / closed loop)", "suite_repetitions");
  add("closed-loop repetitions", "suite_closed_loop_repetitions");
  add("iteration cap (k_max removed)", "iteration_cap");
  add("residual tolerance of the comparison (m/s)", "residual_tolerance");
  add("step tolerance ε of the comparison (m)", "step_tolerance");
  add("settings profiles", "profiles");
  add("one repetition only (closed loop, replay)", "single_repetition_solvers");
  out +=
      "\nGoogle Benchmark as packaged by Debian reports its own build as "
      "\"debug\"; that concerns the library's bookkeeping only, not the "
      "measured code, which is a Release build. The machine is a shared "
      "virtual machine: wall times vary by 5–12 % from run to run, while "
      "iterations, evaluations and success repeat exactly.\n\n";
  return out;
}

std::string TableII(const ResultsIndex& index) {
  const std::string cap = index.results().Context("iteration_cap", "?");
  const auto short_number = [&](const char* key) {
    const std::string text = index.results().Context(key, "?");
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str()) return text;
    char out[32];
    std::snprintf(out, sizeof out, "%g", value);
    return std::string(out);
  };
  const std::string tol = short_number("residual_tolerance");
  const std::string eps = short_number("step_tolerance");
  std::string out = "## Table II for every backend and settings profile\n\n";
  out +=
      "Implicit design on both Table I scenarios with T ∈ {10, 100, 500} ms "
      "and k_max removed (safety cap: " +
      cap +
      " iterations per solve). One convergence test for every backend: a "
      "solve is converged when ‖h‖₂ ≤ " +
      tol + " m/s (ε = " + eps +
      " m), given to each library as its own stopping test or enforced by "
      "the wrapper after every evaluation, and decided by the harness on the "
      "returned point (docs/solvers.md). Each backend runs under both "
      "settings profiles: `warm-start` (the settings a knowledgeable user of "
      "that library picks for a small warm-started root-finding problem, "
      "identical for every scenario) and `library-defaults` (the library's "
      "documented defaults, only the convergence test and k_max mapped); the "
      "built-in `lm` (fixed λ = 0.1 as in the paper, plus the residual test) "
      "and `lm-adaptive` (Marquardt rule from λ₀ = 0.1) are the same under "
      "both. τ̄ is the mean wall time of one solve (µs, the median over "
      "repetitions of the per-run mean); k̄, σ(k), η̄, σ(η) are per-sample "
      "means and population standard deviations; success = every evader "
      "within 5 cm of its target at the end; stopped by = the share of "
      "samples each stopping test ended. The paper's row is its MATLAB "
      "implementation (its Table II: LM stopped on ε = 1 mm alone, so its η̄ "
      "is not bound by a residual test). A single closed-loop run is "
      "chaotic: a slightly different early solve can send the herd down "
      "another path, so read success here with the replay below.\n\n";
  // Both Table I scenarios are herds of 5 evaders and 5 herders.
  const double floor_5x5 = FloorSeconds(index, 5, 5);
  for (const PaperTableIIRow& row : PaperTableII()) {
    out += "### " + ScenarioTitle(row.scenario) +
           ", T = " + std::to_string(row.T_ms) + " ms\n\n";
    out += Header({"backend", "profile", "success", "τ̄ (µs)",
                   "speed-up vs paper", "k̄", "σ(k)", "η̄ ·10⁻³", "σ(η) ·10⁻³",
                   "failures", "τ̄ / k̄ (µs)", "× floor", "stopped by"});
    out +=
        Row({"paper (MATLAB)", "—", row.failed ? "no (marked failing)" : "yes",
             Num(row.tau_ms * 1e3), "1×", Num(row.k_mean), Num(row.k_std),
             Num(row.eta_mean_e3), Num(row.eta_std_e3), "", "", "", "ε"});
    std::string why;
    for (const std::string& solver : index.solvers()) {
      for (const std::string& profile : Profiles()) {
        const BenchmarkSummary& s =
            index.Get(TableIIName(row.scenario, solver, profile, row.T_ms));
        if (!s.ok) {
          out += Row({"`" + solver + "`", profile, NotRun(s), "", "", "", "",
                      "", "", "", "", "", ""});
          continue;
        }
        const double tau = s.Get(bench_names::counter::kTauMean),
                     k = s.Get(bench_names::counter::kKMean);
        const bool success = s.Get(bench_names::counter::kSuccess) == 1;
        out += Row({"`" + solver + "`", profile, success ? "yes" : "**no**",
                    Us(tau), Ratio(row.tau_ms * 1e-3 / tau), Num(k),
                    Num(s.Get(bench_names::counter::kKStd)),
                    Num(s.Get(bench_names::counter::kEtaMean) * 1e3),
                    Num(s.Get(bench_names::counter::kEtaStd) * 1e3),
                    Int(s.Get(bench_names::counter::kFailures)),
                    k > 0 ? Us(tau / k) : "n/a",
                    Ratio(PerIterationSeconds(s) / floor_5x5), StoppedBy(s)});
        if (!success) {
          why +=
              "- `" + solver + "` (" + profile + "): " + WhyItFails(s) + ".\n";
        }
      }
    }
    if (!why.empty()) out += "\nWhy the failing rows fail:\n\n" + why;
    out += "\n";
  }
  // Which LM variant the paper's iteration counts resemble.
  int closer_fixed = 0, closer_adaptive = 0, compared = 0;
  std::string detail;
  const std::string warm = Profiles().front();
  for (const PaperTableIIRow& row : PaperTableII()) {
    const double kf = index.Get(TableIIName(row.scenario, "lm", warm, row.T_ms))
                          .Get(bench_names::counter::kKMean);
    const double ka =
        index.Get(TableIIName(row.scenario, "lm-adaptive", warm, row.T_ms))
            .Get(bench_names::counter::kKMean);
    if (std::isnan(kf) || std::isnan(ka) || kf <= 0 || ka <= 0) continue;
    ++compared;
    const double df = std::fabs(std::log(kf / row.k_mean));
    const double da = std::fabs(std::log(ka / row.k_mean));
    (df <= da ? closer_fixed : closer_adaptive) += 1;
    detail += "- " + ScenarioTitle(row.scenario) +
              ", T = " + std::to_string(row.T_ms) +
              " ms: paper k̄ = " + Num(row.k_mean) + ", `lm` " + Num(kf) +
              ", `lm-adaptive` " + Num(ka) + " → " +
              (df <= da ? "`lm`" : "`lm-adaptive`") + "\n";
  }
  if (compared > 0) {
    out +=
        "**Which LM the paper's numbers resemble.** Comparing k̄ on a log "
        "scale (both stopping on the residual test here, the paper's on "
        "ε), the paper's iteration counts are closer to fixed-λ `lm` in " +
        std::to_string(closer_fixed) + " of " + std::to_string(compared) +
        " rows and to `lm-adaptive` in " + std::to_string(closer_adaptive) +
        ":\n\n" + detail + "\n";
  }
  return out;
}

std::string ClosedLoopSummary(const ResultsIndex& index) {
  std::string out = "## Closed-loop summary per scenario and design\n\n";
  out +=
      "Every closed-loop benchmark at the paper's T = 10 ms: implicit runs "
      "as in Table II (both profiles), explicit runs and the Fig. 4 run with "
      "each integrator or solver as the scenario file says. Settling time: "
      "first time after which ‖x − x*‖ stays below 5 cm (— when never). Run "
      "time: one whole closed loop (build, simulation, metrics), median over "
      "repetitions.\n\n";
  out += Header({"scenario", "design", "method", "profile", "success",
                 "final error max (m)", "settling (s)", "τ̄ (µs)", "k̄",
                 "failures", "deadline misses", "run (ms)", "stopped by"});
  std::string why;
  for (const std::string& name :
       index.WithPrefix(bench_names::kClosedLoopFamily)) {
    if (name.size() < 5 || name.compare(name.size() - 5, 5, "/T:10") != 0) {
      continue;
    }
    // closed_loop/<scenario>/<design>/<method>[/<profile>]/T:10
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t pos; (pos = name.find('/', start)) != std::string::npos;
         start = pos + 1) {
      parts.push_back(name.substr(start, pos - start));
    }
    if (parts.size() < 4) continue;
    const std::string profile = parts.size() >= 5 ? parts[4] : "—";
    const BenchmarkSummary& s = index.Get(name);
    if (!s.ok) {
      out += Row({parts[1], parts[2], "`" + parts[3] + "`", profile, NotRun(s),
                  "", "", "", "", "", "", "", ""});
      continue;
    }
    const double settle = s.Get(bench_names::counter::kSettlingTime);
    const bool success = s.Get(bench_names::counter::kSuccess) == 1;
    const bool implicit = parts[2] == "implicit";
    out += Row({parts[1], parts[2], "`" + parts[3] + "`", profile,
                success ? "yes" : "**no**",
                Num(s.Get(bench_names::counter::kFinalErrorMax)),
                settle < 0 ? "—" : Num(settle),
                Us(s.Get(bench_names::counter::kTauMean)),
                Num(s.Get(bench_names::counter::kKMean)),
                Int(s.Get(bench_names::counter::kFailures)),
                Int(s.Get(bench_names::counter::kDeadlineMisses)),
                Ms(s.real_time_s), implicit ? StoppedBy(s) : "—"});
    if (!success) {
      why += "- " + parts[1] + " " + parts[2] + " `" + parts[3] + "`" +
             (parts.size() >= 5 ? " (" + profile + ")" : "") + ": " +
             WhyItFails(s) + ".\n";
    }
  }
  if (!why.empty()) out += "\nWhy the failing rows fail:\n\n" + why;
  return out + "\n";
}

std::string MonteCarloSuccess(const ResultsIndex& index,
                              const ReportLinks& links) {
  std::string out = "## Closed-loop success rate\n\n";
  if (index.WithPrefix(bench_names::kMonteCarloFamily).empty()) {
    return out + "No Monte Carlo benchmarks in this file.\n\n";
  }
  const auto& r = index.results();
  out +=
      "One closed-loop run is chaotic, so the verdict is a rate: each row is "
      "N closed-loop runs of the scenario from initial positions moved "
      "uniformly within a disc of " +
      r.Context("montecarlo_perturb", "?") +
      " m (every evader and herder independently, run i seeded from (" +
      r.Context("montecarlo_seed", "?") +
      ", i)). Implicit rows use Table II's protocol at T = 10 ms (same "
      "tolerances, k_max removed, same cap), explicit rows the scenario file "
      "as written. Success = every evader within 5 cm of its target at the "
      "end of the run; settled and stayed = a success whose evaders were "
      "within 5 cm for at least the last quarter of the run (a herd that "
      "only passes through its targets at the final time is the first but "
      "not the second). Intervals are 95 % Wilson score intervals, which "
      "stay honest for small N and for rates of 0 or 1. Every failed run "
      "has one class: lost_herd (an evader ends more than 1 m from its "
      "target, or the state became non-finite), stalled (most samples did "
      "not converge, or the herd stopped more than 2 radii short), "
      "near_miss (within 2 radii), cpu_limited. Medians are over "
      "the N runs: settling counts a run that never settles as later than "
      "any that does (— when at least half never settle); τ̄ is each run's "
      "mean solve time. N = " +
      r.Context("montecarlo_runs", "?") +
      " in every row, with the same seeds, so rows compare on the same "
      "starts; rows whose runs cost far more than the family's budget are "
      "not run (" +
      r.Context("montecarlo_not_run",
                r.Context("montecarlo_reduced_runs", "none")) +
      ") rather than run at a smaller N. CPU per run: user + system time of "
      "one run, which measures its "
      "cost even on a loaded machine. A run that uses " +
      r.Context("montecarlo_run_cpu_limit_s", "?") +
      " CPU s is stopped and counted as a failure (\"stopped\" in the "
      "successes column): some library calls loop without returning, and "
      "no solver time limit ends them.\n\n";
  for (const char* stem : {"table1-inverse", "table1-exponential"}) {
    out += "### " + ScenarioTitle(stem) + "\n\n";
    out += Header({"design", "method", "profile", "N", "successes",
                   "success rate [95 % interval]",
                   "settled and stayed [95 % interval]", "failures by class",
                   "median final error max (m)", "median settling (s)",
                   "median k̄", "median τ̄ (µs)", "CPU per run (s)"});
    auto row = [&](const std::string& design, const std::string& method,
                   const std::string& profile, const std::string& name) {
      const BenchmarkSummary& s = index.Get(name);
      if (!s.ok) {
        out += Row({design, "`" + method + "`", profile, NotRun(s), "", "", "",
                    "", "", "", "", "", ""});
        return;
      }
      out += Row({design, "`" + method + "`", profile,
                  Int(s.Get(bench_names::counter::kRuns)), Successes(s),
                  RateWithInterval(s), StayedRateWithInterval(s),
                  FailureClasses(s),
                  Median(s.Get(bench_names::counter::kMedianFinalErrorMax)),
                  Median(s.Get(bench_names::counter::kMedianSettlingTime)),
                  Median(s.Get(bench_names::counter::kMedianKMean)),
                  Median(s.Get(bench_names::counter::kMedianTauMean), 1e6),
                  Num(s.Get(bench_names::counter::kCpuTimePerRun))});
    };
    for (const std::string& solver : index.solvers()) {
      for (const std::string& profile : Profiles()) {
        row("implicit", solver, profile,
            bench_names::MonteCarloImplicit(stem, solver, profile));
      }
    }
    for (const char* integrator : bench_names::kIntegrators) {
      row("explicit", integrator, "—",
          bench_names::MonteCarloExplicit(stem, integrator));
    }
    out += "\n";
  }
  out += MonteCarloSweepTable(index, links.figures ? links.figures_dir : "");
  return out;
}

}  // namespace herdbench::report
