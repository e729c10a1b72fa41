#include "bench/report/figure_runs.h"

#include <algorithm>

#include <herdbench/sim/output/atomic_file.h>
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/output/run_outputs.h>
#include <herdbench/sim/scenario/scenario_file.h>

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
  WriteRobotariumFigureTrajectories(directory);
}

namespace {

/// Keeps every `every`-th row (and the last) of trajectory.csv in memory.
class ReducedCsv : public ClosedLoopObserver {
 public:
  ReducedCsv(std::string header, int every)
      : out_(std::move(header)), every_(every) {}
  void OnSample(const ClosedLoopSample& sample) override {
    if (sample.k % every_ == 0 || sample.report == nullptr) {
      AppendTrajectoryCsvRow(out_, sample, 9);
    }
  }
  const std::string& text() const { return out_; }

 private:
  std::string out_;
  int every_;
};

}  // namespace

const std::vector<std::string>& RobotariumFigureExperiments() {
  static const std::vector<std::string> stems = {"fig5a", "fig5b", "fig5c",
                                                 "fig5d", "fig6-time-varying"};
  return stems;
}

void WriteRobotariumFigureTrajectories(const std::string& directory) {
  PrepareOutputDirectory(directory);
  std::string models = "experiment,evader,model\n";
  for (const std::string& stem : RobotariumFigureExperiments()) {
    const Scenario s = LoadScenario(ResolveScenarioPath("robotarium/" + stem));
    Experiment e = Experiment::Build(s);
    ReducedCsv csv(TrajectoryCsvHeader(s.num_evaders(), s.num_herders(),
                                       s.robot.unicycle()),
                   std::max(1, s.steps() / 1500));
    RunExperimentStreamed(s, e, csv);
    WriteFileAtomically(directory + "/trajectory-robotarium-" + stem + "-" +
                            std::string(ToString(s.controller.design)) + ".csv",
                        csv.text());
    for (int j = 0; j < s.num_evaders(); ++j) {
      models += stem + "," + std::to_string(j + 1) + "," +
                std::string(ToString(s.evaders[j].plant.kind)) + "\n";
    }
  }
  WriteFileAtomically(directory + "/robotarium-models.csv", models);
}

}  // namespace herdbench::report
