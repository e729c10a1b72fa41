// Every counter a real run of the suite writes is in the metric schema
// (sim/metrics/metric_schema.h): one cheap benchmark of each family of the quick
// suite, run by herdbench-bench, checked by the same function the unit test
// proves refuses an unknown counter (metric_schema_counters_test.cc).
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "bench/results/benchmark_results.h"
#include "bench/results/schema_counters.h"
#include "tests/support/run_command.h"
#include "tests/support/test_paths.h"

namespace herdbench::bench {
namespace {

TEST(MetricSchemaSuite, EveryCounterOfEveryFamilyIsInTheSchema) {
  const std::string filter =
      "^closed_loop/table1-inverse/implicit/lm/warm-start/T:100/"
      "|^closed_loop/table1-inverse/explicit/euler/"
      "|^closed_loop/robotarium/fig5a/explicit/"
      "|^replay/table1-inverse/lm/warm-start/mid/"
      "|^jacobian/inverse/analytic/m:5,n:5/"
      "|^scaling/lm/m:5,n:5/"
      "|^direct/eigen-hybrid/table1-inverse/"
      "|^wrapped/eigen-hybrid/table1-inverse/"
      "|^qp/barrier/active-set/N:4/"
      "|^floor/lu/m:5,n:5/"
      "|^montecarlo/table1-inverse/explicit/euler/iterations";
  const testing::CommandResult r = testing::RunCommand(
      testing::BenchBinaryPath(),
      {"--quick", "--benchmark_filter=" + filter, "--benchmark_min_time=0.01",
       "--min-time=0.01", "--benchmark_format=json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const results::BenchmarkResults results =
      results::ParseBenchmarkResults(r.out, "herdbench-bench stdout");
  std::set<std::string> families;
  for (const results::BenchmarkEntry& e : results.entries) {
    EXPECT_FALSE(e.error_occurred) << e.name << ": " << e.error_message;
    families.insert(e.name.substr(0, e.name.find('/')));
  }
  EXPECT_EQ(families.size(), 9u);  // closed_loop ... montecarlo
  std::string unknown;
  for (const std::string& item : results::CountersNotInSchema(results)) {
    unknown += item + "\n";
  }
  EXPECT_EQ(unknown, "");
}

}  // namespace
}  // namespace herdbench::bench
