#pragma once

// The limits every JSON input of herdbench goes through before it is parsed:
// results files (report, compare, baseline, gate, shard merge), Monte Carlo
// files (merge), test sets. Two checks, both without building a document:
//  - the file: only a regular file is read (a folder, a FIFO, a device or a
//    socket is refused up front, naming what it is), and at most
//    kMaxJsonInputBytes of it (a larger file is refused, read no further);
//  - the text: arrays and objects nested deeper than kMaxJsonDepth are
//    refused (a parser, printer or comparison would recurse once per level).
// Part of herdbench_text: no JSON library, so every layer can use it.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace herdbench {

/// The largest JSON input read: 512 MiB.
inline constexpr std::uintmax_t kMaxJsonInputBytes = std::uintmax_t{512} << 20;

/// The deepest nesting of arrays and objects accepted. herdbench's own files
/// nest at most 4 levels.
inline constexpr std::size_t kMaxJsonDepth = 64;

/// A JSON input refused by these limits. what() is "SOURCE: PROBLEM";
/// problem() is PROBLEM alone, for callers that name the source themselves.
class JsonInputError : public std::runtime_error {
 public:
  JsonInputError(std::string source, std::string problem);
  const std::string& source() const { return source_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string source_, problem_;
};

/// The whole text of the regular file `path`. `expected` says what the file
/// should be (e.g. "a Google Benchmark JSON results file") and ends each
/// message. Throws JsonInputError when the file cannot be opened or read,
/// is not a regular file, or holds more than `max_bytes`. A FIFO is never
/// waited on.
std::string ReadJsonInputFile(const std::string& path,
                              const std::string& expected,
                              std::uintmax_t max_bytes = kMaxJsonInputBytes);

/// Throws JsonInputError naming `source` when `text` is longer than
/// `max_bytes` or nests arrays and objects deeper than `max_depth`
/// (brackets inside strings do not count). Linear time, constant memory.
void CheckJsonText(std::string_view text, const std::string& source,
                   std::size_t max_depth = kMaxJsonDepth,
                   std::uintmax_t max_bytes = kMaxJsonInputBytes);

}  // namespace herdbench
