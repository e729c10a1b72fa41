# Paper Table I, Inverse model, with the implicit configuration the
# root-tracking measurements found best: the paper's herd, targets, gains
# and LM (lambda = 0.1, epsilon = 1 mm, k_max = 20), started at the herders'
# positions, each solve penalised towards them (controller.step_limit
# penalty, mu = 3e-3 1/s^2). Monte Carlo: herdbench montecarlo
# scenarios/tracking/table1-inverse.yaml --runs 100 --seed 1.
name: tracking/table1-inverse
description: "Table I, 5 herders vs 5 Inverse evaders, static targets, 20 s, tracked implicit configuration (lm, penalty mu = 3e-3)"
T: 0.01
duration: 20
v_max: 0.4
success_radius: 0.05

defaults:
  model: inverse
  gamma: 1.0          # Inverse gain
  alpha: 0.6          # Exponential gain when scared
  beta: 0.5           # Exponential calm factor
  sigma: 2.0          # Exponential length scale (m)
  scare_radius: 1.0   # r (m)

evaders:
  - position: [2.1, 0.7]
  - position: [-0.8, -1.4]
  - position: [-1.3, 1.8]
  - position: [2.1, -1.3]
  - position: [1.3, 1.5]

herders:
  - [-3.0, 0.0]
  - [-1.5, 3.0]
  - [3.0, 0.0]
  - [0.0, -3.0]
  - [1.5, 3.0]

reference:
  type: static
  targets: [[1.3, 0.5], [-1.5, -0.9], [-0.8, 1.1], [1.8, -0.7], [0.4, 0.9]]

controller:
  design: implicit
  K_f: 0.25
  K_h: 50
  mu: 1.0e-3
  integrator: euler
  jacobian: analytic
  predictor: herders
  # The best tracked implicit configuration of the root-tracking grid
  # (REPORT.md "Root tracking"): each solve minimises ||h||^2 +
  # mu ||u - u_k||^2, a compromise between the root and the herders'
  # positions.
  step_limit: penalty
  penalty_weight: 3.0e-3

solver:
  name: lm
  k_max: 20
  step_tolerance: 1.0e-3     # epsilon = 1 mm
  # A sample counts as converged when the evaders' velocity error
  # ||h|| = ||f - f*|| is at most 1 cm/s (2.5 % of v_max); the paper's LM
  # itself stops on the step size epsilon alone.
  residual_tolerance: 1.0e-2
  # Settings of the library backends (docs/solvers.md); the built-in lm
  # and lm-adaptive are the same under both profiles.
  profile: warm-start
  options:                    # per backend; only the selected one's are used
    # The paper's LM: fixed damping, stops on the step epsilon alone.
    lm: {lambda: 0.1, stop_on_residual: false}
    lm-adaptive: {lambda: 0.1} # initial damping (Marquardt rule)
