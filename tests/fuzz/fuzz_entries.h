#pragma once

// The fuzzed entry points, shared by the libFuzzer targets (tools/fuzz.sh)
// and the regression-corpus replay of the normal test suite. Each takes
// arbitrary bytes, must not crash, hang or leak, and returns 0.

#include <cstddef>
#include <cstdint>

namespace herdbench::fuzz {

/// The scenario reader: the bytes up to the first NUL are a scenario file;
/// each further NUL-separated part is a `--set PATH=VALUE` text.
int FuzzScenario(const std::uint8_t* data, std::size_t size);

/// The results reader (Google Benchmark JSON).
int FuzzResults(const std::uint8_t* data, std::size_t size);

/// `compare`'s input: baseline and current results separated by the first
/// NUL (no NUL: the same text on both sides), compared and rendered.
int FuzzCompare(const std::uint8_t* data, std::size_t size);

/// `merge`'s input: up to 4 files separated by NULs, written to a
/// temporary folder and merged as `herdbench merge` does: each file's kind
/// detected, then Monte Carlo files read and merged (sim/montecarlo/monte_carlo_file.h)
/// or suite shards merged (bench/shard/shard_merge.h) into a file there.
int FuzzMerge(const std::uint8_t* data, std::size_t size);

}  // namespace herdbench::fuzz
