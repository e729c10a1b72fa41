// `herdbench-bench`: the Google Benchmark suite as a plain benchmark binary.
// Takes every --benchmark_* flag, plus --quick (the reduced suite of
// `herdbench run --quick`). `herdbench run` runs the same suite in-process
// and also writes the report.
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

#include "bench/suite/benchmark_suite.h"

int main(int argc, char** argv) {
  bool quick = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else {
      args.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(args.size());
  const auto config = herdbench::bench::DefaultSuiteConfig(quick);
  herdbench::bench::RegisterSuite(config);
  herdbench::bench::AddSuiteContext(config);
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
