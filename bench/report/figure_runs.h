#pragma once

// The closed-loop runs behind the report's figures (paper Figs. 2-4): the
// two Table I scenarios and the time-varying one, each with both designs,
// exactly as their scenario files say (the paper's protocol, k_max = 20).
// Written as reduced trajectory.csv files (same columns, docs/contracts.md) named
// trajectory-<scenario>-<design>.csv, so the report can redraw the figures
// without rerunning anything.

#include <string>
#include <vector>

namespace herdbench::report {

/// The scenario file stems (under scenarios/paper/) of the figures.
const std::vector<std::string>& FigureScenarios();

/// Runs every figure scenario with both designs and writes the reduced
/// trajectories into `directory` (created; files written atomically).
/// Throws ScenarioError / OutputError.
void WriteFigureTrajectories(const std::string& directory);

}  // namespace herdbench::report
