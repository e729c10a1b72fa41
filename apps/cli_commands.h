#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

// The `herdbench` command line: each subcommand registers its flags on the
// shared CLI::App and returns the function to run when it is selected.
// Exit codes: 0 success, 1 a run that did not reach its goal (where a command
// says so), 2 bad input (scenario, flags, options, output folder).

namespace herdbench::cli {

using Command = std::function<int()>;

Command AddSimulateCommand(CLI::App& app);
Command AddListCommand(CLI::App& app);
Command AddRunCommand(CLI::App& app);
Command AddReportCommand(CLI::App& app);
Command AddCompareCommand(CLI::App& app);
Command AddBaselineCommand(CLI::App& app);
Command AddMergeCommand(CLI::App& app);
Command AddMonteCarloCommand(CLI::App& app);
Command AddTestSetCommand(CLI::App& app);
Command AddPlotCommand(CLI::App& app);
Command AddAnimateCommand(CLI::App& app);
Command AddHistoryCommand(CLI::App& app);

/// What `herdbench --version` prints: version, commit, compiler and build
/// type, then one line per registered backend with its library version.
std::string VersionText();

/// One safe path component for folder names (out/<scenario>/...): letters,
/// digits and -_.+ kept with their case, anything else becomes '-'; never
/// empty, never starting with '.', at most 100 characters.
std::string Slug(const std::string& name);

}  // namespace herdbench::cli
