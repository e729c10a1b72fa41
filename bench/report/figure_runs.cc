#include "bench/report/figure_runs.h"

#include <algorithm>

#include "sim/atomic_file.h"
#include "sim/experiment.h"
#include "sim/run_outputs.h"
#include "sim/scenario_file.h"

namespace herdbench::report {

const std::vector<std::string>& FigureScenarios() {
  static const std::vector<std::string> stems = {
      "table1-inverse", "table1-exponential", "fig4-time-varying"};
  return stems;
}

void WriteFigureTrajectories(const std::string& directory) {
  PrepareOutputDirectory(directory);
  for (const std::string& stem : FigureScenarios()) {
    for (const char* design : {"implicit", "explicit"}) {
      const Scenario s = LoadScenario(ResolveScenarioPath("paper/" + stem),
                                      {{"controller.design", design}});
      const ExperimentResult r = RunExperiment(s);
      // About 1000 rows per file, 9 significant digits: enough for plots.
      CsvFormat format;
      format.every = std::max(1, r.trajectory.steps / 1000);
      format.significant_digits = 9;
      WriteFileAtomically(
          directory + "/trajectory-" + stem + "-" + design + ".csv",
          FormatTrajectoryCsv(r.trajectory, format));
    }
  }
}

}  // namespace herdbench::report
