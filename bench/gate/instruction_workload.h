#pragma once

// The fixed, small, deterministic workload whose instruction count the CI
// regression gate compares (one per backend). `herdbench-workload BACKEND`
// runs it under `valgrind --tool=callgrind`; `herdbench baseline` starts that
// and records the total Ir as "instructions/<backend>".
//
// The workload: the reference run of paper/table1-inverse (implicit `lm`,
// the paper's protocol) is recorded; the backend is set up with that
// scenario's own options (k_max as in the file, the scenario's tolerances,
// the backend's `solver.options.<backend>` entry); one uncounted warm-up
// solve; then every kWorkloadStride-th recorded sample is solved in order,
// each warm-started from the recorded herder positions. Only the Solve calls
// are inside the measurement window; loading, recording, setup, the warm-up
// and the per-sample bookkeeping are outside it.

#include <string>

namespace herdbench::gate {

/// Scenario stem (scenarios/paper/<stem>.yaml) of the workload.
inline constexpr char kWorkloadScenario[] = "table1-inverse";
/// Every kWorkloadStride-th recorded sample is solved (2000 samples -> 20).
inline constexpr int kWorkloadStride = 100;

/// Opens and closes the measurement window around each counted solve. The
/// default does nothing (a native run); the workload binary's implementation
/// toggles callgrind's event collection.
class MeasurementWindow {
 public:
  virtual ~MeasurementWindow() = default;
  virtual void Open() {}
  virtual void Close() {}
};

/// What the counted solves did (deterministic for a given build).
struct WorkloadSummary {
  std::string backend;
  int solves = 0;     ///< counted solves (inside the window)
  int converged = 0;  ///< of those, status converged
  long iterations = 0;
  long residual_evaluations = 0;
  long jacobian_evaluations = 0;
  /// The build that ran it (filled in by the workload binary; "" if not).
  std::string herdbench_commit, compiler, build_type;
};

/// One line describing the workload (the results file's
/// "instructions_workload" context entry).
std::string InstructionWorkloadDescription();

/// Runs the workload with `backend`, calling window.Open() right before and
/// window.Close() right after every counted Solve. Throws
/// std::invalid_argument for an unknown or not built-in backend or options
/// the backend rejects; ScenarioError when the scenario does not load.
WorkloadSummary RunInstructionWorkload(const std::string& backend,
                                       MeasurementWindow& window);

/// The summary as one line of JSON (what the workload binary prints).
std::string WorkloadSummaryJson(const WorkloadSummary& summary);
/// Inverse of WorkloadSummaryJson; throws std::runtime_error when `text` is
/// not such a line.
WorkloadSummary ParseWorkloadSummaryJson(const std::string& text);

}  // namespace herdbench::gate
