#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include <herdbench/sim/closed_loop/closed_loop_simulator.h>
#include <herdbench/sim/experiment/experiment.h>
#include <herdbench/sim/output/output_folder.h>
#include <herdbench/sim/scenario/scenario.h>

namespace herdbench {

/// trajectory.csv (docs/contracts.md): a header row, then one row per sample k
/// with t, p{j}_x, p{j}_y, h{i}_x, h{i}_y, r{j}_x, r{j}_y, iterations,
/// residual, solve_time_s, status, root_jump (the implicit design's
/// max_i ||u_root,i - u_k,i||, sim/closed_loop/root_tracking.h; nan for the explicit
/// design); numbers with 17 significant digits. A last row holds the final
/// state after the last update, with status "end" (or "non_finite" when the
/// run stopped on a non-finite state), iterations 0, residual nan,
/// solve_time_s 0 and root_jump nan.
std::string FormatTrajectoryCsv(const Trajectory& trajectory);

/// A reduced trajectory.csv (same columns) for figures: every `every`-th
/// sample plus the final "end" row, numbers with `significant_digits`.
struct CsvFormat {
  int every = 1;
  int significant_digits = 17;
};
std::string FormatTrajectoryCsv(const Trajectory& trajectory,
                                const CsvFormat& format);

/// The header row of trajectory.csv (with its line break). Unicycle robots
/// (sim/robotarium/robotarium_simulator.h) add, after `root_jump`, p{j}_th and h{i}_th for
/// every robot, then p{j}_v, p{j}_omega, ..., h{i}_v, h{i}_omega (the applied
/// command; nan in the final row).
std::string TrajectoryCsvHeader(int num_evaders, int num_herders,
                                bool unicycle = false);
/// Appends one row of trajectory.csv (with its line break) for a column.
void AppendTrajectoryCsvRow(std::string& out, const ClosedLoopSample& sample,
                            int significant_digits = 17);

/// What summary.json says about the run besides the scenario.
struct RunIdentity {
  std::string solver_name, solver_library, integrator;
};

/// summary.json (docs/contracts.md) with every listed key, plus seed, jacobian,
/// solver_library, status_counts, run_status and herdbench_commit; a robot
/// experiment (`robot` non-null with `used`) adds robot_model,
/// robotarium_checks, barrier_active_fraction and initialisation; the last
/// key, `scene`, is what a drawing of the run needs (sim/output/run_scene.h).
std::string FormatSummaryJson(const Scenario& scenario,
                              const RunMetrics& metrics,
                              const RunIdentity& identity,
                              const RobotRunReport* robot = nullptr);
std::string FormatSummaryJson(const Scenario& scenario,
                              const ExperimentResult& result);

/// Writes both files into `directory` as a pair (see RunOutputWriter).
void WriteRunOutputs(const std::string& directory, const Scenario& scenario,
                     const ExperimentResult& result);

/// The outputs of one run, written as it goes and published as a pair.
///
/// The constructor follows `directory` through symbolic links
/// (ResolveOutputFolder), removes stale temporaries of dead processes,
/// creates the parent folder and a staging folder on the file system DIR
/// lives on: the sibling `.<name>.tmp.<pid>`, or, when DIR is a mount point
/// (or its parent takes no new entries), the run folder
/// `DIR/.herdbench-run.<pid>-<n>` inside it; trajectory.csv starts there and
/// OnSample appends a row per column (so the run keeps no trajectory in
/// memory). Commit writes summary.json beside it, flushes both to disk,
/// takes the CommitLock of DIR's parent and publishes the pair in one step
/// (PublishRun, sim/output/run_publish.h) with SIGINT, SIGTERM and SIGHUP held
/// back. Without Commit (an exception, a failed run) the destructor removes
/// the staging folder; SIGINT, SIGTERM and SIGHUP before the publishing
/// remove it too. Throws OutputError.
class RunOutputWriter : public ClosedLoopObserver {
 public:
  RunOutputWriter(const std::string& directory, int num_evaders,
                  int num_herders, bool unicycle = false);
  ~RunOutputWriter() override;
  RunOutputWriter(const RunOutputWriter&) = delete;
  RunOutputWriter& operator=(const RunOutputWriter&) = delete;

  void OnSample(const ClosedLoopSample& sample) override;
  void Commit(const std::string& summary_json);

  /// Rough size of trajectory.csv for a run, in bytes (for a free-space
  /// check before the run).
  static double EstimatedCsvBytes(int num_evaders, int num_herders, int steps);

 private:
  void Flush();
  std::string directory_;  // as given, for messages
  std::string dir_;        // resolved
  std::string temp_;       // the staging folder; empty once published
  std::FILE* csv_ = nullptr;
  std::string row_;
};

/// The one-line summary `herdbench simulate` prints.
std::string FormatOneLineSummary(const Scenario& scenario,
                                 const RunMetrics& metrics,
                                 const RunIdentity& identity);
std::string FormatOneLineSummary(const Scenario& scenario,
                                 const ExperimentResult& result);

}  // namespace herdbench
