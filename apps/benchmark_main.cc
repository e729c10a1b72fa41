// `herdbench-bench`: the Google Benchmark suite as a plain benchmark binary.
// Takes every --benchmark_* flag plus the suite's own flags (which pick what
// is registered; see bench/suite/benchmark_suite.h):
//   --quick                      the reduced suite of `herdbench run --quick`
//   --repetitions=N              per-solve families' repetitions
//   --closed-loop-repetitions=N  closed-loop repetitions
//   --min-time=SECONDS           per-solve families' min time
//   --solvers=a,b,...            backends to include (default: all)
// `herdbench run` runs the same suite in-process and also writes the report.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/shard/shard_plan.h"
#include "bench/shard/suite_shard.h"
#include "bench/suite/benchmark_suite.h"
#include "bench/suite/suite_reporters.h"
#include <herdbench/solvers/solver_registry.h>

namespace {

bool StartsWith(const char* arg, const char* prefix) {
  return std::strncmp(arg, prefix, std::strlen(prefix)) == 0;
}

int ParsePositiveInt(const std::string& flag, const char* text) {
  try {
    std::size_t used = 0;
    const int value = std::stoi(text, &used);
    if (used == std::strlen(text) && value >= 1) return value;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(flag + ": expected an integer >= 1, got '" +
                              text + "'");
}

double ParsePositiveDouble(const std::string& flag, const char* text) {
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == std::strlen(text) && value > 0) return value;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(flag + ": expected a number > 0, got '" + text +
                              "'");
}

std::vector<std::string> ParseSolvers(const char* text) {
  std::vector<std::string> names;
  std::string item;
  for (const char* p = text;; ++p) {
    if (*p == ',' || *p == '\0') {
      if (!herdbench::MakeRootSolver(item)) {
        std::string known;
        for (const auto& n : herdbench::RegisteredSolverNames()) {
          known += (known.empty() ? "" : ", ") + n;
        }
        throw std::invalid_argument("--solvers: unknown solver '" + item +
                                    "' (known: " + known + ")");
      }
      names.push_back(item);
      item.clear();
      if (*p == '\0') break;
    } else {
      item += *p;
    }
  }
  return names;
}

// Whether a remaining argument starts with `prefix` (the last one wins in
// Google Benchmark, so this checks the last of each flag).
bool HasFlag(const std::vector<char*>& args, const char* prefix) {
  const std::string flag(prefix);
  const std::string name = flag.substr(0, flag.find('=') + 1);
  for (auto it = args.rbegin(); it != args.rend(); ++it) {
    if (StartsWith(*it, name.c_str())) return StartsWith(*it, prefix);
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  for (int i = 1; i < argc; ++i) quick |= std::strcmp(argv[i], "--quick") == 0;
  herdbench::bench::SuiteConfig config =
      herdbench::bench::DefaultSuiteConfig(quick);
  std::vector<char*> args{argv[0]};
  try {
    for (int i = 1; i < argc; ++i) {
      const char* a = argv[i];
      if (std::strcmp(a, "--quick") == 0) continue;
      if (StartsWith(a, "--repetitions=")) {
        config.repetitions = ParsePositiveInt("--repetitions", a + 14);
      } else if (StartsWith(a, "--closed-loop-repetitions=")) {
        config.closed_loop_repetitions =
            ParsePositiveInt("--closed-loop-repetitions", a + 26);
      } else if (StartsWith(a, "--min-time=")) {
        config.min_time = ParsePositiveDouble("--min-time", a + 11);
      } else if (StartsWith(a, "--solvers=")) {
        config.solvers = ParseSolvers(a + 10);
      } else {
        args.push_back(argv[i]);
      }
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "herdbench-bench: error: %s\n", e.what());
    return 2;
  }
  herdbench::bench::RegisterSuite(config);
  herdbench::bench::AddSuiteContext(config);
  const std::vector<std::string> registered =
      herdbench::bench::ListRegisteredBenchmarks("");
  benchmark::AddCustomContext("suite_version",
                              herdbench::bench::SuiteVersion(registered));
  benchmark::AddCustomContext("run_settings",
                              herdbench::bench::RunSettingsSummary(registered));
  // Names without run settings, skipped benchmarks apart, in JSON (file or
  // stdout) and on the console (bench/suite/suite_reporters.h); CSV as
  // Google Benchmark writes it. Decided before Initialize takes its flags
  // out of `args`.
  const bool json_file = HasFlag(args, "--benchmark_out=") &&
                         (!HasFlag(args, "--benchmark_out_format=") ||
                          HasFlag(args, "--benchmark_out_format=json"));
  const bool console_display = !HasFlag(args, "--benchmark_format=") ||
                               HasFlag(args, "--benchmark_format=console");
  const bool json_display = HasFlag(args, "--benchmark_format=json");
  // Listing set --benchmark_list_tests; the user's own flag still wins.
  std::string not_listing = "--benchmark_list_tests=false";
  args.insert(args.begin() + 1, not_listing.data());
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;
  herdbench::bench::SuiteConsoleReporter console;
  herdbench::bench::SuiteJsonReporter json_on_stdout, json;
  benchmark::BenchmarkReporter* display = nullptr;  // Google Benchmark's own
  if (console_display) display = &console;
  if (json_display) display = &json_on_stdout;
  benchmark::RunSpecifiedBenchmarks(display, json_file ? &json : nullptr);
  benchmark::Shutdown();
  return 0;
}
