// REPORT.md's verdicts: "Which backend?" (first), the test set's paired
// rankings with ties, "Known limitations" and the settings table. Every
// number comes from the results file (labels, counters, context).

#include <cstdio>
#include <set>

#include "bench/benchmark_names.h"
#include "bench/compare/paired_tests.h"
#include "bench/report/markdown_table.h"
#include "bench/report/report_format.h"
#include "bench/report/report_sections.h"
#include "bench/report/testset_rankings.h"
#include "bench/testset/test_set_runner.h"

namespace herdbench::report {
namespace {

using testset::DistanceClass;
using testset::ModelClass;
using testset::ProblemClass;

double TestSetTimeLimit() {
  return testset::RunSettings{}.time_limit_s;
}

std::string P(double p) {
  char text[32];
  if (p < 1e-4) {
    std::snprintf(text, sizeof text, "%.1e", p);
  } else {
    std::snprintf(text, sizeof text, "%.3g", p);
  }
  return text;
}

std::string Code(const std::string& key) {
  return "`" + key + "`";
}

std::string Rate(const compare::RankedEntry& e) {
  return std::to_string(e.solved) + "/" + std::to_string(e.problems) + " = " +
         Num(e.success_rate) + " [" + Num(e.ci_low) + ", " + Num(e.ci_high) +
         "]";
}

struct Class {
  std::string title;
  std::function<bool(const ProblemClass&)> accept;
};

std::vector<Class> AnswerClasses() {
  std::vector<Class> out;
  const std::pair<bool, const char*> shapes[] = {{false, "square"},
                                                 {true, "wide"}};
  const std::pair<ModelClass, const char*> models[] = {
      {ModelClass::kInverse, "Inverse"},
      {ModelClass::kExponential, "Exponential"},
      {ModelClass::kMixed, "mixed"}};
  const std::pair<DistanceClass, const char*> distances[] = {
      {DistanceClass::kNear, "near"},
      {DistanceClass::kMid, "mid"},
      {DistanceClass::kFar, "far"}};
  for (const auto& [wide, shape] : shapes) {
    for (const auto& [model, model_name] : models) {
      for (const auto& [distance, distance_name] : distances) {
        out.push_back(
            {std::string(shape) + " · " + model_name + " · " + distance_name,
             [wide = wide, model = model,
              distance = distance](const ProblemClass& c) {
               return c.wide() == wide && c.model == model &&
                      c.distance == distance;
             }});
      }
    }
  }
  return out;
}

/// The answer for one class: the recommendation and why.
std::vector<std::string> AnswerRow(const ClassRanking& cr,
                                   const std::vector<EntryOutcomes>& entries) {
  const auto& r = cr.ranking.entries;
  if (r.empty() || cr.problems.empty()) {
    return {cr.title, "—", "no problems", "", "", ""};
  }
  const compare::RankedEntry& best = r.front();
  // The entries no test tells apart from the best, on success and time.
  std::vector<std::string> tied = {Code(best.key)};
  for (std::size_t i = 1; i < r.size(); ++i) {
    if (r[i].success_group == best.success_group &&
        r[i].time_tie_with_fastest) {
      tied.push_back(Code(r[i].key));
    }
  }
  std::string verdict;
  if (tied.size() == 1) {
    verdict = Code(best.key);
  } else {
    verdict = "no significant difference between ";
    const std::size_t shown = std::min<std::size_t>(tied.size(), 4);
    for (std::size_t i = 0; i < shown; ++i) {
      verdict += (i == 0                                   ? ""
                  : i + 1 == shown && shown == tied.size() ? " and "
                                                           : ", ") +
                 tied[i];
    }
    if (tied.size() > shown) {
      verdict += " and " + std::to_string(tied.size() - shown) + " more";
    }
  }
  std::string against = "—";
  if (r.size() > 1) {
    std::map<std::string, std::vector<compare::PairedOutcome>> o;
    for (const EntryOutcomes& e : entries) {
      const std::string key = e.solver + "/" + e.profile;
      if (key != best.key && key != r[1].key) continue;
      for (int i : cr.problems) {
        const auto& pr = e.results.at(i);
        o[key].push_back({pr.solved, pr.time_s});
      }
    }
    const compare::PairComparison c =
        compare::ComparePaired(o[best.key], o[r[1].key]);
    against = Code(r[1].key) + ": success p = " + P(c.success_p) + " (" +
              std::to_string(c.a_only) + " vs " + std::to_string(c.b_only) +
              " discordant), time p = " + P(c.time_p) + " on " +
              std::to_string(c.both_solved) + " solved by both";
  }
  return {cr.title,   verdict,
          Rate(best), Us(best.sgm_time_s),
          against,    std::to_string(cr.problems.size())};
}

std::string RankingTable(const ClassRanking& cr) {
  std::string out =
      Header({"group", "entry", "solved [95 % interval]", "SGM time (µs)",
              "success p vs group leader", "time vs group's fastest"});
  for (const compare::RankedEntry& e : cr.ranking.entries) {
    out +=
        Row({std::to_string(e.success_group + 1), Code(e.key), Rate(e),
             Us(e.sgm_time_s), e.group_leader ? "leader" : P(e.success_p),
             e.time_p == 1.0           ? "fastest"
             : e.time_tie_with_fastest ? "tie (p = " + P(e.time_p) + ")"
                                       : "slower (p = " + P(e.time_p) + ")"});
  }
  if (!cr.excluded.empty()) {
    out += "\nNot ranked here (cannot take these problems): ";
    for (std::size_t i = 0; i < cr.excluded.size(); ++i) {
      out += (i ? ", " : "") + Code(cr.excluded[i]);
    }
    out += ".\n";
  }
  return out;
}

}  // namespace

std::string WhichBackend(const ResultsIndex& index) {
  std::string out = "## Which backend?\n\n";
  const std::vector<EntryOutcomes> entries = ReadTestSetOutcomes(index);
  if (entries.empty()) {
    return out + "No test-set benchmarks in this file: no answer.\n\n";
  }
  out +=
      "Per problem class of the test set (shape · herd model · distance of "
      "the warm start from a root), the entry (backend/profile) to use: the "
      "fastest of the entries that solve significantly more problems than "
      "the rest — or, when paired tests cannot tell the best apart from "
      "others, all of them. Tests: exact McNemar on the problems one entry "
      "solved and the other did not; Wilcoxon signed-rank on the times of "
      "the problems both solved; Holm correction within each ranking; "
      "α = 0.05. SGM time: shifted geometric mean (shift 10 µs) with an "
      "unsolved problem at the 1 s limit. Only entries that can take every "
      "problem of a class are ranked on it (square-only backends are not "
      "ranked on wide herds). The closed loop asks more than a root: see "
      "the closed-loop success rate section and Known limitations.\n\n";
  out += Header({"problem class", "use", "success [95 % interval]",
                 "SGM time (µs)", "against the runner-up", "problems"});
  for (const Class& c : AnswerClasses()) {
    const ClassRanking cr =
        RankTestSetClass(entries, c.title, c.accept, TestSetTimeLimit());
    out += Row(AnswerRow(cr, entries));
  }
  return out + "\n";
}

std::string TestSetRankings(const ResultsIndex& index) {
  if (ReadTestSetOutcomes(index).empty()) return "";
  std::string out = "### Rankings with ties, per accuracy level\n\n";
  out +=
      "Two rankings on common denominators: the square problems (m = n), "
      "which every backend takes, and the wide ones (n = 2m), which only "
      "the backends for rectangular systems take. Groups: the best entry "
      "and every entry an exact McNemar test (Holm-corrected over the "
      "comparisons with that leader) cannot tell apart from it form group "
      "1; the rest is ranked the same way. Within a group the entries are "
      "ordered by SGM time and compared with the group's fastest by a "
      "Wilcoxon signed-rank test on the problems both solved. Accuracy "
      "levels: a solve is a success when ‖h‖₂ ≤ the level's tolerance, with "
      "the step tolerance set so the residual test binds.\n\n";
  const std::pair<bool, const char*> shapes[] = {{false, "Square problems"},
                                                 {true, "Wide problems"}};
  for (const bench_names::AccuracyLevel& level : bench_names::kAccuracyLevels) {
    const std::vector<EntryOutcomes> entries =
        ReadTestSetOutcomes(index, level.name);
    if (entries.empty()) continue;
    char tolerances[96];
    std::snprintf(tolerances, sizeof tolerances, "‖h‖₂ ≤ %g m/s, ε = %g m",
                  level.residual_tolerance, level.step_tolerance);
    for (const auto& [wide, title] : shapes) {
      const ClassRanking cr = RankTestSetClass(
          entries, title,
          [wide = wide](const ProblemClass& c) { return c.wide() == wide; },
          TestSetTimeLimit());
      out += "#### " + std::string(title) + " (" +
             std::to_string(cr.problems.size()) + "), `" + level.name + "` (" +
             tolerances + ")\n\n";
      out += RankingTable(cr) + "\n";
    }
  }
  return out;
}

std::string KnownLimitations(const ResultsIndex& index) {
  std::string out = "## Known limitations\n\n";
  std::vector<std::string> items;
  // Square-only backends and what they are not ranked on.
  std::set<std::string> square_only;
  int time_limited_entries = 0, time_limited_problems = 0;
  for (const std::string& profile : Profiles()) {
    for (const std::string& solver : index.solvers()) {
      const BenchmarkSummary& s = TestSetSummary(index, solver, profile);
      if (!s.ok) continue;
      if (s.Get(bench_names::counter::kNotApplicable) > 0) {
        square_only.insert(solver);
      }
      const double limited = s.Get(bench_names::counter::kTimeLimited);
      if (limited > 0) {
        ++time_limited_entries;
        time_limited_problems += static_cast<int>(limited);
      }
    }
  }
  if (!square_only.empty()) {
    std::string list;
    for (const std::string& s : square_only) {
      list += (list.empty() ? "" : ", ") + Code(s);
    }
    items.push_back(
        "Square systems only: " + list +
        ". They are ranked on square problems only; a wide herd (more "
        "herders than evaders) needs another backend.");
  }
  if (time_limited_entries > 0) {
    items.push_back(
        "The 1 s per-solve limit decided " +
        std::to_string(time_limited_problems) + " test-set verdicts in " +
        std::to_string(time_limited_entries) +
        " entries (counter `time_limited`): those verdicts depend on the "
        "machine's speed and load, and the regression gate does not compare "
        "them exactly.");
  }
  int not_run = 0;
  for (const std::string& name :
       index.WithPrefix(bench_names::kMonteCarloFamily)) {
    if (!index.Get(name).ok) ++not_run;
  }
  if (not_run > 0) {
    items.push_back(std::to_string(not_run) +
                    " Monte Carlo rows were not run in this mode (their "
                    "reasons are in the closed-loop success rate table).");
  }
  items.push_back(
      "A root is not a herd: the test set and the replay ask how fast and "
      "how reliably a backend finds *a* root; the closed loop needs the "
      "root the herders can reach from where they are. A fast solver that "
      "jumps between roots loses the herd (see the closed-loop success "
      "rates and their failure classes).");
  for (const std::string& item : items) out += "- " + item + "\n";
  return out + "\n";
}

std::string SettingsTable(const ResultsIndex& index) {
  std::string out = "## Settings per backend and profile\n\n";
  const auto& context = index.results().context;
  const std::string prefix = bench_names::kSettingsContextPrefix;
  // backend -> option -> profile -> value
  std::map<std::string,
           std::map<std::string, std::map<std::string, std::string>>>
      table;
  for (const auto& [key, value] : context) {
    if (key.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = key.substr(prefix.size());
    const std::size_t colon = rest.rfind(':');
    if (colon == std::string::npos) continue;
    const std::string backend = rest.substr(0, colon);
    const std::string profile = rest.substr(colon + 1);
    std::size_t start = 0;
    while (start < value.size()) {
      std::size_t end = value.find(';', start);
      if (end == std::string::npos) end = value.size();
      const std::string pair = value.substr(start, end - start);
      const std::size_t eq = pair.find('=');
      if (eq != std::string::npos) {
        table[backend][pair.substr(0, eq)][profile] = pair.substr(eq + 1);
      }
      start = end + 1;
    }
  }
  if (table.empty()) {
    return out + "This results file does not record the settings.\n\n";
  }
  out +=
      "The backend options each profile runs with, as the suite set them "
      "up (every one can be overridden per scenario). Bold: the profiles "
      "differ. Beyond these, each backend maps the common options "
      "(residual and step tolerance, k_max, time limit) to its library's "
      "own tests (docs/solvers.md).\n\n";
  out += Header({"backend", "option", "library-defaults", "warm-start"});
  for (const auto& [backend, options] : table) {
    for (const auto& [option, values] : options) {
      // A structured binding cannot be captured in C++17: a reference can.
      const std::map<std::string, std::string>& by_profile = values;
      const auto get = [&by_profile](const char* p) {
        const auto it = by_profile.find(p);
        return it == by_profile.end() ? std::string("—") : it->second;
      };
      const std::string a = get("library-defaults"), b = get("warm-start");
      const bool differ = a != b;
      out += Row({Code(backend), Code(option), differ ? "**" + a + "**" : a,
                  differ ? "**" + b + "**" : b});
    }
  }
  return out + "\n";
}

}  // namespace herdbench::report
