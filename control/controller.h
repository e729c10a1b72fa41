#pragma once

#include <Eigen/Core>

#include <herdbench/control/controller_choices.h>
#include <herdbench/solvers/solve_report.h>

namespace herdbench {

/// A herding controller: at sample k it turns (x_k, u_k, t_k) into a herder
/// velocity command v_k (kDim*n); the simulator then applies
/// u_{k+1} = u_k + T * sat(v_k) per herder (docs/mathematics.md §7, step 4).
///   implicit design: v_k = (u_root - u_k) / T
///   explicit design: v_k = du/dt from the action dynamics (or, with rk4 /
///                    adaptive integration, the mean rate over the sample)
///
/// Sample time: a controller is built for one sample time T (its command is
/// a rate over one sample) and is the owner of T during a run — the
/// simulators (sim/closed_loop/closed_loop_simulator.h, sim/robotarium/robotarium_simulator.h) and
/// the run metrics take T from sample_time(), so the controller's T and the
/// simulator's cannot disagree.
class Controller {
 public:
  virtual ~Controller() = default;
  virtual ControllerDesign design() const = 0;
  /// T (s), > 0, fixed at construction.
  virtual double sample_time() const = 0;
  /// Fills `velocity` and returns the sample's report: iterations, eta
  /// (residual_norm), tau (solve_time_s), status. Never throws.
  virtual SolveReport Compute(const Eigen::VectorXd& x,
                              const Eigen::VectorXd& u, double t,
                              Eigen::Ref<Eigen::VectorXd> velocity) = 0;
};

}  // namespace herdbench
