#include "bench/report/testset_rankings.h"

#include <set>

#include "bench/benchmark_names.h"
#include "bench/testset/test_set_results.h"

namespace herdbench::report {

const BenchmarkSummary& TestSetSummary(const ResultsIndex& index,
                                       const std::string& solver,
                                       const std::string& profile,
                                       const std::string& level) {
  const BenchmarkSummary& s =
      index.Get(bench_names::TestSet(solver, profile, level));
  if (s.present || level != bench_names::kDefaultLevel) return s;
  return index.Get("testset/" + solver + "/" + profile);
}

std::vector<EntryOutcomes> ReadTestSetOutcomes(const ResultsIndex& index,
                                               const std::string& level) {
  std::vector<EntryOutcomes> out;
  for (const std::string& profile : Profiles()) {
    for (const std::string& solver : index.solvers()) {
      const BenchmarkSummary& s = TestSetSummary(index, solver, profile, level);
      if (!s.present || !s.ok) continue;
      testset::LabelledResults lr;
      std::string error;
      if (!testset::ParseResultsLabel(s.label, &lr, &error)) continue;
      EntryOutcomes e;
      e.solver = solver;
      e.profile = profile;
      for (const testset::ProblemResult& r : lr.results) e.results[r.index] = r;
      out.push_back(std::move(e));
    }
  }
  return out;
}

ClassRanking RankTestSetClass(
    const std::vector<EntryOutcomes>& entries, const std::string& title,
    const std::function<bool(const testset::ProblemClass&)>& in_class,
    double time_limit_s) {
  ClassRanking out;
  out.title = title;
  // The class's problems that every entry ran (a quick run has half).
  std::set<int> problems;
  bool first = true;
  for (const EntryOutcomes& e : entries) {
    std::set<int> mine;
    for (const auto& [i, r] : e.results) {
      const auto c = testset::HerdV1Class(i);
      if (c && in_class(*c)) mine.insert(i);
    }
    if (first) {
      problems = mine;
      first = false;
    } else {
      std::set<int> both;
      for (int i : mine) {
        if (problems.count(i)) both.insert(i);
      }
      problems = both;
    }
  }
  out.problems.assign(problems.begin(), problems.end());
  std::map<std::string, std::vector<compare::PairedOutcome>> outcomes;
  for (const EntryOutcomes& e : entries) {
    const std::string key = e.solver + "/" + e.profile;
    std::vector<compare::PairedOutcome> v;
    bool takes_all = true;
    for (int i : out.problems) {
      const testset::ProblemResult& r = e.results.at(i);
      if (!r.applicable) {
        takes_all = false;
        break;
      }
      v.push_back({r.solved, r.time_s});
    }
    if (!takes_all) {
      out.excluded.push_back(key);
      continue;
    }
    outcomes[key] = std::move(v);
  }
  compare::RankingSettings settings;
  settings.time_limit_s = time_limit_s;
  settings.shift_s = kSgmShiftS;
  out.ranking = compare::RankPaired(outcomes, settings);
  return out;
}

}  // namespace herdbench::report
