#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>

#include <herdbench/control/controller.h>
#include <herdbench/models/herd.h>
#include <herdbench/models/reference.h>
#include <herdbench/sim/closed_loop/root_tracking.h>
#include <herdbench/sim/closed_loop/trajectory.h>

namespace herdbench {

/// What a run needs besides its controller. There is no sample time here:
/// the controller owns T (Controller::sample_time()) and the simulator steps
/// at the controller's T, so the two cannot disagree.
struct SimulationSettings {
  int steps = 2000;    ///< samples simulated
  double v_max = 0.4;  ///< saturation of every agent's speed
  /// The authors' stopping rule (scenario stop_at_success): the run ends at
  /// the first sample k >= 1 whose evaders are all within success_radius of
  /// the reference; that column is the final one.
  bool stop_at_success = false;
  double success_radius = 0.05;  ///< m
};

/// Whether the stopping rule ends a run at column k (k >= 1, every evader
/// of x within `radius` of r).
bool StopsAtSuccess(int k, const Eigen::VectorXd& x, const Eigen::VectorXd& r,
                    double radius);

/// One recorded column of a run: sample k with the controller's report, or
/// the final column (report and command null).
struct ClosedLoopSample {
  int k = 0;
  double t = 0.0;
  const Eigen::VectorXd* x = nullptr;          ///< evader positions x_k
  const Eigen::VectorXd* u = nullptr;          ///< herder positions u_k
  const Eigen::VectorXd* reference = nullptr;  ///< x*(t_k)
  const SolveReport* report = nullptr;         ///< null for the final column
  const Eigen::VectorXd* command = nullptr;    ///< v_k, null for the final column
  /// The implicit design's root tracking at this sample (sim/closed_loop/root_tracking.h);
  /// null for the explicit design and the final column.
  const RootTrackingSample* tracking = nullptr;
  /// The final column of a run stopped by a non-finite state.
  bool non_finite_end = false;
  /// Unicycle robots only (sim/robotarium/robotarium_simulator.h), else null: every
  /// robot's heading (m + n, evaders first) and the applied (v, omega)
  /// (2 (m + n), null for the final column).
  const Eigen::VectorXd* headings = nullptr;
  const Eigen::VectorXd* unicycle_command = nullptr;
};

/// The per-sample root tracking of a loop, shared by both simulators
/// (RunClosedLoop and the Robotarium loop) so their samples carry the same
/// tracking: a RootTracker for an implicit controller, nothing for the
/// explicit design (its commands are not roots).
class SampleRootTracking {
 public:
  /// v_max: the saturation of the herders' speed; T is the controller's.
  SampleRootTracking(const Controller& controller, double v_max);
  /// Tracks the command v computed at herder positions u and points
  /// sample.tracking at the result (left null for the explicit design),
  /// valid until the next call.
  void Observe(const Eigen::VectorXd& u, const Eigen::VectorXd& v,
               ClosedLoopSample& sample);

 private:
  std::optional<RootTracker> tracker_;
  RootTrackingSample last_;
};

/// Receives every column of a run as it happens, so a run need not keep its
/// trajectory in memory (sim/output/run_outputs.h streams it to disk). May throw;
/// the run then stops with that exception.
class ClosedLoopObserver {
 public:
  virtual ~ClosedLoopObserver() = default;
  virtual void OnSample(const ClosedLoopSample& sample) = 0;
};

/// How a run ended.
struct ClosedLoopOutcome {
  /// samples run (the planned number unless it diverged or the stopping
  /// rule ended it)
  int steps = 0;
  /// The state x_{k+1} or u_{k+1} after sample k was not finite: the run
  /// stopped there, the final column holds that state (at t_{k+1}).
  bool non_finite_state = false;
};

/// The closed loop of the reference protocol (docs/mathematics.md §7), step
/// for step. At sample k (x_k, u_k, t_k):
///   1. v_k = controller.Compute(x_k, u_k, t_k); the sample is handed to
///      the observer;
///   2. x_{k+1} = x_k + T sat(f_plant(x_k, u_k)) — the plant's own herd,
///      which may differ from the controller's model;
///   3. u_{k+1} = u_k + T sat(v_k).
/// For an implicit controller each sample also carries its root tracking
/// (RootTracker on u_k and the unsaturated v_k).
/// T = controller.sample_time(); t_k = k T is computed from k (no
/// accumulated rounding). A non-finite
/// x_{k+1} or u_{k+1} ends the run (see ClosedLoopOutcome).
///
/// `plant` is the true evader dynamics, `reference` only recorded here (the
/// controller has its own copy inside its HerdingProblem).
ClosedLoopOutcome RunClosedLoop(Controller& controller, const Herd& plant,
                                const Reference& reference,
                                const Eigen::VectorXd& x0,
                                const Eigen::VectorXd& u0,
                                const SimulationSettings& settings,
                                ClosedLoopObserver& observer);

/// The same, recording the whole trajectory in memory.
Trajectory SimulateClosedLoop(Controller& controller, const Herd& plant,
                              const Reference& reference,
                              const Eigen::VectorXd& x0,
                              const Eigen::VectorXd& u0,
                              const SimulationSettings& settings);

/// Feeds the columns of a recorded trajectory to `fn` as the samples a run
/// gives its observer: every `every`-th column (every >= 1) and the final
/// one, in order. The pointers in a sample are valid during the call only.
void ForEachRecordedSample(const Trajectory& trajectory, int every,
                           const std::function<void(const ClosedLoopSample&)>& fn);

}  // namespace herdbench
