#include "bench/report/report_markdown.h"

#include "bench/benchmark_names.h"
#include "bench/report/floor_data.h"
#include "bench/report/testset_report.h"
#include "bench/report/markdown_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace herdbench::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Three significant digits without exponents for everyday magnitudes.
std::string Num(double v) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "∞" : "-∞";
  char b[48];
  const double a = std::fabs(v);
  if (a == 0) return "0";
  if (a >= 1e6 || a < 1e-3) {
    std::snprintf(b, sizeof b, "%.2e", v);
  } else if (a >= 100) {
    std::snprintf(b, sizeof b, "%.0f", v);
  } else if (a >= 10) {
    std::snprintf(b, sizeof b, "%.1f", v);
  } else if (a >= 1) {
    std::snprintf(b, sizeof b, "%.2f", v);
  } else {
    std::snprintf(b, sizeof b, "%.3g", v);
  }
  return b;
}

std::string Int(double v) {
  if (std::isnan(v)) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", v);
  return b;
}

std::string Us(double seconds) { return Num(seconds * 1e6); }
std::string Ms(double seconds) { return Num(seconds * 1e3); }

std::string Ratio(double r) {
  if (std::isnan(r)) return "n/a";
  if (std::isinf(r)) return "∞";
  return Num(r) + "×";
}

/// "failed: <why>" for a run that did not produce numbers.
std::string NotRun(const BenchmarkSummary& s) {
  if (!s.present) return "missing";
  return "not run: " + s.error;
}

std::string ScenarioTitle(const std::string& stem) {
  if (stem == "table1-inverse") return "Inverse";
  if (stem == "table1-exponential") return "Exponential";
  return stem;
}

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
    out += "### " + ScenarioTitle(row.scenario) + ", T = " +
           std::to_string(row.T_ms) + " ms\n\n";
    out += Header({"backend", "profile", "success", "τ̄ (µs)",
                   "speed-up vs paper", "k̄", "σ(k)", "η̄ ·10⁻³",
                   "σ(η) ·10⁻³", "failures", "τ̄ / k̄ (µs)", "× floor",
                   "stopped by"});
    out += Row({"paper (MATLAB)", "—", row.failed ? "no (marked failing)" : "yes",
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
        const double tau = s.Get("tau_mean"), k = s.Get("k_mean");
        const bool success = s.Get("success") == 1;
        out += Row({"`" + solver + "`", profile, success ? "yes" : "**no**",
                    Us(tau), Ratio(row.tau_ms * 1e-3 / tau), Num(k),
                    Num(s.Get("k_std")), Num(s.Get("eta_mean") * 1e3),
                    Num(s.Get("eta_std") * 1e3), Int(s.Get("failures")),
                    k > 0 ? Us(tau / k) : "n/a",
                    Ratio(PerIterationSeconds(s) / floor_5x5), StoppedBy(s)});
        if (!success) {
          why += "- `" + solver + "` (" + profile + "): " + WhyItFails(s) +
                 ".\n";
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
    const double kf =
        index.Get(TableIIName(row.scenario, "lm", warm, row.T_ms)).Get("k_mean");
    const double ka =
        index.Get(TableIIName(row.scenario, "lm-adaptive", warm, row.T_ms))
            .Get("k_mean");
    if (std::isnan(kf) || std::isnan(ka) || kf <= 0 || ka <= 0) continue;
    ++compared;
    const double df = std::fabs(std::log(kf / row.k_mean));
    const double da = std::fabs(std::log(ka / row.k_mean));
    (df <= da ? closer_fixed : closer_adaptive) += 1;
    detail += "- " + ScenarioTitle(row.scenario) + ", T = " +
              std::to_string(row.T_ms) + " ms: paper k̄ = " + Num(row.k_mean) +
              ", `lm` " + Num(kf) + ", `lm-adaptive` " + Num(ka) + " → " +
              (df <= da ? "`lm`" : "`lm-adaptive`") + "\n";
  }
  if (compared > 0) {
    out += "**Which LM the paper's numbers resemble.** Comparing k̄ on a log "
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
  for (const std::string& name : index.WithPrefix("closed_loop/")) {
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
    const double settle = s.Get("settling_time");
    const bool success = s.Get("success") == 1;
    const bool implicit = parts[2] == "implicit";
    out += Row({parts[1], parts[2], "`" + parts[3] + "`", profile,
                success ? "yes" : "**no**", Num(s.Get("final_error_max")),
                settle < 0 ? "—" : Num(settle), Us(s.Get("tau_mean")),
                Num(s.Get("k_mean")), Int(s.Get("failures")),
                Int(s.Get("deadline_misses")), Ms(s.real_time_s),
                implicit ? StoppedBy(s) : "—"});
    if (!success) {
      why += "- " + parts[1] + " " + parts[2] + " `" + parts[3] + "`" +
             (parts.size() >= 5 ? " (" + profile + ")" : "") + ": " +
             WhyItFails(s) + ".\n";
    }
  }
  if (!why.empty()) out += "\nWhy the failing rows fail:\n\n" + why;
  return out + "\n";
}

/// "0.62 [0.52, 0.71]": a success rate with its 95 % Wilson interval.
std::string RateWithInterval(const BenchmarkSummary& s) {
  return Num(s.Get("success_rate")) + " [" + Num(s.Get("success_ci_low")) +
         ", " + Num(s.Get("success_ci_high")) + "]";
}

/// A median counter (-1 = none: never settled, or no finite value).
std::string Median(double v, double scale = 1.0) {
  if (std::isnan(v)) return "n/a";
  if (v < 0) return "—";
  return Num(v * scale);
}

std::string MonteCarloSuccess(const ResultsIndex& index) {
  std::string out = "## Closed-loop success rate\n\n";
  if (index.WithPrefix("montecarlo/").empty()) {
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
      "end of the run; the interval is the 95 % Wilson score interval, which "
      "stays honest for small N and for rates of 0 or 1. Medians are over "
      "the N runs: settling counts a run that never settles as later than "
      "any that does (— when at least half never settle); τ̄ is each run's "
      "mean solve time. N = " +
      r.Context("montecarlo_runs", "?") +
      " per row, fewer for the backends whose one run costs seconds (a fixed "
      "table: " +
      r.Context("montecarlo_reduced_runs", "none") +
      "). CPU per run: user + system time of one run, which measures its "
      "cost even on a loaded machine.\n\n";
  for (const char* stem : {"table1-inverse", "table1-exponential"}) {
    out += "### " + ScenarioTitle(stem) + "\n\n";
    out += Header({"design", "method", "profile", "N", "successes",
                   "success rate [95 % interval]", "median final error max (m)",
                   "median settling (s)", "median k̄", "median τ̄ (µs)",
                   "CPU per run (s)"});
    auto row = [&](const std::string& design, const std::string& method,
                   const std::string& profile, const std::string& name) {
      const BenchmarkSummary& s = index.Get(name);
      if (!s.ok) {
        out += Row({design, "`" + method + "`", profile, NotRun(s), "", "", "",
                    "", "", "", ""});
        return;
      }
      out += Row({design, "`" + method + "`", profile, Int(s.Get("runs")),
                  Int(s.Get("successes")), RateWithInterval(s),
                  Median(s.Get("median_final_error_max")),
                  Median(s.Get("median_settling_time")),
                  Median(s.Get("median_k_mean")),
                  Median(s.Get("median_tau_mean"), 1e6),
                  Num(s.Get("cpu_time_per_run"))});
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
  return out;
}

std::string Replay(const ResultsIndex& index) {
  std::string out = "## Replay: solve speed and reliability on identical inputs\n\n";
  out +=
      "Every backend solves the same recorded sequence (x_k, u_k) of the "
      "reference run (implicit `lm`, the paper's protocol), each solve "
      "warm-started from the recorded u_k, with the comparison's convergence "
      "test and k_max removed (same cap and tolerances as Table II), under "
      "both settings profiles. Identical inputs make this the place to "
      "compare solvers; the closed loops above add each backend's own "
      "trajectory. Only the solve call is timed. SGM: shifted geometric mean "
      "exp(mean(log(τ + 1 µs))) − 1 µs; ratio: SGM over the fastest SGM of "
      "the scenario.\n\n";
  const double floor_5x5 = FloorSeconds(index, 5, 5);  // both are 5 x 5
  for (const char* stem : {"table1-inverse", "table1-exponential"}) {
    out += "### " + ScenarioTitle(stem) + "\n\n";
    out += Header({"backend", "profile", "median τ (µs)", "SGM τ (µs)",
                   "mean τ (µs)", "ratio to fastest", "success rate",
                   "iterations", "residual evals", "Jacobian evals",
                   "per iteration (µs)", "× floor", "stopped by"});
    double fastest = std::numeric_limits<double>::infinity();
    for (const std::string& solver : index.solvers()) {
      for (const std::string& profile : Profiles()) {
        const BenchmarkSummary& s =
            index.Get(bench_names::Replay(stem, solver, profile));
        if (s.ok && s.Get("tau_sgm") > 0) {
          fastest = std::min(fastest, s.Get("tau_sgm"));
        }
      }
    }
    for (const std::string& solver : index.solvers()) {
      for (const std::string& profile : Profiles()) {
        const BenchmarkSummary& s =
            index.Get(bench_names::Replay(stem, solver, profile));
        if (!s.ok) {
          out += Row({"`" + solver + "`", profile, NotRun(s), "", "", "", "",
                      "", "", "", "", "", ""});
          continue;
        }
        out += Row({"`" + solver + "`", profile, Us(s.Get("tau_median")),
                    Us(s.Get("tau_sgm")), Us(s.Get("tau_mean")),
                    Ratio(s.Get("tau_sgm") / fastest),
                    Num(s.Get("success_rate")),
                    Num(s.Get("solver_iterations")),
                    Num(s.Get("residual_evals")),
                    Num(s.Get("jacobian_evals")),
                    Us(PerIterationSeconds(s)),
                    Ratio(PerIterationSeconds(s) / floor_5x5), StoppedBy(s)});
      }
    }
    out += "\n";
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
      "times the best entry's τ̄. " + std::to_string(p.problems.size()) +
      " single closed-loop runs per entry: a ranking of speed, not a verdict "
      "on reliability.\n\n";
  const std::vector<double> factors = {1, 2, 4, 10, 100};
  std::vector<std::string> head = {"backend", "profile", "solved"};
  for (double f : factors) head.push_back("ρ(" + Int(f) + ")");
  out += Header(head);
  for (const std::string& entry : ProfileEntries(index)) {
    const auto& r = p.ratio.at(entry);
    const long solved =
        std::count_if(r.begin(), r.end(), [](double x) { return std::isfinite(x); });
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
  for (const std::string& name : index.WithPrefix("jacobian/")) {
    // jacobian/<model>/<method>/m:<m>,n:<n>
    const auto a = name.find('/', 9);
    const auto b = name.find('/', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    const std::string model = name.substr(9, a - 9);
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
      return s.ok ? Num(s.Get("max_error")) : "n/a";
    };
    std::string mn = size;
    std::replace(mn.begin(), mn.end(), ',', ' ');
    out += Row({model, mn, time(an), time(nu), rel(nu), time(ad), rel(ad),
                err(nu), err(ad)});
  }
  return out + "\n";
}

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
      const BenchmarkSummary& s =
          index.Get("scaling/" + solver + "/m:" + std::to_string(m) +
                    ",n:" + std::to_string(n));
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
      const BenchmarkSummary& s =
          index.Get("scaling/" + solver + "/m:" + std::to_string(m) +
                    ",n:" + std::to_string(n));
      if (!s.ok) {
        row.push_back(NotRun(s));
        continue;
      }
      const double rate = s.Get("success_rate");
      row.push_back(Us(s.Get("tau_median")) +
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
  const auto names = index.WithPrefix("direct/");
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
                 "iterations direct", "iterations wrapped",
                 "success direct", "success wrapped"});
  for (const std::string& name : names) {
    const std::string rest = name.substr(7);  // <backend>/<scenario>
    const std::string backend = rest.substr(0, rest.find('/'));
    const BenchmarkSummary& d = index.Get(name);
    const BenchmarkSummary& w = index.Get("wrapped/" + rest);
    if (!d.ok || !w.ok) {
      out += Row({"`" + backend + "`", d.ok ? Ms(d.real_time_s) : NotRun(d),
                  w.ok ? Ms(w.real_time_s) : NotRun(w), "", "", "", "", ""});
      continue;
    }
    const bool same_work =
        d.Get("solver_iterations") == w.Get("solver_iterations");
    out += Row({"`" + backend + "`", Ms(d.real_time_s), Ms(w.real_time_s),
                same_work ? Ratio(w.real_time_s / d.real_time_s)
                          : "not comparable (iterations differ)",
                Num(d.Get("solver_iterations")),
                Num(w.Get("solver_iterations")), Num(d.Get("success_rate")),
                Num(w.Get("success_rate"))});
  }
  return out + "\n";
}

std::string Goals(const ResultsIndex& index) {
  std::string out = "## Performance goals\n\n";
  out += Header({"goal", "measured", "verdict"});
  auto verdict = [](double value, double goal) {
    if (std::isnan(value)) return std::string("not measured");
    if (value <= goal) return std::string("met");
    return "missed by " + Ratio(value / goal);
  };
  // Best backend on table1-inverse, T = 10 ms, among those that herd
  // reliably: a Monte Carlo success rate of at least 90 % when the file has
  // the Monte Carlo family, else (older files) the one Table II run.
  const bool rates = !index.WithPrefix("montecarlo/").empty();
  constexpr double kReliable = 0.9;
  double best = kNaN, best_rate = kNaN;
  std::string best_name, best_rate_name;
  for (const std::string& solver : index.solvers()) {
    for (const std::string& profile : Profiles()) {
      const BenchmarkSummary& s =
          index.Get(TableIIName("table1-inverse", solver, profile, 10));
      const std::string name = "`" + solver + "`, " + profile;
      bool reliable = s.ok && s.Get("success") == 1;
      if (rates) {
        const BenchmarkSummary& mc = index.Get(
            bench_names::MonteCarloImplicit("table1-inverse", solver, profile));
        const double rate = mc.ok ? mc.Get("success_rate") : kNaN;
        if (!std::isnan(rate) && (std::isnan(best_rate) || rate > best_rate)) {
          best_rate = rate;
          best_rate_name = name + ": " + RateWithInterval(mc) +
                           ", N = " + Int(mc.Get("runs"));
        }
        reliable = s.ok && rate >= kReliable;
      }
      if (!reliable) continue;
      const double tau = s.Get("tau_mean");
      if (std::isnan(best) || tau < best) {
        best = tau;
        best_name = name;
      }
    }
  }
  if (rates) {
    std::string measured, verdict_text;
    if (!std::isnan(best)) {
      measured = Us(best) + " µs (" + best_name + ")";
      verdict_text = verdict(best, 5e-6);
    } else {
      measured =
          "no backend herds reliably (best rate " +
          (best_rate_name.empty() ? std::string("n/a") : best_rate_name) + ")";
      verdict_text = std::isnan(best_rate) ? "not measured"
                                           : "missed: no reliable backend";
    }
    out +=
        Row({"best backend τ̄ ≤ 5 µs (table1-inverse, T = 10 ms, among "
             "backends with a Monte Carlo success rate ≥ 90 %)",
             measured, verdict_text});
  } else {
    out +=
        Row({"best backend τ̄ ≤ 5 µs (table1-inverse, T = 10 ms, "
             "successful runs; one run each: no Monte Carlo results in "
             "this file)",
             std::isnan(best) ? "n/a" : Us(best) + " µs (" + best_name + ")",
             verdict(best, 5e-6)});
  }
  // Cost per iteration of the built-in LMs on the same Table II run.
  const double floor_5x5 = FloorSeconds(index, 5, 5);
  for (const auto& [solver, goal] :
       {std::pair<std::string, double>{"lm", 0.45e-6},
        std::pair<std::string, double>{"lm-adaptive", 0.6e-6}}) {
    const double per_it = PerIterationSeconds(
        index.Get(TableIIName("table1-inverse", solver, Profiles().front(), 10)));
    out += Row({"`" + solver + "` τ̄ / k̄ ≤ " + Num(goal * 1e6) +
                    " µs per iteration (same run)",
                std::isnan(per_it)
                    ? "n/a"
                    : Us(per_it) + " µs (" + Ratio(per_it / floor_5x5) +
                          " floor)",
                verdict(per_it, goal)});
  }
  const BenchmarkSummary& euler =
      index.Get("closed_loop/table1-inverse/explicit/euler/T:10");
  const double euler_tau = euler.ok ? euler.Get("tau_mean") : kNaN;
  out += Row({"explicit `euler` τ̄ ≤ 0.8 µs per sample (table1-inverse, "
              "T = 10 ms)",
              std::isnan(euler_tau) ? "n/a" : Us(euler_tau) + " µs",
              verdict(euler_tau, 0.8e-6)});
  for (const std::string& name : index.WithPrefix("direct/")) {
    const std::string rest = name.substr(7);
    const BenchmarkSummary& d = index.Get(name);
    const BenchmarkSummary& w = index.Get("wrapped/" + rest);
    const bool same_work = d.ok && w.ok &&
                           d.Get("solver_iterations") == w.Get("solver_iterations");
    const double r = same_work ? w.real_time_s / d.real_time_s : kNaN;
    out += Row({"`" + rest.substr(0, rest.find('/')) +
                    "` wrapped ≤ 1.5× direct",
                same_work ? Ratio(r) : "n/a",
                same_work ? verdict(r, 1.5)
                          : "not comparable: the direct call does different "
                            "work (iterations differ)"});
  }
  double best100 = kNaN;
  std::string best100_name;
  for (const std::string& solver : index.solvers()) {
    const BenchmarkSummary& s = index.Get("scaling/" + solver + "/m:100,n:100");
    if (!s.ok || s.Get("success_rate") < 1) continue;
    const double tau = s.Get("tau_median");
    if (std::isnan(best100) || tau < best100) {
      best100 = tau;
      best100_name = solver;
    }
  }
  out += Row({"m = n = 100 ≤ 3 ms per solve (best backend, every solve converged)",
              std::isnan(best100) ? "n/a (not in this run)"
                                  : Ms(best100) + " ms (`" + best100_name + "`)",
              verdict(best100, 3e-3)});
  // Instruction counts exist in `herdbench baseline` files only.
  const BenchmarkSummary& instructions = index.Get("instructions/lm");
  const double count = instructions.ok ? instructions.Get("instructions") : kNaN;
  constexpr double kLmInstructionsBefore = 1653729;  // before the floor work
  out += Row({"`lm` callgrind instructions of the gate workload ≤ 55 % of "
              "1,653,729",
              std::isnan(count) ? "n/a (measured by `herdbench baseline`)"
                                : Int(count) + " (" +
                                      Num(100 * count / kLmInstructionsBefore) +
                                      " %)",
              std::isnan(count) ? "not measured in this file"
                                : verdict(count, 0.55 * kLmInstructionsBefore)});
  // The Robotarium emulation's barrier certificate (qp/barrier/...).
  const BenchmarkSummary& qp =
      index.Get(bench_names::QpBarrier("active-set", 8));
  if (qp.present) {
    const double t = qp.ok ? qp.real_time_s : kNaN;
    out += Row({"single-integrator barrier certificate ≤ 20 µs at N = 8 "
                "(`active-set`, wall time per certificate)",
                std::isnan(t) ? NotRun(qp) : Us(t) + " µs",
                verdict(t, 20e-6)});
  }
  out += "\nWhere a goal is missed, docs/performance.md says why (profiles).\n\n";
  return out;
}

std::string Figures(const ReportLinks& links) {
  if (!links.figures) return "";
  const std::string& d = links.figures_dir;
  std::string out = "## Figures\n\n";
  out += "![Fig. 2](" + d +
         "/fig2-trajectories.png)\n\n*Fig. 2 (paper's layout): 5 herders and "
         "5 evaders, (a) Inverse explicit, (b) Exponential explicit, (c) "
         "Inverse implicit, (d) Exponential implicit, each as its scenario "
         "file says (T = 10 ms, k_max = 20). Top: trajectories of herders "
         "(blue dashed) and evaders (black) from the green squares to the "
         "magenta pentagons, targets as red circles. Bottom: evader "
         "coordinates against time, references dashed.*\n\n";
  out += "![Fig. 3](" + d +
         "/fig3-action-difference.png)\n\n*Fig. 3: explicit minus implicit "
         "action (herder positions) over time, one colour per coordinate; "
         "left Inverse, right Exponential.*\n\n";
  out += "![Fig. 4](" + d +
         "/fig4-time-varying.png)\n\n*Fig. 4: 3 herders and 3 heterogeneous "
         "evaders (two Inverse, one Exponential) following sinusoidal "
         "references for 500 s: whole run, time windows, and the worst "
         "evader-to-reference distance of both designs.*\n\n";
  out += "![Fig. 5 (Robotarium)](" + d +
         "/fig5-robotarium.png)\n\n*Fig. 5 style, Robotarium emulation with the explicit "
         "design: (a) 3 Inverse, (b) 3 Exponential, (c) 2 Inverse + 1 Exponential, (d) 2 "
         "Inverse + 2 Exponential evaders (4 herders). Robots as 0.11 m discs with heading "
         "ticks at the end of the run, herders blue, Inverse evaders green, Exponential "
         "purple, desired positions as red contours, trajectories since the clock "
         "started.*\n\n";
  out += "![Fig. 6 (Robotarium)](" + d +
         "/fig6-robotarium.png)\n\n*Fig. 6 style: 3 herders and 2 heterogeneous evaders "
         "(Inverse green, Exponential purple) on time-varying references; left the initial "
         "configuration, right the final one with the desired (red) and performed paths.*\n\n";
  return out;
}

/// The Robotarium emulation (closed_loop/robotarium/...): per experiment and
/// design.
std::string RobotariumEmulation(const ResultsIndex& index) {
  if (index.WithPrefix("closed_loop/robotarium/").empty() &&
      index.WithPrefix("qp/barrier/").empty()) {
    return "";
  }
  std::string out = "## Robotarium emulation (paper Sec. V)\n\n";
  out +=
      "The paper's real-robot experiments emulated (docs/robotarium_emulation.md): GRITSBot X "
      "unicycles at T = 33 ms, v_max = 0.2 m/s, velocities clipped to keep every robot within "
      "±1.5 m × ±0.9 m, the single-integrator and unicycle barrier certificates (0.14 m, gain "
      "30), wheel saturation, after an initialisation that drives the robots to their start "
      "poses. One run per row, the scenario files as written; implicit rows use each backend "
      "under the warm-start profile with the files' k_max = 20. Checks count experiment samples "
      "(after the initialisation) with a robot outside the arena, two robots closer than "
      "0.11 m, or a wheel command above 12.5 rad/s before saturation. Barrier: share of samples "
      "in which a certificate changed the command. Why the final errors differ from the "
      "paper's figures: docs/reproduction.md.\n\n";
  out += Header({"experiment", "design", "method", "success", "final error max (m)",
                 "settling (s)", "outside / too close / wheel", "barrier active", "init (s)",
                 "τ̄ (µs)", "k̄", "failures", "run (ms)"});
  for (const char* exp : bench_names::kRobotariumExperiments) {
    std::vector<std::pair<std::string, std::string>> rows = {
        {bench_names::RobotariumExplicit(exp), "euler"}};
    for (const std::string& solver : index.solvers()) {
      rows.push_back({bench_names::RobotariumImplicit(exp, solver, Profiles().front()), solver});
    }
    for (const auto& [name, method] : rows) {
      const BenchmarkSummary& s = index.Get(name);
      const bool implicit = name.find("/implicit/") != std::string::npos;
      if (!s.present) continue;
      if (!s.ok) {
        out += Row({exp, implicit ? "implicit" : "explicit", "`" + method + "`", NotRun(s), "",
                    "", "", "", "", "", "", "", ""});
        continue;
      }
      const double settle = s.Get("settling_time");
      out += Row({exp, implicit ? "implicit" : "explicit", "`" + method + "`",
                  s.Get("success") == 1 ? "yes" : "**no**", Num(s.Get("final_error_max")),
                  settle < 0 ? "—" : Num(settle),
                  Int(s.Get("outside_arena")) + " / " + Int(s.Get("too_close")) + " / " +
                      Int(s.Get("wheel_limit")),
                  Num(s.Get("barrier_active_fraction")), Num(s.Get("initialisation_time")),
                  Us(s.Get("tau_mean")), Num(s.Get("k_mean")), Int(s.Get("failures")),
                  Ms(s.real_time_s)});
    }
  }
  out += "\n";
  const std::vector<std::string> qp = index.WithPrefix("qp/barrier/");
  if (qp.empty()) return out;
  out +=
      "### Barrier-certificate QP\n\n"
      "One single-integrator certificate per iteration (building the QP and "
      "solving it: minimise ‖v − v̂‖² over the 2N stacked velocities subject "
      "to one constraint per pair of robots) on 64 seeded clustered "
      "configurations of N robots with velocities aimed at the cluster "
      "centre, so that many constraints are active (docs/robotarium.md). "
      "Time: median wall time per certificate over the repetitions.\n\n";
  out += Header({"QP solver", "N", "constraints", "µs per certificate",
                 "active constraints", "QP iterations", "changed", "optimal"});
  for (const std::string& name : qp) {
    const BenchmarkSummary& s = index.Get(name);
    // qp/barrier/<qp-solver>/N:<n>
    const std::string rest = name.substr(std::string("qp/barrier/").size());
    const std::string solver = rest.substr(0, rest.find('/'));
    const std::string n = rest.substr(rest.find("N:") + 2);
    if (!s.ok) {
      out += Row({"`" + solver + "`", n, "", NotRun(s), "", "", "", ""});
      continue;
    }
    out += Row({"`" + solver + "`", n, Int(s.Get("constraints")),
                Us(s.real_time_s), Num(s.Get("active")),
                Num(s.Get("qp_iterations")), Num(s.Get("changed")),
                Num(s.Get("success"))});
  }
  return out + "\n";
}

std::string Errors(const ResultsIndex& index) {
  std::string out;
  for (const std::string& name : index.results().BaseNames()) {
    const BenchmarkSummary& s = index.Get(name);
    if (!s.ok) out += "- `" + name + "`: " + s.error + "\n";
  }
  if (out.empty()) return "";
  return "## Benchmarks that did not run\n\nInfrastructure limits (a backend "
         "not built in, a square-only backend on a wide herd), not solver "
         "failures — those are counted in the tables above.\n\n" +
         out + "\n";
}

}  // namespace

std::string FormatReport(const ResultsIndex& index, const ReportLinks& links) {
  const auto& r = index.results();
  std::string out = "# herdbench benchmark report\n\n";
  out += "Generated by `herdbench report` from `" + links.results_file +
         "` (" + r.Context("suite_mode", "unknown") + " suite, commit `" +
         r.Context("herdbench_commit", "unknown") + "`, " +
         r.Context("date", "date unknown") +
         "). Regenerating from the same file gives this same text.\n\n";
  out += "Contents: environment · Table II for every backend and profile · closed-loop "
         "summary · closed-loop success rate · replay speed · performance profile · Jacobian methods · "
         "scaling · the floor · test set · wrapper overhead · performance goals · Robotarium emulation · "
         "figures.\n\n";
  out += Environment(index, links);
  out += TableII(index);
  out += ClosedLoopSummary(index);
  out += MonteCarloSuccess(index);
  out += Replay(index);
  out += Profile(index, links);
  out += Jacobians(index);
  out += Scaling(index, links);
  out += Floor(index);
  out += TestSetSection(index, links);
  out += WrapperOverhead(index);
  out += Goals(index);
  out += RobotariumEmulation(index);
  out += Figures(links);
  out += Errors(index);
  return out;
}

}  // namespace herdbench::report
