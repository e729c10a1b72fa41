# Paper Fig. 6 (Sec. V, Robotarium): 3 herders drive 2 heterogeneous evaders
# (one Inverse, one Exponential) along time-varying references.
# The paper's values: K_f = 0.5 I, gamma = 0.05, alpha = 0.2 (sigma = 1.2,
# beta = 0.5, r = 1 m as in the static experiments); T = 0.033 s,
# v_max = 0.2 m/s. The references (from the authors' experiment script) start
# at (0, 0.3) and (-0.7, -0.3) and hold for the first 500 samples (16.5 s);
# then x*_j moves at v_j = [0.001, 0.0025] m/s and
# y*_j = y*_j(0) + 0.07 sin(w_j t + 2 pi / j) with w = [0, 0.03] rad/s; the
# controller gets the matching feedforward dx*/dt. 15 000 samples (495 s).
name: robotarium/fig6-time-varying
description: "Fig. 6, Robotarium emulation: 3 herders vs 1 Inverse + 1 Exponential evader, time-varying references, 495 s"
T: 0.033
duration: 495
v_max: 0.2
success_radius: 0.05
seed: 1

defaults:
  gamma: 0.05
  alpha: 0.2
  beta: 0.5
  sigma: 1.2
  scare_radius: 1.0

evaders:
  - {position: [-0.05, 0.2], model: inverse}
  - {position: [-0.55, -0.2], model: exponential}

herders:
  - [-1.4, 0.0]
  - [0.0, -0.8]
  - [1.2, 0.8]

reference:
  type: sinusoid
  assignment: given
  tracks:
    - {start: [0.0, 0.3], speed: 0.001, frequency: 0.0, amplitude: 0.07, hold: 16.5}
    - {start: [-0.7, -0.3], speed: 0.0025, frequency: 0.03, amplitude: 0.07, hold: 16.5}

controller:
  design: explicit         # the authors' scripts run the explicit design
  K_f: 0.5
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
