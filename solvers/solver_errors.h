#pragma once

// The two kinds of error a backend's Setup reports, as types, so callers
// (the scenario loader, the suite) act on them without reading messages.
// Both derive from std::invalid_argument: code that only needs the text can
// keep catching that.

#include <stdexcept>
#include <string>

namespace herdbench {

/// An option that is unknown, does not parse or is out of range. option()
/// is its name as the user spelled it: a CommonOptions field
/// ("residual_tolerance", "step_tolerance", "max_iterations",
/// "time_limit_s") or a backend option (e.g. "lambda"). what() is the whole
/// message, starting with "option '<name>': ".
class OptionError : public std::invalid_argument {
 public:
  OptionError(std::string option, const std::string& message);
  const std::string& option() const noexcept { return option_; }
  /// True when option() names a CommonOptions field.
  bool is_common() const noexcept;

 private:
  std::string option_;
};

/// A problem the backend cannot take (non-positive sizes, more equations
/// than unknowns, a wide system for a square-only backend) or a backend
/// whose library is not built in. what() says which and what to do instead.
class CannotSolveError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace herdbench
