#include <herdbench/sim/closed_loop/run_progress.h>
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/output/output_folder.h>
#include <herdbench/sim/output/run_outputs.h>
#include <herdbench/sim/output/simulate_into_folder.h>
#include <herdbench/sim/robotarium/robotarium_simulator.h>

namespace herdbench {

std::string SimulateIntoFolder(const Scenario& scenario, const std::string& dir,
                               std::FILE* progress_stream) {
  Experiment experiment = Experiment::Build(scenario);
  const double needed = RunOutputWriter::EstimatedCsvBytes(
      scenario.num_evaders(), scenario.num_herders(), scenario.steps());
  CheckRunOutputFolder(dir, needed);
  RunOutputWriter writer(dir, scenario.num_evaders(), scenario.num_herders(),
                         scenario.robot.unicycle());
  RobotRunReport robot;
  RunProgress progress(writer, scenario.steps(), progress_stream,
                       RunProgress::SteadySeconds);
  const RunMetrics metrics =
      RunExperimentStreamed(scenario, experiment, progress, &robot);
  progress.Finish();
  const RunIdentity identity{experiment.solver_name, experiment.solver_library,
                             experiment.integrator};
  writer.Commit(FormatSummaryJson(scenario, metrics, identity, &robot));
  std::string line = FormatOneLineSummary(scenario, metrics, identity);
  if (robot.used) line += " " + FormatRobotLine(robot);
  return line;
}

}  // namespace herdbench
