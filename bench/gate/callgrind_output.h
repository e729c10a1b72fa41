#pragma once

// Reading the instruction total out of a callgrind output file
// (valgrind --tool=callgrind --callgrind-out-file=FILE).

#include <cstdint>
#include <stdexcept>
#include <string>

namespace herdbench::gate {

/// A callgrind output that cannot be used; what() names the file and why.
class CallgrindOutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The total of the Ir event (instructions executed while collection was
/// on) in callgrind output `text`: the Ir column of the "totals:" line,
/// summed over parts when a file holds several; "summary:" lines are used
/// only when there is no "totals:" line. `source` names the text in
/// messages. Throws CallgrindOutputError when there is no "events:" line,
/// Ir is not among the events, or no total can be read.
std::uint64_t ParseCallgrindInstructionTotal(const std::string& text,
                                             const std::string& source);

/// The same, read from a file (throws CallgrindOutputError when unreadable).
std::uint64_t ReadCallgrindInstructionTotal(const std::string& path);

}  // namespace herdbench::gate
