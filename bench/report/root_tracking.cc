#include "bench/report/root_tracking.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "bench/benchmark_names.h"
#include "bench/report/markdown_table.h"
#include "bench/report/report_format.h"
#include <herdbench/sim/metrics/metric_schema.h>
#include <herdbench/sim/closed_loop/root_tracking.h>
#include <herdbench/sim/scenario/scenario.h>

namespace herdbench::report {
namespace {

namespace counter = bench_names::counter;

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = text.find('/', start);
    parts.push_back(text.substr(start, slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return parts;
}

double Rate(const TrackingRow& r) { return r.summary->Get(counter::kSuccessRate); }
double CiLow(const TrackingRow& r) {
  return r.summary->Get(counter::kSuccessCiLow);
}
double Tau(const TrackingRow& r) {
  return r.summary->Get(counter::kMedianTauMean);
}

/// The goal on one herd, against that herd's explicit rate.
bool MeetsGoal(const TrackingRow& r, double explicit_rate) {
  return Rate(r) >= kTrackingGoalRate && CiLow(r) >= kTrackingGoalCiLow &&
         !(Rate(r) < explicit_rate) && Tau(r) >= 0 &&
         Tau(r) <= kTrackingGoalTauS;
}

std::string Method(const TrackingRow& r) { return "`" + r.method + "`"; }

/// A setting as written in a scenario file ("1", "0.01", "3").
std::string Plain(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

std::vector<TrackingRow> TrackingRows(const ResultsIndex& index) {
  std::vector<TrackingRow> rows;
  for (const std::string& name :
       index.WithPrefix(bench_names::kTrackingFamily)) {
    // tracking/<scenario>/implicit/<solver>/<predictor>/<limit>,
    // tracking/<scenario>/explicit/<integrator>, tracking/<scenario>/recommended
    const std::vector<std::string> parts = Split(name);
    if (parts.size() < 3) continue;
    TrackingRow row;
    row.name = name;
    row.scenario = parts[1];
    if (parts[2] == "implicit" && parts.size() == 6) {
      row.solver = parts[3];
      row.predictor = parts[4];
      row.step_limit = parts[5];
      row.method = row.solver + " / " + row.predictor + " / " + row.step_limit;
    } else if (parts[2] == "explicit" && parts.size() == 4) {
      row.method = "explicit (" + parts[3] + ")";
    } else if (parts[2] == "recommended") {
      row.method = "recommended";
    } else {
      continue;
    }
    row.summary = &index.Get(name);
    rows.push_back(row);
  }
  return rows;
}

std::string FormatRootTrackingCsv(const std::vector<TrackingRow>& rows) {
  std::string out = "scenario,method,runs,successes,rate,ci_low,ci_high\n";
  char line[320];
  for (const TrackingRow& r : rows) {
    if (!r.summary->ok) continue;
    std::snprintf(line, sizeof line, "%s,%s,%.0f,%.0f,%.9g,%.9g,%.9g\n",
                  r.scenario.c_str(), r.method.c_str(),
                  r.summary->Get(counter::kRuns),
                  r.summary->Get(counter::kSuccesses), Rate(r), CiLow(r),
                  r.summary->Get(counter::kSuccessCiHigh));
    out += line;
  }
  return out;
}

std::string RootTracking(const ResultsIndex& index, const ReportLinks& links) {
  const std::vector<TrackingRow> rows = TrackingRows(index);
  if (rows.empty()) return "";
  const auto& results = index.results();
  const ScenarioController defaults;  // the grid runs the scenario defaults
  std::string out = "## Root tracking\n\n";
  out +=
      "Which root the implicit controller follows. Every row is a Monte "
      "Carlo experiment of N = " +
      results.Context("tracking_runs", "?") +
      " runs of a Table I scenario file as written (the paper's T = 10 ms, "
      "k_max = 20, ε = 1 mm; converged at ‖h‖ ≤ 1 cm/s) with the backend, the predictor (where each "
      "solve starts) and the step limit (how far one solve may move the "
      "herders) set, from the same perturbed starts (radius " +
      results.Context("montecarlo_perturb", "?") + " m, seed " +
      results.Context("montecarlo_seed", "?") +
      ") as the explicit design's row. `reachable-box` bounds every "
      "coordinate to κ v_max T (κ = " +
      Plain(defaults.step_limit_factor) +
      ", the scenario default) and runs on the backends that take bounds; "
      "`penalty` minimises ‖h‖² + μ‖u − u_pred‖² (μ = " +
      Plain(defaults.penalty_weight) +
      " s⁻², the scenario default) on the least-squares backends, and a "
      "sample that ends on the penalty's compromise counts as unconverged. "
      "`nearest` is a slow reference, not a predictor: at every sample it "
      "solves from u_k, the last root and " +
      std::to_string(defaults.multistart_starts - 2) +
      " fixed points within " + Plain(defaults.multistart_radius) +
      " m of each herder, and keeps the converged root nearest the herders. "
      "Tracking columns are medians over the runs of each run's value: the "
      "95th percentile of the distance from the herders to the root (root "
      "jump), the share of samples whose command saturated, and the samples "
      "whose root moved by more than " +
      Plain(kBranchSwitchReach) +
      " v_max T (branch switches). τ̄ is the mean solve time per sample (the "
      "reference's sums its solves).\n\n";
  std::vector<std::string> scenarios;
  for (const TrackingRow& r : rows) {
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) ==
        scenarios.end()) {
      scenarios.push_back(r.scenario);
    }
  }
  // Per herd: the explicit rate, the best implicit row, the goal's rows.
  std::map<std::string, double> explicit_rate;
  std::map<std::string, const TrackingRow*> best, reference;
  std::map<std::string, std::vector<std::string>> goal_methods;
  for (const TrackingRow& r : rows) {
    if (!r.summary->ok) continue;
    if (r.method.rfind("explicit", 0) == 0) explicit_rate[r.scenario] = Rate(r);
    if (r.predictor == "nearest") reference[r.scenario] = &r;
  }
  for (const TrackingRow& r : rows) {
    if (!r.summary->ok || r.method.rfind("explicit", 0) == 0 ||
        r.predictor == "nearest") {
      continue;
    }
    const TrackingRow*& b = best[r.scenario];
    if (b == nullptr || Rate(r) > Rate(*b) ||
        (Rate(r) == Rate(*b) && Tau(r) < Tau(*b))) {
      b = &r;
    }
    const auto e = explicit_rate.find(r.scenario);
    if (e != explicit_rate.end() && MeetsGoal(r, e->second)) {
      goal_methods[r.scenario].push_back(r.method);
    }
  }
  for (const std::string& scenario : scenarios) {
    out += "### " + ScenarioTitle(scenario) + "\n\n";
    out += Header({"method", "N", "successes", "success rate [95 % interval]",
                   "settled and stayed", "failures by class",
                   "median final error max (m)", "root jump p95 (m)",
                   "saturated share", "branch switches", "median τ̄ (µs)"});
    for (const TrackingRow& r : rows) {
      if (r.scenario != scenario) continue;
      const BenchmarkSummary& s = *r.summary;
      if (!s.ok) {
        out += Row({Method(r), NotRun(s), "", "", "", "", "", "", "", "", ""});
        continue;
      }
      out += Row({Method(r), Int(s.Get(counter::kRuns)), Successes(s),
                  RateWithInterval(s), StayedRateWithInterval(s),
                  FailureClasses(s), Median(s.Get(counter::kMedianFinalErrorMax)),
                  Median(s.Get(counter::kMedianRootJumpP95)),
                  Median(s.Get(counter::kMedianSaturatedShare)),
                  Median(s.Get(counter::kMedianBranchSwitches)),
                  Median(s.Get(counter::kMedianTauMean), 1e6)});
    }
    out += "\n";
  }

  // Each backend's best configuration (its highest Monte Carlo rate, then
  // the lower tau) as one unperturbed closed loop: Table II's experiment.
  bool any_closed_loop = false;
  std::string closed;
  closed += "### The unperturbed closed loop of each backend's best "
            "configuration\n\n";
  closed +=
      "Table II's experiment (the scenario's own start, one run) with the "
      "configuration whose Monte Carlo rate above is the backend's highest.\n\n";
  closed += Header({"herd", "configuration", "Monte Carlo rate", "success",
                    "final error max (m)", "k̄", "τ̄ (µs)", "root jump p95 (m)",
                    "saturated share", "unconverged samples"});
  for (const std::string& scenario : scenarios) {
    std::vector<std::string> solvers;
    for (const TrackingRow& r : rows) {
      if (r.scenario == scenario && !r.solver.empty() &&
          r.predictor != "nearest" &&
          std::find(solvers.begin(), solvers.end(), r.solver) == solvers.end()) {
        solvers.push_back(r.solver);
      }
    }
    for (const std::string& solver : solvers) {
      const TrackingRow* top = nullptr;
      for (const TrackingRow& r : rows) {
        if (r.scenario != scenario || r.solver != solver ||
            r.predictor == "nearest" || !r.summary->ok) {
          continue;
        }
        if (top == nullptr || Rate(r) > Rate(*top) ||
            (Rate(r) == Rate(*top) && Tau(r) < Tau(*top))) {
          top = &r;
        }
      }
      if (top == nullptr) continue;
      const BenchmarkSummary& c = index.Get(bench_names::TrackingClosedLoop(
          scenario, top->solver, top->predictor, top->step_limit));
      if (!c.present) continue;
      any_closed_loop = true;
      if (!c.ok) {
        closed += Row({ScenarioTitle(scenario), Method(*top), Num(Rate(*top)),
                       NotRun(c), "", "", "", "", "", ""});
        continue;
      }
      // status:<name> counters are shares of the samples; a run without a
      // converged sample has no status:converged counter.
      const double converged =
          c.Get(std::string(bench_names::kStatusPrefix) + "converged");
      closed += Row({ScenarioTitle(scenario), Method(*top), Num(Rate(*top)),
                     c.Get(counter::kSuccess) > 0 ? "yes" : "no",
                     Num(c.Get(counter::kFinalErrorMax)),
                     Num(c.Get(counter::kKMean)), Us(c.Get(counter::kTauMean)),
                     Num(c.Get(counter::kRootJumpP95)),
                     Num(c.Get(counter::kSaturatedShare)),
                     Num(1.0 - (std::isnan(converged) ? 0.0 : converged))});
    }
  }
  if (any_closed_loop) {
    out += closed +
           "\nUnconverged samples: ‖h‖ above the tolerance at the returned "
           "point; under `penalty` these are the samples that ended on the "
           "penalty's compromise.\n\n";
  }

  // The recommended configuration on the Robotarium experiments, next to
  // the same backend's plain row of the Robotarium family.
  bool any_robot = false;
  std::string robot =
      "### The recommended configuration on the Robotarium experiments\n\n";
  robot +=
      "The emulated Robotarium experiments (warm-start, the family's "
      "per-solve time limit) with the recommended configuration's overrides, "
      "next to the same backend's row without them.\n\n";
  robot += Header({"experiment", "run", "success", "final error max (m)",
                   "τ̄ (µs)", "deadline misses", "root jump p95 (m)",
                   "saturated share"});
  const std::string robot_prefix =
      std::string(bench_names::kTrackingFamily) + "robotarium/";
  for (const std::string& name : index.WithPrefix(robot_prefix)) {
    // tracking/robotarium/<experiment>/<solver>/recommended
    const std::vector<std::string> parts = Split(name);
    if (parts.size() != 5 || parts[4] != "recommended") continue;
    const std::string& exp = parts[2];
    const std::string& solver = parts[3];
    any_robot = true;
    const auto line = [&](const std::string& what, const BenchmarkSummary& s) {
      if (!s.ok) {
        robot += Row({exp, what, NotRun(s), "", "", "", "", ""});
        return;
      }
      robot += Row({exp, what, s.Get(counter::kSuccess) > 0 ? "yes" : "no",
                    Num(s.Get(counter::kFinalErrorMax)),
                    Us(s.Get(counter::kTauMean)),
                    Int(s.Get(counter::kDeadlineMisses)),
                    Num(s.Get(counter::kRootJumpP95)),
                    Num(s.Get(counter::kSaturatedShare))});
    };
    line("recommended (`" + solver + "`)", index.Get(name));
    const BenchmarkSummary& plain = index.Get(bench_names::RobotariumImplicit(
        exp, solver, bench_names::kProfiles[0]));
    if (plain.present) line("`" + solver + "` without it", plain);
  }
  if (any_robot) out += robot + "\n";

  // The replay's recorded inputs under the step limits, next to the plain
  // replay of the same backend.
  const std::string replay_prefix =
      std::string(bench_names::kTrackingFamily) + "replay/";
  std::string replay =
      "### Solve cost under the step limits, on the replay's inputs\n\n"
      "The replay's recorded sequence of each herd (mid level, warm-start): "
      "every solve starts at the recorded u_k, bounded to one sample's reach "
      "or penalised towards it. Converged: ‖h‖ within the level's tolerance "
      "at the returned point, so under a step limit only the samples with a "
      "root within reach (box), or whose compromise is a root (penalty), "
      "count.\n\n";
  replay += Header({"herd", "backend", "step limit", "converged share",
                    "τ mean (µs)", "τ median (µs)", "iterations per solve"});
  bool any_replay = false;
  std::vector<std::string> replay_plain_done;
  for (const std::string& name : index.WithPrefix(replay_prefix)) {
    // tracking/replay/<scenario>/<solver>/<step_limit>
    const std::vector<std::string> parts = Split(name);
    if (parts.size() != 5) continue;
    const std::string &scenario = parts[2], &solver = parts[3];
    const auto line = [&](const std::string& limit, const BenchmarkSummary& r) {
      if (!r.ok) {
        replay += Row({ScenarioTitle(scenario), "`" + solver + "`", limit,
                       NotRun(r), "", "", ""});
        return;
      }
      replay += Row({ScenarioTitle(scenario), "`" + solver + "`", limit,
                     Num(r.Get(counter::kSuccessRate)),
                     Us(r.Get(counter::kTauMean)),
                     Us(r.Get(counter::kTauMedian)),
                     Num(r.Get(counter::kSolverIterations))});
    };
    const std::string key = scenario + "/" + solver;
    if (std::find(replay_plain_done.begin(), replay_plain_done.end(), key) ==
        replay_plain_done.end()) {
      replay_plain_done.push_back(key);
      const BenchmarkSummary& plain =
          index.Get(bench_names::Replay(scenario, solver, bench_names::kProfiles[0],
                                        bench_names::kDefaultLevel));
      if (plain.present) line("none", plain);
    }
    any_replay = true;
    line(parts[4], index.Get(name));
  }
  if (any_replay) out += replay + "\n";

  // The verdict, from the rows above.
  out += "### Verdict\n\n";
  out += "Goal: a tracked implicit configuration with success ≥ " +
         Num(kTrackingGoalRate) + " (Wilson lower bound ≥ " +
         Num(kTrackingGoalCiLow) +
         ") on both herds, at least the explicit design's rate on each, at a "
         "median τ̄ ≤ " +
         Num(kTrackingGoalTauS * 1e6) + " µs.\n\n";
  std::vector<std::string> on_all;
  if (!scenarios.empty()) {
    for (const std::string& m : goal_methods[scenarios.front()]) {
      bool everywhere = true;
      for (const std::string& sc : scenarios) {
        const auto& list = goal_methods[sc];
        everywhere = everywhere &&
                     std::find(list.begin(), list.end(), m) != list.end();
      }
      if (everywhere) on_all.push_back(m);
    }
  }
  if (!on_all.empty()) {
    out += "Reached by:";
    for (const std::string& m : on_all) out += " `" + m + "`";
    out += ".\n\n";
  } else {
    out += "No configuration in the grid reaches it.";
    for (const std::string& sc : scenarios) {
      const TrackingRow* b = best[sc];
      if (b == nullptr) continue;
      out += " " + ScenarioTitle(sc) + ": best implicit " + Method(*b) + " " +
             RateWithInterval(*b->summary) + " at " +
             Median(Tau(*b), 1e6) + " µs";
      const auto e = explicit_rate.find(sc);
      if (e != explicit_rate.end()) {
        out += ", explicit design " + Num(e->second);
      }
      out += ".";
    }
    out += "\n\n";
  }
  for (const std::string& sc : scenarios) {
    const auto it = reference.find(sc);
    if (it == reference.end()) continue;
    const BenchmarkSummary& s = *it->second->summary;
    const double reach =
        s.Get(metrics::CounterName(metrics::Metric::kVMax)) *
        s.Get(metrics::CounterName(metrics::Metric::kSampleTime));
    const double saturated = s.Get(counter::kMedianSaturatedShare);
    out += "What limits it, " + ScenarioTitle(sc) +
           ": the multi-start reference " + Method(*it->second) +
           " succeeds in " + Int(s.Get(counter::kSuccesses)) + " of " +
           Int(s.Get(counter::kRuns)) + " runs (" + RateWithInterval(s) +
           "). In its median run a share " + Median(saturated) +
           " of the samples saturated, i.e. had no root found with all herders "
           "within one sample's reach v_max T = " +
           Num(reach * 1e3) +
           " mm, and the 95th percentile of the distance to "
           "the nearest root found is " +
           Median(s.Get(counter::kMedianRootJumpP95)) + " m";
    const auto e = explicit_rate.find(sc);
    if (saturated >= 0.5) {
      out +=
          ": for most samples no reachable root exists, so choosing the "
          "nearest root cannot keep the herders on a root path";
      if (e != explicit_rate.end() && s.Get(counter::kSuccessRate) < e->second) {
        out += ", and it succeeds less often than the explicit design (" +
               Num(e->second) + ")";
      }
    }
    out += ".\n\n";
  }
  if (links.figures) {
    out += "![Root tracking success rates](" + links.figures_dir +
           "/root-tracking.png)\n\n*Monte Carlo success rate with its 95 % "
           "Wilson interval per configuration of the grid; left Inverse, "
           "right Exponential; dashed: the explicit design's rate, dotted: "
           "the goal's rate.*\n\n";
  }
  return out;
}

}  // namespace herdbench::report
