#pragma once

// The error of every scenario problem. At the bottom of sim/: the reader's
// internals, the experiment builder and the Monte Carlo layer include this
// header, never the higher sim/scenario/scenario_file.h, for it.

#include <stdexcept>
#include <string>

namespace herdbench {

/// A bad scenario: names the file, the field (dotted path, e.g.
/// "solver.k_max" or "evaders.2.gamma") and what was expected.
/// what() is "FILE: field 'FIELD': MESSAGE".
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, std::string field, std::string message);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_, field_, message_;
};

}  // namespace herdbench
