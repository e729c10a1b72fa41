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
#include <string>

#include <nlohmann/json.hpp>

namespace herdbench::results {

/// Marks the second and later occurrences of a key in one object:
/// "<key>\x01#<occurrence>". Google Benchmark never writes control
/// characters in keys.
inline constexpr char kDuplicateMark[] = "\x01#";

/// Google Benchmark files nest 3 levels deep; anything deeper than this is
/// refused while parsing (deeper documents would also be printed and freed
/// recursively).
inline constexpr std::size_t kMaxDepth = 64;

/// The document of `text`, NaN / Infinity / -Infinity as doubles and
/// repeated keys marked. Throws ResultsError naming `source` (with the line
/// and column) when the text is not JSON apart from those tokens or is
/// nested deeper than kMaxDepth.
nlohmann::json ParseGoogleBenchmarkJson(const std::string& text,
                                        const std::string& source);

}  // namespace herdbench::results
