// Scenario files, the public API (sim/scenario_file.h): finding a file,
// reading it, then YAML text -> one document (sim/yaml_document.h) ->
// overrides (sim/scenario_overrides.h) -> validated Scenario
// (sim/scenario_schema.h, through the cursor of sim/scenario_field.h).
#include "sim/scenario_file.h"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

#include "sim/scenario_field.h"
#include "sim/scenario_overrides.h"
#include "sim/scenario_schema.h"
#include "sim/text_safety.h"
#include "sim/yaml_document.h"

#ifndef HERDBENCH_SCENARIOS_DIR
#define HERDBENCH_SCENARIOS_DIR "scenarios"
#endif

namespace herdbench {
namespace {

namespace fs = std::filesystem;
using scenario_reading::ApplyOverrides;
using scenario_reading::BuildScenario;
using scenario_reading::kMaxScenarioFileBytes;
using scenario_reading::LoadDocument;
using scenario_reading::Quote;
using scenario_reading::RethrowNamingOverride;

std::string ComposeWhat(const std::string& file, const std::string& field,
                        const std::string& message) {
  const std::string where = Excerpt(file, 200);
  if (field.empty()) return where + ": " + message;
  return where + ": field '" + Excerpt(field, 120) + "': " + message;
}

}  // namespace

ScenarioError::ScenarioError(std::string file, std::string field,
                             std::string message)
    : std::runtime_error(ComposeWhat(file, field, message)),
      file_(std::move(file)),
      field_(std::move(field)),
      message_(std::move(message)) {}

std::string ScenariosDirectory() {
  const char* env = std::getenv("HERDBENCH_SCENARIOS");
  if (env && *env) return env;
  return HERDBENCH_SCENARIOS_DIR;
}

std::string ResolveScenarioPath(const std::string& argument) {
  if (argument.empty()) {
    throw ScenarioError(
        "(empty scenario argument)", "",
        "expected a scenario file or name; run `herdbench list` to see the "
        "scenarios");
  }
  std::error_code ec;
  if (fs::is_regular_file(argument, ec)) return argument;
  const fs::path dir = ScenariosDirectory();
  const fs::path by_name = dir / argument;
  const fs::path with_extension = dir / (argument + ".yaml");
  for (const fs::path& candidate : {by_name, with_extension}) {
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  }
  std::string message = fs::is_directory(argument, ec)
                            ? "is a folder, not a scenario file"
                            : "no such scenario file";
  message += " (looked for '" + argument + "', '" + by_name.string() +
             "' and '" + with_extension.string() +
             "'); run `herdbench list` to see the scenarios";
  throw ScenarioError(argument, "", message);
}

Scenario LoadScenario(const std::string& path,
                      const std::vector<ScenarioOverride>& overrides) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw ScenarioError(path, "", "no such file");
  if (fs::is_directory(status))
    throw ScenarioError(path, "", "is a folder, not a scenario file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, "", "cannot open the file for reading");
  // Read at most one byte more than a scenario may have (LoadDocument
  // reports the size), so a huge file or device is not read whole.
  std::string text(kMaxScenarioFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ScenarioError(path, "", "could not read the file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  return ParseScenario(text, path, overrides);
}

Scenario ParseScenario(const std::string& yaml_text, const std::string& source,
                       const std::vector<ScenarioOverride>& overrides) {
  YAML::Node root = LoadDocument(yaml_text, source);
  ApplyOverrides(root, overrides, source);
  try {
    return BuildScenario(root, source);
  } catch (const ScenarioError& e) {
    RethrowNamingOverride(e, overrides);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, "", "could not read the YAML: " + Quote(e.msg));
  }
}

}  // namespace herdbench
