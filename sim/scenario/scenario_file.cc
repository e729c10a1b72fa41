// Scenario files, the public API (sim/scenario/scenario_file.h): finding a
// file, reading it, then YAML text -> one document
// (sim/scenario/yaml_document.h) -> overrides
// (sim/scenario/scenario_overrides.h) -> validated Scenario
// (sim/scenario/scenario_schema.h, through the cursor of
// sim/scenario/scenario_field.h).
#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

#include <herdbench/sim/scenario/scenario_field.h>
#include <herdbench/sim/scenario/scenario_file.h>
#include <herdbench/sim/scenario/scenario_overrides.h>
#include <herdbench/sim/scenario/scenario_schema.h>
#include <herdbench/sim/scenario/yaml_document.h>
#include <herdbench/sim/text/text_safety.h>

namespace herdbench {
namespace {

namespace fs = std::filesystem;
using scenario_reading::ApplyOverrides;
using scenario_reading::BuildScenario;
using scenario_reading::kMaxScenarioFileBytes;
using scenario_reading::LoadDocument;
using scenario_reading::Quote;
using scenario_reading::RethrowNamingOverride;

/// What `path` is when it exists (or is a link) but is not a regular file
/// one can read a scenario from, following symbolic links; "" for a
/// regular file and for nothing at all.
std::string NotAFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISREG(st.st_mode)) return "";
    if (S_ISDIR(st.st_mode)) return "is a folder, not a scenario file";
    if (S_ISFIFO(st.st_mode)) {
      return "is a FIFO (a named pipe, or /dev/stdin fed by a pipe), not a "
             "scenario file; save the scenario to a file";
    }
    if (S_ISCHR(st.st_mode))
      return "is a character device, not a scenario file";
    if (S_ISBLK(st.st_mode)) return "is a block device, not a scenario file";
    if (S_ISSOCK(st.st_mode)) return "is a socket, not a scenario file";
    return "is not a regular file";
  }
  const int error = errno;
  if (error == ELOOP) {
    return "is a symbolic link that loops (too many levels of symbolic "
           "links), not a scenario file";
  }
  struct stat link {};
  if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode))
    return "is a symbolic link to nothing (a dangling link)";
  if (error == EACCES) return "cannot be reached: permission denied";
  return "";
}

}  // namespace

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
  // Something is there but it is not a file: say what it is.
  for (const std::string& candidate :
       {argument, with_extension.string(), by_name.string()}) {
    const std::string what = NotAFile(candidate);
    if (!what.empty()) throw ScenarioError(candidate, "", what);
  }
  throw ScenarioError(argument, "",
                      "no such scenario file (looked for '" + argument +
                          "', '" + by_name.string() + "' and '" +
                          with_extension.string() +
                          "'); run `herdbench list` to see the scenarios");
}

Scenario LoadScenario(const std::string& path,
                      const std::vector<ScenarioOverride>& overrides) {
  // Only a regular file is opened: a FIFO would wait for a writer, a
  // device never end.
  const std::string what = NotAFile(path);
  if (!what.empty()) throw ScenarioError(path, "", what);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw ScenarioError(path, "", "no such file");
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
