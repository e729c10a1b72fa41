#include "tests/fuzz/fuzz_entries.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/compare/compare_markdown.h"
#include "bench/compare/compare_results.h"
#include "bench/results/benchmark_results.h"
#include "bench/shard/shard_merge.h"
#include <herdbench/sim/output/atomic_file.h>
#include <herdbench/sim/montecarlo/monte_carlo_file.h>
#include <herdbench/sim/scenario/scenario_file.h>

namespace herdbench::fuzz {
namespace {

std::vector<std::string> SplitAtNul(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> parts(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      parts.emplace_back();
    } else {
      parts.back() += static_cast<char>(data[i]);
    }
  }
  return parts;
}

}  // namespace

int FuzzScenario(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = SplitAtNul(data, size);
  try {
    std::vector<ScenarioOverride> overrides;
    for (std::size_t i = 1; i < parts.size() && i <= 8; ++i) {
      overrides.push_back(ParseOverride(parts[i]));
    }
    ParseScenario(parts[0], "fuzz.yaml", overrides);
  } catch (const ScenarioError&) {
  }
  return 0;
}

int FuzzResults(const std::uint8_t* data, std::size_t size) {
  try {
    results::ParseBenchmarkResults(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const results::ResultsError&) {
  }
  return 0;
}

int FuzzCompare(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = text.find('\0');
  const std::string base = text.substr(0, nul);
  const std::string cur = nul == std::string::npos ? base : text.substr(nul + 1);
  try {
    const auto b = results::ParseBenchmarkResults(base, "base.json");
    const auto c = results::ParseBenchmarkResults(cur, "current.json");
    compare::CompareOptions options;
    options.all = true;
    const auto result = compare::CompareBenchmarkResults(b, c, options);
    compare::RenderComparisonMarkdown(result, options);
  } catch (const results::ResultsError&) {
  }
  return 0;
}

int FuzzMerge(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  // One folder per process, emptied for every input.
  static const std::string folder = [] {
    std::string pattern =
        (fs::temp_directory_path() / "herdbench-fuzz-merge.XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("mkdtemp failed");
    return pattern;
  }();
  std::vector<std::string> parts = SplitAtNul(data, size);
  if (parts.size() > 4) parts.resize(4);
  std::vector<std::string> files;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    files.push_back(folder + "/shard-" + std::to_string(i + 1) + ".json");
    std::ofstream(files.back(), std::ios::binary) << parts[i];
  }
  const std::string out = folder + "/merged.json";
  try {
    bool monte_carlo = false;
    for (const std::string& f : files) {
      monte_carlo |=
          bench::DetectResultsKind(f) == bench::ResultsKind::kMonteCarlo;
    }
    if (monte_carlo) {
      for (const std::string& f : files) ReadMonteCarloFile(f);
      MergeMonteCarloFiles(files, out);
    } else {
      bench::MergeSuiteShards(files, out);
    }
  } catch (const results::ResultsError&) {
  } catch (const bench::MergeError&) {
  } catch (const MonteCarloMergeError&) {
  } catch (const OutputError&) {
  }
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    fs::remove_all(entry.path(), ec);
  return 0;
}

}  // namespace herdbench::fuzz
