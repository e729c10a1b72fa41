# Paper Fig. 5b (Sec. V, Robotarium): 3 herders vs 3 Exponential evaders.

# Model parameters are the paper's for the static experiments (gamma = 0.025,
# alpha = 0.05, sigma = 1.2; beta = 0.5, r = 1 m); T = 0.033 s and
# v_max = 0.2 m/s are the Robotarium's. Start positions and targets are
# those of the authors' experiment scripts.
name: robotarium/fig5b
description: "Fig. 5b, Robotarium emulation: 3 herders vs 3 Exponential evaders, 132 s"
T: 0.033
duration: 132
v_max: 0.2
success_radius: 0.05
seed: 1

defaults:
  gamma: 0.025
  alpha: 0.05
  beta: 0.5
  sigma: 1.2
  scare_radius: 1.0

evaders:
  - {position: [-0.4, -0.4], model: exponential}
  - {position: [0, 0], model: exponential}
  - {position: [0.5, 0.1], model: exponential}

herders:
  - [-1.4, 0]
  - [0, -0.8]
  - [1.2, 0.8]

reference:
  type: static
  targets: [[-0.05, -0.25], [0, 0.15], [0.45, -0.25]]
  assignment: given

controller:
  design: explicit         # the authors' scripts run the explicit design
  K_f: 0.25
  K_h: 50
  mu: 1.0e-3
  integrator: euler
  jacobian: analytic
  predictor: herders

solver:                    # for --controller implicit
  name: lm
  k_max: 20
  step_tolerance: 1.0e-3
  residual_tolerance: 1.0e-3  # ||f - f*|| <= 1 mm/s (0.5 % of v_max)
  options:
    lm: {lambda: 0.1, stop_on_residual: false}
    lm-adaptive: {lambda: 0.1}

# The Robotarium emulation (docs/robotarium_emulation.md): GRITSBot X
# unicycles in the 3.2 m x 2 m arena, velocities clipped to keep every robot
# within +-1.5 m x +-0.9 m, the single-integrator and the unicycle barrier
# certificates. The platform sets the certificates' values, the wheel base
# and the checks: robotarium-matlab, the simulator the authors ran, with
# their values (safety radius 0.14 m, gain 30); --set
# robot.platform=robotarium-python for the Python simulator 2.x.
robot:
  model: unicycle
  platform: robotarium-matlab
  mapping: projection      # gains 1 and pi (the Robotarium's si_to_uni dynamics)
  initialise: true         # drive to the start poses first (waypoint controller)
arena:
  enabled: true
  width: 3.2
  height: 2.0
  margin_x: 1.5
  margin_y: 0.9
barrier:
  enabled: true
  certificate: both
