// The shards of the registered suite (bench/shard/suite_shard.h): the exact
// name filter selects a shard's benchmarks and nothing else, through Google
// Benchmark's own matching, for the whole quick suite.
#include "bench/shard/suite_shard.h"

#include <gtest/gtest.h>

#include <set>

#include "bench/suite/benchmark_suite.h"

namespace herdbench::bench {
namespace {

TEST(SuiteShard, ExactFiltersSelectEachShardOfTheRegisteredSuite) {
  static const int registered = RegisterSuite(DefaultSuiteConfig(true));
  const std::vector<std::string> all = ListRegisteredBenchmarks("");
  ASSERT_EQ(static_cast<int>(all.size()), registered);
  EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), all.size());
  const ShardSelection s = SelectShard({2, 3}, "", "", 5);
  EXPECT_EQ(s.names, all);
  std::set<std::string> union_of_shards;
  for (int k = 1; k <= 3; ++k) {
    std::vector<std::string> members;
    for (int i : s.plan.Members(k)) members.push_back(all[i]);
    EXPECT_EQ(ListRegisteredBenchmarks(ExactNameFilter(members)), members)
        << "shard " << k;
    union_of_shards.insert(members.begin(), members.end());
  }
  EXPECT_EQ(union_of_shards.size(), all.size());
  // A user filter first, then the plan over what it kept.
  const ShardSelection f = SelectShard({1, 2}, "^jacobian/", "", 5);
  for (const std::string& name : f.names) {
    EXPECT_EQ(name.rfind("jacobian/", 0), 0u) << name;
  }
  EXPECT_THROW(SelectShard({1, 2}, "^no-such-benchmark", "", 5),
               std::invalid_argument);
  EXPECT_EQ(SuiteVersion(all), SuiteVersion(ListRegisteredBenchmarks("")));
}

}  // namespace
}  // namespace herdbench::bench
