#pragma once

// Typed access to the fields of a parsed results file (the document of
// google_benchmark_json.h): one benchmark entry with its known fields and
// counters, context values as text, values described for messages.
// Internal to the results reader (bench/results/benchmark_results.cc).

#include <string>

#include <nlohmann/json.hpp>

#include "bench/results/benchmark_results.h"

namespace herdbench::results {

/// Short description of a value for messages: "a string (\"abc\")".
std::string Describe(const nlohmann::json& v);

/// A context value as text: strings as they are, anything else as JSON.
std::string ContextText(const nlohmann::json& v);

/// The entry `j` (at `path`, e.g. "benchmarks[3]", of `source`). Throws
/// ResultsError naming the field when a known field has the wrong type, the
/// time unit or run type is unknown, a counter is not a number (or null) or
/// a key is repeated.
BenchmarkEntry ReadEntry(const nlohmann::json& j, const std::string& path,
                         const std::string& source);

}  // namespace herdbench::results
