# A wide problem (more herders than evaders, n > m): 6 herders on a 3 m
# circle vs 2 Inverse and 2 Exponential evaders (Table I's first four
# evaders and targets). J_u is 8 x 12, so the root is not unique; solvers
# that accept wide systems pick different roots (lm: the damped
# least-change step; nlopt-slsqp, ipopt: min ||u - u_k||). Our scenario.
name: heterogeneous/wide-6v4
description: "6 herders vs 2 Inverse + 2 Exponential evaders (wide J_u), static targets, 20 s"
T: 0.01
duration: 20
v_max: 0.4
success_radius: 0.05

evaders:
  - {position: [2.1, 0.7], model: inverse}
  - {position: [-0.8, -1.4], model: exponential}
  - {position: [-1.3, 1.8], model: inverse}
  - {position: [2.1, -1.3], model: exponential}

herders:
  - [3.0, 0.0]
  - [1.5, 2.598]
  - [-1.5, 2.598]
  - [-3.0, 0.0]
  - [-1.5, -2.598]
  - [1.5, -2.598]

reference:
  type: static
  targets: [[1.3, 0.5], [-1.5, -0.9], [-0.8, 1.1], [1.8, -0.7]]

solver:
  name: lm
  k_max: 20
  step_tolerance: 1.0e-3
  residual_tolerance: 1.0e-2  # ||f - f*|| <= 1 cm/s counts as converged
  options:                    # per backend; only the selected one's are used
    # The paper's LM: fixed damping, stops on the step epsilon alone.
    lm: {lambda: 0.1, stop_on_residual: false}
    lm-adaptive: {lambda: 0.1} # initial damping (Marquardt rule)
