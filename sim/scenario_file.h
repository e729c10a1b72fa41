#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "sim/scenario.h"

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

/// A `--set path=value` override. The value is parsed as YAML (so "0.1",
/// "[1, 2]", "{lambda: 0.5}" all work).
struct ScenarioOverride {
  std::string path;
  std::string value;
};

/// Parses "path=value"; throws ScenarioError (file "--set") when malformed.
ScenarioOverride ParseOverride(const std::string& text);

/// Resolves a scenario argument: an existing file path, or a name relative to
/// the scenarios folder (with or without ".yaml"), e.g.
/// "paper/table1-inverse". Throws ScenarioError naming the argument when
/// nothing matches, and naming the path and what it is when something that
/// is not a regular file is there (a folder, a FIFO, a device, a socket, a
/// symbolic link that loops or points nowhere).
std::string ResolveScenarioPath(const std::string& argument);

/// The scenarios folder: $HERDBENCH_SCENARIOS if set, else the source tree's.
std::string ScenariosDirectory();

/// Reads, applies the overrides to, and validates a scenario file. Every
/// problem is a ScenarioError naming the file and field. Only a regular
/// file is opened (a FIFO would wait for a writer); anything else is
/// refused as ResolveScenarioPath describes it.
Scenario LoadScenario(const std::string& path,
                      const std::vector<ScenarioOverride>& overrides = {});

/// Same, from YAML text; `source` is used as the file name in messages.
Scenario ParseScenario(const std::string& yaml_text, const std::string& source,
                       const std::vector<ScenarioOverride>& overrides = {});

}  // namespace herdbench
