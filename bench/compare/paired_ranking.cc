#include "bench/compare/paired_ranking.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bench/compare/paired_tests.h"

namespace herdbench::compare {
namespace {

/// Wilson 95 % score interval (the same formula as the Monte Carlo files').
void Wilson95(int successes, int n, double* low, double* high) {
  if (n <= 0) {
    *low = 0.0;
    *high = 1.0;
    return;
  }
  const double z = 1.959963984540054;
  const double N = n;
  const double p = successes / N;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / N;
  const double centre = (p + z2 / (2.0 * N)) / denominator;
  const double half =
      z / denominator * std::sqrt(p * (1.0 - p) / N + z2 / (4.0 * N * N));
  *low = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  *high = successes == n ? 1.0 : std::min(1.0, centre + half);
}

double Median(std::vector<double> v) {
  if (v.empty()) return 1.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

double ShiftedGeometricMeanTime(const std::vector<PairedOutcome>& outcomes,
                                const RankingSettings& s) {
  if (outcomes.empty()) return 0.0;
  double log_sum = 0.0;
  for (const PairedOutcome& o : outcomes) {
    const double t = o.solved ? std::max(0.0, o.time_s) : s.time_limit_s;
    log_sum += std::log(t + s.shift_s);
  }
  return std::exp(log_sum / static_cast<double>(outcomes.size())) - s.shift_s;
}

PairComparison ComparePaired(const std::vector<PairedOutcome>& a,
                             const std::vector<PairedOutcome>& b) {
  PairComparison out;
  std::vector<double> ta, tb, ratio;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i].solved && !b[i].solved) ++out.a_only;
    if (!a[i].solved && b[i].solved) ++out.b_only;
    if (a[i].solved && b[i].solved) {
      ta.push_back(a[i].time_s);
      tb.push_back(b[i].time_s);
      if (b[i].time_s > 0) ratio.push_back(a[i].time_s / b[i].time_s);
    }
  }
  out.success_p = McNemarExact(out.a_only, out.b_only);
  out.both_solved = static_cast<int>(ta.size());
  out.time_p = WilcoxonSignedRank(ta, tb).p_value;
  out.median_time_ratio = Median(ratio);
  return out;
}

PairedRanking RankPaired(
    const std::map<std::string, std::vector<PairedOutcome>>& outcomes,
    const RankingSettings& settings) {
  PairedRanking out;
  if (outcomes.empty()) return out;
  const std::size_t problems = outcomes.begin()->second.size();
  out.problems = static_cast<int>(problems);
  std::vector<RankedEntry> entries;
  for (const auto& [key, v] : outcomes) {
    if (v.size() != problems) {
      throw std::invalid_argument("ranking: entry '" + key + "' has " +
                                  std::to_string(v.size()) + " outcomes, not " +
                                  std::to_string(problems));
    }
    RankedEntry e;
    e.key = key;
    e.problems = out.problems;
    for (const PairedOutcome& o : v) e.solved += o.solved ? 1 : 0;
    e.success_rate = problems > 0 ? double(e.solved) / double(problems) : 0.0;
    Wilson95(e.solved, e.problems, &e.ci_low, &e.ci_high);
    e.sgm_time_s = ShiftedGeometricMeanTime(v, settings);
    entries.push_back(e);
  }
  std::sort(entries.begin(), entries.end(),
            [](const RankedEntry& a, const RankedEntry& b) {
              if (a.solved != b.solved) return a.solved > b.solved;
              if (a.sgm_time_s != b.sgm_time_s)
                return a.sgm_time_s < b.sgm_time_s;
              return a.key < b.key;
            });
  // 2. Success groups, step-down from the best remaining entry.
  std::vector<RankedEntry> rest = entries;
  int group = 0;
  while (!rest.empty()) {
    const RankedEntry leader = rest.front();
    const auto& lo = outcomes.at(leader.key);
    std::vector<double> p;
    for (std::size_t i = 1; i < rest.size(); ++i) {
      p.push_back(ComparePaired(lo, outcomes.at(rest[i].key)).success_p);
    }
    const std::vector<double> adjusted = HolmAdjust(p);
    std::vector<RankedEntry> members = {leader}, next;
    members.front().success_group = group;
    members.front().success_p = 1.0;
    members.front().group_leader = true;
    for (std::size_t i = 1; i < rest.size(); ++i) {
      RankedEntry e = rest[i];
      e.success_p = adjusted[i - 1];
      if (e.success_p >= kAlpha) {
        e.success_group = group;
        members.push_back(e);
      } else {
        next.push_back(e);
      }
    }
    // 3. Time within the group: the fastest against every other member.
    std::stable_sort(members.begin(), members.end(),
                     [](const RankedEntry& a, const RankedEntry& b) {
                       return a.sgm_time_s < b.sgm_time_s;
                     });
    const auto& fastest = outcomes.at(members.front().key);
    std::vector<double> tp;
    for (std::size_t i = 1; i < members.size(); ++i) {
      tp.push_back(ComparePaired(fastest, outcomes.at(members[i].key)).time_p);
    }
    const std::vector<double> tadjusted = HolmAdjust(tp);
    members.front().time_p = 1.0;
    members.front().time_tie_with_fastest = true;
    for (std::size_t i = 1; i < members.size(); ++i) {
      members[i].time_p = tadjusted[i - 1];
      members[i].time_tie_with_fastest = members[i].time_p >= kAlpha;
    }
    out.entries.insert(out.entries.end(), members.begin(), members.end());
    rest = next;  // already in ranking order
    ++group;
  }
  out.groups = group;
  return out;
}

}  // namespace herdbench::compare
