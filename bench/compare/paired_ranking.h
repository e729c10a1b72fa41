#pragma once

// A ranking of entries (backend × profile) that solved the same problems,
// with ties shown as ties: groups of entries that no paired test tells
// apart at α = 0.05, Holm-corrected over the comparisons of each step.
//
// Every entry must have an outcome for every problem of the ranking (the
// caller restricts the problems to those every ranked entry can take: a
// problem an entry cannot take is never a failure). Then:
//
//  1. Order: success count (descending), then the shifted geometric mean of
//     the time (ascending; an unsolved problem counts at the time limit),
//     then the key.
//  2. Success groups, step-down from the best: the best remaining entry
//     leads a group; it is compared with every other remaining entry by the
//     exact McNemar test on their paired outcomes; Holm over those
//     comparisons; the entries whose adjusted p-value is >= α join the
//     group. Repeat on the rest.
//  3. Within a success group, the fastest (lowest SGM time) is compared with
//     every other member by the Wilcoxon signed-rank test on the times of
//     the problems both solved (Holm within the group); the members whose
//     adjusted p-value is >= α (or that are faster) tie with it on time.
//
// The recommendation is the fastest member of the first success group; the
// runner-up is the next entry in the order of groups then time.

#include <map>
#include <string>
#include <vector>

namespace herdbench::compare {

struct PairedOutcome {
  bool solved = false;
  double time_s = 0.0;  ///< the solve's time (ignored when unsolved)
};

struct RankingSettings {
  double time_limit_s = 1.0;  ///< an unsolved problem's time in the SGM
  double shift_s = 1e-5;      ///< the SGM's shift
};

struct RankedEntry {
  std::string key;
  int solved = 0;
  int problems = 0;
  double success_rate = 0.0;
  double ci_low = 0.0, ci_high = 1.0;  ///< Wilson 95 %
  double sgm_time_s = 0.0;             ///< failures at the time limit
  int success_group = 0;               ///< 0 = the best group
  bool group_leader = false;  ///< the entry its success group formed around
  /// McNemar p-value (Holm-adjusted) against the leader of its success
  /// group's step, 1 for the leader itself.
  double success_p = 1.0;
  /// Ties on time with the fastest member of its success group.
  bool time_tie_with_fastest = true;
  /// Wilcoxon p-value (Holm-adjusted within the group) against the group's
  /// fastest member, 1 for that member.
  double time_p = 1.0;
};

struct PairedRanking {
  int problems = 0;
  /// Entries in ranking order: success groups, within a group by SGM time.
  std::vector<RankedEntry> entries;
  int groups = 0;
};

/// outcomes[key][i] = the entry's outcome on problem i; every vector must
/// have the same length (std::invalid_argument otherwise).
PairedRanking RankPaired(
    const std::map<std::string, std::vector<PairedOutcome>>& outcomes,
    const RankingSettings& settings);

/// The shifted geometric mean exp(mean(log(t + shift))) − shift, with an
/// unsolved outcome at `time_limit_s`; 0 for no outcomes.
double ShiftedGeometricMeanTime(const std::vector<PairedOutcome>& outcomes,
                                const RankingSettings& settings);

/// Paired comparison of two entries over the same problems.
struct PairComparison {
  int a_only = 0, b_only = 0;  ///< discordant pairs (solved by one only)
  double success_p = 1.0;      ///< exact McNemar
  int both_solved = 0;
  double time_p = 1.0;             ///< Wilcoxon on the problems both solved
  double median_time_ratio = 1.0;  ///< median of t_a / t_b over those
};

PairComparison ComparePaired(const std::vector<PairedOutcome>& a,
                             const std::vector<PairedOutcome>& b);

}  // namespace herdbench::compare
