#pragma once

#include <Eigen/Core>

#include "control/controller.h"
#include "models/herd.h"
#include "models/reference.h"
#include "sim/trajectory.h"

namespace herdbench {

struct SimulationSettings {
  double sample_time = 0.01;  ///< T
  int steps = 2000;           ///< samples simulated
  double v_max = 0.4;         ///< saturation of every agent's speed
};

/// The closed loop of DESIGN §2, step for step. At sample k (x_k, u_k, t_k):
///   1. record the sample;
///   2. v_k = controller.Compute(x_k, u_k, t_k);
///   3. x_{k+1} = x_k + T sat(f_plant(x_k, u_k)) — the plant's own herd,
///      which may differ from the controller's model;
///   4. u_{k+1} = u_k + T sat(v_k).
/// t_k = k T is computed from k (no accumulated rounding).
///
/// `plant` is the true evader dynamics, `reference` only recorded here (the
/// controller has its own copy inside its HerdingProblem).
Trajectory SimulateClosedLoop(Controller& controller, const Herd& plant,
                              const Reference& reference,
                              const Eigen::VectorXd& x0,
                              const Eigen::VectorXd& u0,
                              const SimulationSettings& settings);

}  // namespace herdbench
