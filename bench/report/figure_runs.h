#pragma once

// The closed-loop runs behind the report's figures (paper Figs. 2-4): the
// two Table I scenarios and the time-varying one, each with both designs,
// exactly as their scenario files say (the paper's protocol, k_max = 20).
// Written as reduced trajectory.csv files (same columns, docs/contracts.md)
// named trajectory-<scenario>-<design>.csv, so the report can redraw the
// figures without rerunning anything.

#include <string>
#include <vector>

namespace herdbench::report {

/// The scenario file stems (under scenarios/paper/) of the figures.
const std::vector<std::string>& FigureScenarios();

/// Runs every figure scenario with both designs and writes the reduced
/// trajectories into `directory` (created; files written atomically), then
/// the Robotarium ones (WriteRobotariumFigureTrajectories).
/// Throws ScenarioError / OutputError.
void WriteFigureTrajectories(const std::string& directory);

/// The Robotarium emulation's experiments behind the Fig. 5- and Fig. 6-style
/// figures (scenarios/robotarium/), run with the authors' explicit design as
/// their files say: trajectory-robotarium-<exp>-explicit.csv (with the
/// unicycle columns: headings and commands) and robotarium-models.csv
/// (experiment, evader, model: one row per evader, for the colours).
const std::vector<std::string>& RobotariumFigureExperiments();
void WriteRobotariumFigureTrajectories(const std::string& directory);

}  // namespace herdbench::report
