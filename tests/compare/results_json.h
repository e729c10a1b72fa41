#pragma once

// Builders of small Google Benchmark 1.7.1 JSON texts for the compare tests.
// Counters are given as raw JSON text ("\"k_mean\": 3, \"success\": NaN"), so
// the bare NaN / Infinity tokens of 1.7.1 can be written as they appear in
// real files.

#include <string>
#include <vector>

#include "bench/results/benchmark_results.h"

namespace herdbench::testing {

/// One per-repetition entry; `real_time` in ms.
inline std::string Repetition(const std::string& name, int index,
                              double real_time_ms,
                              const std::string& counters = "") {
  return "{\"name\": \"" + name + "\", \"run_name\": \"" + name +
         "\", \"run_type\": \"iteration\", \"repetitions\": 3, "
         "\"repetition_index\": " +
         std::to_string(index) +
         ", \"threads\": 1, \"iterations\": 1, \"real_time\": " +
         std::to_string(real_time_ms) +
         ", \"cpu_time\": " + std::to_string(real_time_ms) +
         ", \"time_unit\": \"ms\"" + (counters.empty() ? "" : ", " + counters) +
         "}";
}

/// A repetition that called SkipWithError.
inline std::string ErroredRepetition(const std::string& name, int index,
                                     const std::string& message) {
  return "{\"name\": \"" + name + "\", \"run_name\": \"" + name +
         "\", \"run_type\": \"iteration\", \"repetitions\": 3, "
         "\"repetition_index\": " +
         std::to_string(index) +
         ", \"threads\": 1, \"error_occurred\": true, \"error_message\": \"" +
         message +
         "\", \"iterations\": 1, \"real_time\": 0, \"cpu_time\": 0, "
         "\"time_unit\": \"ns\"}";
}

/// `count` repetitions with the same counters and times t0, t0 + step, ...
inline std::vector<std::string> Repetitions(const std::string& name, int count,
                                            const std::string& counters,
                                            double t0_ms = 10,
                                            double step_ms = 0.1) {
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i) {
    out.push_back(Repetition(name, i, t0_ms + i * step_ms, counters));
  }
  return out;
}

/// A whole file; `context` is the inside of the context object.
inline std::string ResultsFile(
    const std::vector<std::string>& entries,
    const std::string& context =
        "\"suite_mode\": \"quick\", \"iteration_cap\": \"1000\"") {
  std::string text =
      "{\n  \"context\": {" + context + "},\n  \"benchmarks\": [";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    text += (i ? ",\n    " : "\n    ") + entries[i];
  }
  return text + "\n  ]\n}\n";
}

inline std::vector<std::string> Concat(
    std::vector<std::vector<std::string>> parts) {
  std::vector<std::string> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

inline results::BenchmarkResults Parse(const std::string& text,
                                       const std::string& source = "t.json") {
  return results::ParseBenchmarkResults(text, source);
}

}  // namespace herdbench::testing
