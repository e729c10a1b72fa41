// The tie-aware ranking on hand-made outcomes whose verdicts are known.

#include "bench/compare/paired_ranking.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace herdbench::compare {
namespace {

/// 100 problems; solved where solved(i); time t(i).
template <typename Solved, typename Time>
std::vector<PairedOutcome> Make(Solved solved, Time time) {
  std::vector<PairedOutcome> v(100);
  for (int i = 0; i < 100; ++i) v[i] = {solved(i), time(i)};
  return v;
}

TEST(RankPaired, TiesInSuccessAreOneGroupAndTheFastestLeads) {
  std::map<std::string, std::vector<PairedOutcome>> o;
  // a: 90 solved, slow; b: 89 solved (the same but one), fast; c: 50.
  o["a"] =
      Make([](int i) { return i < 90; }, [](int i) { return 2e-3 + 1e-6 * i; });
  o["b"] =
      Make([](int i) { return i < 89; }, [](int i) { return 1e-3 + 1e-6 * i; });
  o["c"] =
      Make([](int i) { return i < 50; }, [](int i) { return 5e-4 + 1e-6 * i; });
  const PairedRanking r = RankPaired(o, {});
  ASSERT_EQ(r.entries.size(), 3u);
  EXPECT_EQ(r.problems, 100);
  EXPECT_EQ(r.groups, 2);
  // Group 0: a and b (McNemar 1 vs 0: p = 1), b first as the faster.
  EXPECT_EQ(r.entries[0].key, "b");
  EXPECT_EQ(r.entries[1].key, "a");
  EXPECT_EQ(r.entries[0].success_group, 0);
  EXPECT_EQ(r.entries[1].success_group, 0);
  EXPECT_DOUBLE_EQ(r.entries[1].success_p, 1.0);
  EXPECT_TRUE(r.entries[1].group_leader);  // a: most solved
  EXPECT_FALSE(r.entries[0].group_leader);
  // b is faster on all 89 problems both solved: not a tie on time.
  EXPECT_FALSE(r.entries[1].time_tie_with_fastest);
  EXPECT_LT(r.entries[1].time_p, 1e-6);
  // c: 40 discordant pairs against a, all a's: a group of its own, which it
  // leads (p = 1 against itself).
  EXPECT_EQ(r.entries[2].key, "c");
  EXPECT_EQ(r.entries[2].success_group, 1);
  EXPECT_DOUBLE_EQ(r.entries[2].success_p, 1.0);
  const PairComparison ac = ComparePaired(o["a"], o["c"]);
  EXPECT_EQ(ac.a_only, 40);
  EXPECT_EQ(ac.b_only, 0);
  EXPECT_LT(ac.success_p, 1e-6);
  EXPECT_EQ(ac.both_solved, 50);
  EXPECT_EQ(r.entries[0].solved, 89);
  EXPECT_GT(r.entries[0].ci_high, 0.89);
  EXPECT_LT(r.entries[0].ci_low, 0.89);
}

TEST(RankPaired, EqualTimesTie) {
  std::map<std::string, std::vector<PairedOutcome>> o;
  // Same problems solved; times alternate which one is faster.
  o["x"] =
      Make([](int) { return true; }, [](int i) { return i % 2 ? 1e-3 : 2e-3; });
  o["y"] =
      Make([](int) { return true; }, [](int i) { return i % 2 ? 2e-3 : 1e-3; });
  const PairedRanking r = RankPaired(o, {});
  ASSERT_EQ(r.entries.size(), 2u);
  EXPECT_EQ(r.groups, 1);
  EXPECT_TRUE(r.entries[1].time_tie_with_fastest);
  EXPECT_GT(r.entries[1].time_p, 0.05);
}

TEST(RankPaired, FailuresCountAtTheTimeLimit) {
  const RankingSettings s{1.0, 1e-5};
  std::vector<PairedOutcome> v = {{true, 1e-3}, {false, 1e-6}};
  // exp(mean(log(1e-3 + 1e-5), log(1 + 1e-5))) - 1e-5
  const double expected =
      std::exp(0.5 * (std::log(1.01e-3) + std::log(1.00001))) - 1e-5;
  EXPECT_NEAR(ShiftedGeometricMeanTime(v, s), expected, 1e-15);
}

TEST(RankPaired, RefusesEntriesOfDifferentProblems) {
  std::map<std::string, std::vector<PairedOutcome>> o;
  o["a"] = {{true, 1e-3}};
  o["b"] = {{true, 1e-3}, {true, 1e-3}};
  EXPECT_THROW(RankPaired(o, {}), std::invalid_argument);
}

}  // namespace
}  // namespace herdbench::compare
