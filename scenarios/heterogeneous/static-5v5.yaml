# A heterogeneous herd with static targets: 5 herders vs 3 Inverse and 2
# Exponential evaders with per-evader parameters. Geometry as the paper's
# Table I (initial positions, targets, herders); the parameters vary by
# evader around Table I's values. Our scenario, not the paper's.
name: heterogeneous/static-5v5
description: "5 herders vs 3 Inverse + 2 Exponential evaders, mixed parameters, static targets, 20 s"
T: 0.01
duration: 20
v_max: 0.4
success_radius: 0.05

evaders:
  - {position: [2.1, 0.7], model: inverse, gamma: 1.0}
  - {position: [-0.8, -1.4], model: exponential, alpha: 0.6, beta: 0.5, sigma: 2.0, scare_radius: 1.0}
  - {position: [-1.3, 1.8], model: inverse, gamma: 0.8}
  - {position: [2.1, -1.3], model: exponential, alpha: 0.5, beta: 0.4, sigma: 1.8, scare_radius: 0.8}
  - {position: [1.3, 1.5], model: inverse, gamma: 1.2}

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

solver:
  name: lm
  k_max: 20
  step_tolerance: 1.0e-3
  residual_tolerance: 1.0e-2  # ||f - f*|| <= 1 cm/s counts as converged
  options:                    # per backend; only the selected one's are used
    # The paper's LM: fixed damping, stops on the step epsilon alone.
    lm: {lambda: 0.1, stop_on_residual: false}
    lm-adaptive: {lambda: 0.1} # initial damping (Marquardt rule)
