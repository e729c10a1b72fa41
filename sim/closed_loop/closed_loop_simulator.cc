#include <herdbench/sim/closed_loop/closed_loop_simulator.h>

#include <optional>

#include <herdbench/models/dimension.h>
#include <herdbench/models/saturation.h>

namespace herdbench {
namespace {

/// Keeps every column in a Trajectory.
class TrajectoryRecorder : public ClosedLoopObserver {
 public:
  TrajectoryRecorder(Trajectory& traj, int m, int n, int steps) : traj_(traj) {
    traj.t.resize(steps + 1);
    traj.evaders.resize(kDim * m, steps + 1);
    traj.herders.resize(kDim * n, steps + 1);
    traj.reference.resize(kDim * m, steps + 1);
    traj.command.resize(kDim * n, steps);
    traj.reports.resize(steps);
  }
  void OnSample(const ClosedLoopSample& s) override {
    traj_.t[s.k] = s.t;
    traj_.evaders.col(s.k) = *s.x;
    traj_.herders.col(s.k) = *s.u;
    traj_.reference.col(s.k) = *s.reference;
    if (s.report != nullptr) {
      traj_.reports[s.k] = *s.report;
      traj_.command.col(s.k) = *s.command;
    }
    if (s.tracking != nullptr) {
      if (traj_.tracking.size() <= static_cast<std::size_t>(s.k)) {
        traj_.tracking.resize(traj_.reports.size());
      }
      traj_.tracking[s.k] = *s.tracking;
    }
  }

 private:
  Trajectory& traj_;
};

}  // namespace

SampleRootTracking::SampleRootTracking(const Controller& controller,
                                       double v_max) {
  if (controller.design() == ControllerDesign::kImplicit) {
    tracker_.emplace(controller.sample_time(), v_max);
  }
}

void SampleRootTracking::Observe(const Eigen::VectorXd& u,
                                 const Eigen::VectorXd& v,
                                 ClosedLoopSample& sample) {
  if (!tracker_) return;
  last_ = tracker_->Observe(u, v);
  sample.tracking = &last_;
}

bool StopsAtSuccess(int k, const Eigen::VectorXd& x, const Eigen::VectorXd& r,
                    double radius) {
  return k >= 1 && ErrorMax(x, r) <= radius;
}

ClosedLoopOutcome RunClosedLoop(Controller& controller, const Herd& plant,
                                const Reference& reference,
                                const Eigen::VectorXd& x0,
                                const Eigen::VectorXd& u0,
                                const SimulationSettings& settings,
                                ClosedLoopObserver& observer) {
  const int m = plant.num_evaders();
  const int n = static_cast<int>(u0.size()) / kDim;
  const int steps = settings.steps;
  const double T = controller.sample_time();
  ClosedLoopOutcome outcome;
  outcome.steps = steps;

  Eigen::VectorXd x = x0, u = u0;
  Eigen::VectorXd f(kDim * m), v(kDim * n), r(kDim * m);
  SampleRootTracking tracking(controller, settings.v_max);
  for (int k = 0;; ++k) {
    ClosedLoopSample sample;
    sample.k = k;
    sample.t = k * T;
    sample.x = &x;
    sample.u = &u;
    sample.reference = &r;
    reference.Evaluate(sample.t, r.data(), nullptr, nullptr);
    if (k == steps || outcome.non_finite_state) {
      sample.non_finite_end = outcome.non_finite_state;
      observer.OnSample(sample);
      break;
    }
    if (settings.stop_at_success &&
        StopsAtSuccess(k, x, r, settings.success_radius)) {
      outcome.steps = k;  // this column is the final state
      observer.OnSample(sample);
      break;
    }
    const SolveReport report = controller.Compute(x, u, sample.t, v);
    sample.report = &report;
    sample.command = &v;
    tracking.Observe(u, v, sample);
    observer.OnSample(sample);
    plant.Velocities(x.data(), u.data(), n, f.data());
    SaturateAgentVelocities(f.data(), m, settings.v_max);
    SaturateAgentVelocities(v.data(), n, settings.v_max);
    x += T * f;
    u += T * v;
    if (!x.allFinite() || !u.allFinite()) {
      // Nothing sensible follows a NaN or infinite state: end the run here,
      // with that state as its final column.
      outcome.non_finite_state = true;
      outcome.steps = k + 1;
    }
  }
  return outcome;
}

Trajectory SimulateClosedLoop(Controller& controller, const Herd& plant,
                              const Reference& reference,
                              const Eigen::VectorXd& x0,
                              const Eigen::VectorXd& u0,
                              const SimulationSettings& settings) {
  const int m = plant.num_evaders();
  const int n = static_cast<int>(u0.size()) / kDim;
  Trajectory traj;
  traj.num_evaders = m;
  traj.num_herders = n;
  traj.sample_time = controller.sample_time();
  TrajectoryRecorder recorder(traj, m, n, settings.steps);
  const ClosedLoopOutcome outcome =
      RunClosedLoop(controller, plant, reference, x0, u0, settings, recorder);
  traj.steps = outcome.steps;
  traj.non_finite_state = outcome.non_finite_state;
  if (outcome.steps != settings.steps) {
    const int columns = outcome.steps + 1;
    traj.t.resize(columns);
    traj.evaders.conservativeResize(Eigen::NoChange, columns);
    traj.herders.conservativeResize(Eigen::NoChange, columns);
    traj.reference.conservativeResize(Eigen::NoChange, columns);
    traj.command.conservativeResize(Eigen::NoChange, outcome.steps);
    traj.reports.resize(outcome.steps);
    if (!traj.tracking.empty()) traj.tracking.resize(outcome.steps);
  }
  return traj;
}

void ForEachRecordedSample(const Trajectory& tr, int every,
                           const std::function<void(const ClosedLoopSample&)>& fn) {
  if (every < 1) every = 1;
  Eigen::VectorXd x, u, r;
  for (int k = 0; k <= tr.steps; ++k) {
    if (k % every != 0 && k != tr.steps) continue;
    x = tr.evaders.col(k);
    u = tr.herders.col(k);
    r = tr.reference.col(k);
    ClosedLoopSample sample;
    sample.k = k;
    sample.t = tr.t[k];
    sample.x = &x;
    sample.u = &u;
    sample.reference = &r;
    sample.report = k < tr.steps ? &tr.reports[k] : nullptr;
    sample.tracking = k < tr.steps && !tr.tracking.empty() ? &tr.tracking[k]
                                                            : nullptr;
    sample.non_finite_end = k == tr.steps && tr.non_finite_state;
    fn(sample);
  }
}

}  // namespace herdbench
