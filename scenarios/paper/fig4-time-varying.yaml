# Paper Fig. 4: three herders drive three heterogeneous evaders (two Inverse,
# one Exponential) along time-varying references
#   dx*_j/dt = v*_j,  dy*_j/dt = 0.5 w*_j cos(w*_j t + 2 pi / j)
# with w* = [0.05, 0.1, 0.02] rad/s and v* = 0.05 m/s each, about 500 s.
#
# The paper gives no initial positions. Ours (our choice, not the paper's):
# the references start at the corners of a triangle around the origin
# ((0, 0.7), (0.6, -0.35), (-0.6, -0.35)); each evader starts 0.2 m further
# out from the centroid than its reference, and each herder 2.2 m from the
# centroid in the direction of its evader, so that the herders surround the
# herd, as after the approaching phase the paper assumes (Sec. II; the
# figure's panel (b) shows the herders first driving the evaders onto the
# start of their references). A column of evaders pushed from behind
# (herders all on one side) was tried first and fails with both designs:
# the herders cannot get in front of evaders that overshoot.
# Model parameters are Table I's (gamma = 1, alpha = 0.6, beta = 0.5,
# sigma = 2, r = 1 m), as are T, v_max, K_f, K_h, lambda, epsilon, k_max.
name: paper/fig4-time-varying
description: "Fig. 4, 3 herders vs 2 Inverse + 1 Exponential evaders, sinusoidal references, 500 s"
T: 0.01
duration: 500
v_max: 0.4
success_radius: 0.05

defaults:
  gamma: 1.0
  alpha: 0.6
  beta: 0.5
  sigma: 2.0
  scare_radius: 1.0

evaders:
  - {position: [0.0, 0.9], model: inverse}
  - {position: [0.8, -0.45], model: inverse}
  - {position: [-0.8, -0.45], model: exponential}

herders:
  - [0.0, 2.2]
  - [1.9, -1.1]
  - [-1.9, -1.1]

reference:
  type: sinusoid
  tracks:   # amplitude 0.5 m and phase 2 pi / j are the paper's (defaults)
    - {start: [0.0, 0.7], speed: 0.05, frequency: 0.05}
    - {start: [0.6, -0.35], speed: 0.05, frequency: 0.1}
    - {start: [-0.6, -0.35], speed: 0.05, frequency: 0.02}

controller:
  design: implicit
  K_f: 0.25
  K_h: 50
  mu: 1.0e-3
  integrator: euler
  jacobian: analytic
  predictor: herders

solver:
  name: lm
  k_max: 20
  step_tolerance: 1.0e-3
  residual_tolerance: 1.0e-2  # ||f - f*|| <= 1 cm/s counts as converged
  options:                    # per backend; only the selected one's are used
    # The paper's LM: fixed damping, stops on the step epsilon alone.
    lm: {lambda: 0.1, stop_on_residual: false}
    lm-adaptive: {lambda: 0.1} # initial damping (Marquardt rule)
