#pragma once

// The JSON text of a Google Benchmark 1.7.1 results file as a document.
// Internal to the results reader (bench/results/benchmark_results.cc).
//
// Two departures of 1.7.1 from plain JSON are handled before and during
// parsing:
//  - non-finite doubles come out as bare NaN / Infinity / -Infinity: a pass
//    over the text (outside strings) rewrites each to `null` and records, per
//    null token in order, which value it stood for; a SAX builder turns those
//    nulls back into the doubles;
//  - JSON leaves repeated keys undefined and 1.7.1 writes one when a user
//    counter is named like a fixed field: the builder keeps every occurrence
//    (see kDuplicateMark) so that the reader refuses any repeated key by name.

#include <cstddef>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include <herdbench/sim/text/json_input.h>

namespace herdbench::results {

/// Marks the second and later occurrences of a key in one object:
/// "<key>\x01#<occurrence>". Google Benchmark never writes control
/// characters in keys.
inline constexpr char kDuplicateMark[] = "\x01#";

/// Google Benchmark files nest 3 levels deep; anything deeper than this is
/// refused before parsing (sim/text/json_input.h; deeper documents would also be
/// printed and freed recursively), and again by the builder.
inline constexpr std::size_t kMaxDepth = kMaxJsonDepth;

/// Receives each element of the top-level "benchmarks" array as soon as it
/// is parsed, with its index; it may throw to stop the parse.
using EntrySink =
    std::function<void(nlohmann::json&& entry, std::size_t index)>;

/// The document of `text`, NaN / Infinity / -Infinity as doubles and
/// repeated keys marked. With a `sink`, the elements of "benchmarks" go to
/// it one by one and stay null in the document (memory: one entry at a
/// time); the text is not copied. Throws ResultsError naming `source` (with
/// the line and column) when the text is not JSON apart from those tokens,
/// is larger than kMaxJsonInputBytes or is nested deeper than kMaxDepth.
nlohmann::json ParseGoogleBenchmarkJson(const std::string& text,
                                        const std::string& source,
                                        const EntrySink& sink = {});

}  // namespace herdbench::results
