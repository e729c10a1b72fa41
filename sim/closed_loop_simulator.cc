#include "sim/closed_loop_simulator.h"

#include "models/dimension.h"
#include "models/saturation.h"

namespace herdbench {

Trajectory SimulateClosedLoop(Controller& controller, const Herd& plant,
                              const Reference& reference,
                              const Eigen::VectorXd& x0,
                              const Eigen::VectorXd& u0,
                              const SimulationSettings& settings) {
  const int m = plant.num_evaders();
  const int n = static_cast<int>(u0.size()) / kDim;
  const int steps = settings.steps;
  const double T = settings.sample_time;
  Trajectory traj;
  traj.num_evaders = m;
  traj.num_herders = n;
  traj.sample_time = T;
  traj.steps = steps;
  traj.t.resize(steps + 1);
  traj.evaders.resize(kDim * m, steps + 1);
  traj.herders.resize(kDim * n, steps + 1);
  traj.reference.resize(kDim * m, steps + 1);
  traj.command.resize(kDim * n, steps);
  traj.reports.resize(steps);

  Eigen::VectorXd x = x0, u = u0;
  Eigen::VectorXd f(kDim * m), v(kDim * n);
  for (int k = 0;; ++k) {
    const double t = k * T;
    traj.t[k] = t;
    traj.evaders.col(k) = x;
    traj.herders.col(k) = u;
    reference.Evaluate(t, traj.reference.col(k).data(), nullptr, nullptr);
    if (k == steps) break;
    traj.reports[k] = controller.Compute(x, u, t, v);
    traj.command.col(k) = v;
    plant.Velocities(x.data(), u.data(), n, f.data());
    SaturateAgentVelocities(f.data(), m, settings.v_max);
    SaturateAgentVelocities(v.data(), n, settings.v_max);
    x += T * f;
    u += T * v;
  }
  return traj;
}

}  // namespace herdbench
