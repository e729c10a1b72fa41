// The closing sections of REPORT.md: the performance goals, the Robotarium
// emulation, the figures and the errors.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "bench/benchmark_names.h"
#include "bench/report/floor_data.h"
#include "bench/report/markdown_table.h"
#include "bench/report/report_format.h"
#include "bench/report/report_sections.h"

namespace herdbench::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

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
  const bool rates = !index.WithPrefix(bench_names::kMonteCarloFamily).empty();
  constexpr double kReliable = 0.9;
  double best = kNaN, best_rate = kNaN;
  std::string best_name, best_rate_name;
  for (const std::string& solver : index.solvers()) {
    for (const std::string& profile : Profiles()) {
      const BenchmarkSummary& s =
          index.Get(TableIIName("table1-inverse", solver, profile, 10));
      const std::string name = "`" + solver + "`, " + profile;
      bool reliable = s.ok && s.Get(bench_names::counter::kSuccess) == 1;
      if (rates) {
        const BenchmarkSummary& mc = index.Get(
            bench_names::MonteCarloImplicit("table1-inverse", solver, profile));
        const double rate =
            mc.ok ? mc.Get(bench_names::counter::kSuccessRate) : kNaN;
        if (!std::isnan(rate) && (std::isnan(best_rate) || rate > best_rate)) {
          best_rate = rate;
          best_rate_name = name + ": " + RateWithInterval(mc) +
                           ", N = " + Int(mc.Get(bench_names::counter::kRuns));
        }
        reliable = s.ok && rate >= kReliable;
      }
      if (!reliable) continue;
      const double tau = s.Get(bench_names::counter::kTauMean);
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
    const double per_it = PerIterationSeconds(index.Get(
        TableIIName("table1-inverse", solver, Profiles().front(), 10)));
    out += Row({"`" + solver + "` τ̄ / k̄ ≤ " + Num(goal * 1e6) +
                    " µs per iteration (same run)",
                std::isnan(per_it) ? "n/a"
                                   : Us(per_it) + " µs (" +
                                         Ratio(per_it / floor_5x5) + " floor)",
                verdict(per_it, goal)});
  }
  const BenchmarkSummary& euler =
      index.Get(bench_names::ClosedLoopExplicit("table1-inverse", "euler", 10));
  const double euler_tau =
      euler.ok ? euler.Get(bench_names::counter::kTauMean) : kNaN;
  out +=
      Row({"explicit `euler` τ̄ ≤ 0.8 µs per sample (table1-inverse, "
           "T = 10 ms)",
           std::isnan(euler_tau) ? "n/a" : Us(euler_tau) + " µs",
           verdict(euler_tau, 0.8e-6)});
  for (const std::string& name : index.WithPrefix(bench_names::kDirectFamily)) {
    const std::string rest =
        name.substr(std::string(bench_names::kDirectFamily).size());
    const BenchmarkSummary& d = index.Get(name);
    const BenchmarkSummary& w = index.Get(bench_names::kWrappedFamily + rest);
    const bool same_work = d.ok && w.ok &&
                           d.Get(bench_names::counter::kSolverIterations) ==
                               w.Get(bench_names::counter::kSolverIterations);
    const double r = same_work ? w.real_time_s / d.real_time_s : kNaN;
    out +=
        Row({"`" + rest.substr(0, rest.find('/')) + "` wrapped ≤ 1.5× direct",
             same_work ? Ratio(r) : "n/a",
             same_work ? verdict(r, 1.5)
                       : "not comparable: the direct call does different "
                         "work (iterations differ)"});
  }
  double best100 = kNaN;
  std::string best100_name;
  for (const std::string& solver : index.solvers()) {
    const BenchmarkSummary& s =
        index.Get(bench_names::Scaling(solver, 100, 100));
    if (!s.ok || s.Get(bench_names::counter::kSuccessRate) < 1) continue;
    const double tau = s.Get(bench_names::counter::kTauMedian);
    if (std::isnan(best100) || tau < best100) {
      best100 = tau;
      best100_name = solver;
    }
  }
  out +=
      Row({"m = n = 100 ≤ 3 ms per solve (best backend, every solve converged)",
           std::isnan(best100) ? "n/a (not in this run)"
                               : Ms(best100) + " ms (`" + best100_name + "`)",
           verdict(best100, 3e-3)});
  // Instruction counts exist in `herdbench baseline` files only.
  const BenchmarkSummary& instructions = index.Get("instructions/lm");
  const double count =
      instructions.ok ? instructions.Get(bench_names::counter::kInstructions)
                      : kNaN;
  constexpr double kLmInstructionsBefore = 1653729;  // before the floor work
  out += Row(
      {"`lm` callgrind instructions of the gate workload ≤ 55 % of "
       "1,653,729",
       std::isnan(count) ? "n/a (measured by `herdbench baseline`)"
                         : Int(count) + " (" +
                               Num(100 * count / kLmInstructionsBefore) + " %)",
       std::isnan(count) ? "not measured in this file"
                         : verdict(count, 0.55 * kLmInstructionsBefore)});
  // The Robotarium emulation's barrier certificate (qp/barrier/...).
  const BenchmarkSummary& qp =
      index.Get(bench_names::QpBarrier("active-set", 8));
  if (qp.present) {
    const double t = qp.ok ? qp.real_time_s : kNaN;
    out +=
        Row({"single-integrator barrier certificate ≤ 20 µs at N = 8 "
             "(`active-set`, wall time per certificate)",
             std::isnan(t) ? NotRun(qp) : Us(t) + " µs", verdict(t, 20e-6)});
  }
  out +=
      "\nWhere a goal is missed, results/notes/performance-log-2026-12.md says "
      "why (profiles, as of December 2026).\n\n";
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
  out +=
      "![Fig. 5 (Robotarium)](" + d +
      "/fig5-robotarium.png)\n\n*Fig. 5 style, Robotarium emulation with the "
      "explicit "
      "design: (a) 3 Inverse, (b) 3 Exponential, (c) 2 Inverse + 1 "
      "Exponential, (d) 2 "
      "Inverse + 2 Exponential evaders (4 herders). Robots as 0.11 m discs "
      "with heading "
      "ticks at the end of the run, herders blue, Inverse evaders green, "
      "Exponential "
      "purple, desired positions as red contours, trajectories since the clock "
      "started.*\n\n";
  out += "![Fig. 6 (Robotarium)](" + d +
         "/fig6-robotarium.png)\n\n*Fig. 6 style: 3 herders and 2 "
         "heterogeneous evaders "
         "(Inverse green, Exponential purple) on time-varying references; left "
         "the initial "
         "configuration, right the final one with the desired (red) and "
         "performed paths.*\n\n";
  return out;
}

/// The Robotarium emulation (closed_loop/robotarium/...): per experiment and
/// design.
std::string RobotariumEmulation(const ResultsIndex& index) {
  if (index.WithPrefix(bench_names::kRobotariumFamily).empty() &&
      index.WithPrefix(bench_names::kQpBarrierFamily).empty()) {
    return "";
  }
  std::string out = "## Robotarium emulation (paper Sec. V)\n\n";
  out +=
      "The paper's real-robot experiments emulated "
      "(docs/robotarium_emulation.md): GRITSBot X "
      "unicycles at T = 33 ms, v_max = 0.2 m/s, velocities clipped to keep "
      "every robot within "
      "±1.5 m × ±0.9 m, the single-integrator and unicycle barrier "
      "certificates (0.14 m, gain "
      "30), wheel saturation, after an initialisation that drives the robots "
      "to their start "
      "poses. One run per row, the scenario files as written; implicit rows "
      "use each backend "
      "under the warm-start profile with the files' k_max = 20. Checks count "
      "experiment samples "
      "(after the initialisation) with a robot outside the arena, two robots "
      "closer than "
      "0.11 m, or a wheel command above 12.5 rad/s before saturation. Barrier: "
      "share of samples "
      "in which a certificate changed the command. Why the final errors differ "
      "from the "
      "paper's figures: docs/reproduction.md.\n\n";
  out += Header({"experiment", "design", "method", "success",
                 "final error max (m)", "settling (s)",
                 "outside / too close / wheel", "barrier active", "init (s)",
                 "τ̄ (µs)", "k̄", "failures", "run (ms)"});
  for (const char* exp : bench_names::kRobotariumExperiments) {
    std::vector<std::pair<std::string, std::string>> rows = {
        {bench_names::RobotariumExplicit(exp), "euler"}};
    for (const std::string& solver : index.solvers()) {
      rows.push_back(
          {bench_names::RobotariumImplicit(exp, solver, Profiles().front()),
           solver});
    }
    for (const auto& [name, method] : rows) {
      const BenchmarkSummary& s = index.Get(name);
      const bool implicit = name.find("/implicit/") != std::string::npos;
      if (!s.present) continue;
      if (!s.ok) {
        out += Row({exp, implicit ? "implicit" : "explicit", "`" + method + "`",
                    NotRun(s), "", "", "", "", "", "", "", "", ""});
        continue;
      }
      const double settle = s.Get(bench_names::counter::kSettlingTime);
      out +=
          Row({exp, implicit ? "implicit" : "explicit", "`" + method + "`",
               s.Get(bench_names::counter::kSuccess) == 1 ? "yes" : "**no**",
               Num(s.Get(bench_names::counter::kFinalErrorMax)),
               settle < 0 ? "—" : Num(settle),
               Int(s.Get(bench_names::counter::kOutsideArena)) + " / " +
                   Int(s.Get(bench_names::counter::kTooClose)) + " / " +
                   Int(s.Get(bench_names::counter::kWheelLimit)),
               Num(s.Get(bench_names::counter::kBarrierActiveFraction)),
               Num(s.Get(bench_names::counter::kInitialisationTime)),
               Us(s.Get(bench_names::counter::kTauMean)),
               Num(s.Get(bench_names::counter::kKMean)),
               Int(s.Get(bench_names::counter::kFailures)), Ms(s.real_time_s)});
    }
  }
  out += "\n";
  const std::vector<std::string> qp =
      index.WithPrefix(bench_names::kQpBarrierFamily);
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
    const std::string rest =
        name.substr(std::string(bench_names::kQpBarrierFamily).size());
    const std::string solver = rest.substr(0, rest.find('/'));
    const std::string n = rest.substr(rest.find("N:") + 2);
    if (!s.ok) {
      out += Row({"`" + solver + "`", n, "", NotRun(s), "", "", "", ""});
      continue;
    }
    out += Row({"`" + solver + "`", n,
                Int(s.Get(bench_names::counter::kConstraints)),
                Us(s.real_time_s), Num(s.Get(bench_names::counter::kActive)),
                Num(s.Get(bench_names::counter::kQpIterations)),
                Num(s.Get(bench_names::counter::kChanged)),
                Num(s.Get(bench_names::counter::kSuccess))});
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

}  // namespace herdbench::report
