#pragma once

// The instruction-count entries of a results file and how they are added to
// a Google Benchmark 1.7.1 JSON file.
//
// Each backend's count is one benchmark entry shaped like Google
// Benchmark's own iteration entries (so every reader of the format takes
// it), with the count and the number of solves as counters:
//   {"name": "instructions/<backend>", "run_name": same,
//    "run_type": "iteration", "repetitions": 1, "repetition_index": 0,
//    "threads": 1, "iterations": 1, "real_time": 0, "cpu_time": 0,
//    "time_unit": "ns", "instructions": <Ir>, "solves": <count>}
// The file's context gets "instructions_tool" and "instructions_workload".
//
// Google Benchmark writes non-finite doubles as bare NaN / Infinity, which
// no JSON library reads, so entries are added by inserting text into the
// file as written: the rest of the file stays byte for byte what Google
// Benchmark wrote.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace herdbench::gate {

/// A results text that does not have the expected shape; what() names the
/// source and the problem.
class ResultsShapeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Name prefix of the instruction entries.
inline constexpr char kInstructionsPrefix[] = "instructions/";

struct InstructionCount {
  std::string backend;
  std::uint64_t instructions = 0;  ///< callgrind Ir of the workload
  int solves = 0;                  ///< solves inside the measured window
};

/// Context entries, in order (key, string value).
using ContextEntries = std::vector<std::pair<std::string, std::string>>;

/// One entry in Google Benchmark's layout (4-space indent, one key a line,
/// no trailing comma or newline).
std::string FormatInstructionEntry(const InstructionCount& count);

/// `results_json` (a Google Benchmark JSON file; NaN / Infinity tokens
/// allowed) with `context` appended to its "context" object and `counts`
/// to its "benchmarks" array. Throws ResultsShapeError naming `source` when
/// the text is not an object with a "context" object and a "benchmarks"
/// array, or when a key of `context` is already in it.
std::string AppendInstructionResults(
    const std::string& results_json, const std::string& source,
    const ContextEntries& context, const std::vector<InstructionCount>& counts);

/// `results_json` with the string value of its context's `key` replaced by
/// `value`, the rest of the text as it was. Throws ResultsShapeError naming
/// `source` when the context has no such key or its value is not a string.
std::string ReplaceContextString(const std::string& results_json,
                                 const std::string& source,
                                 const std::string& key,
                                 const std::string& value);

/// A whole results file holding only `context` and `counts`, in the same
/// layout.
std::string MakeInstructionResults(const ContextEntries& context,
                                   const std::vector<InstructionCount>& counts);

/// Checks that `text` is a results file a reader of the format can take:
/// JSON apart from bare NaN / Infinity / -Infinity tokens, a top-level
/// object with a "context" object and a "benchmarks" array whose entries
/// are objects with a string "name". Returns the number of entries; throws
/// ResultsShapeError naming `source` otherwise.
int CheckResultsShape(const std::string& text, const std::string& source);

}  // namespace herdbench::gate
