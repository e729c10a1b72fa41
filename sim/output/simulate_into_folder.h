#pragma once

// One closed-loop run written to its output folder: what `herdbench
// simulate --out DIR` does, shared by the command line and the Python
// module so the two write the same bytes.

#include <cstdio>
#include <string>

#include <herdbench/sim/scenario/scenario.h>

namespace herdbench {

/// Runs `scenario` (overrides applied) and publishes DIR/trajectory.csv and
/// DIR/summary.json at once (sim/output/run_publish.h). Everything that can
/// be refused is checked before anything is created: the experiment is
/// built (ScenarioError naming the field, e.g. a solver option), then the
/// folder (writable, room for the trajectory; OutputError). `progress`:
/// where a progress line goes for runs of more than a few seconds (null:
/// none). Returns the one-line summary (`herdbench simulate` prints it).
std::string SimulateIntoFolder(const Scenario& scenario, const std::string& dir,
                               std::FILE* progress);

}  // namespace herdbench
