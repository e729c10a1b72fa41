# The controller's model differs from the plant: the first evader is really
# exponential with alpha = 0.6, but the controller believes alpha = 0.45; the
# second evader's gain is overestimated by 20 %.
description: "Model mismatch: the controller's parameters are off"
T: 0.01
duration: 20
defaults:
  model: exponential
  alpha: 0.6
  beta: 0.5
  sigma: 2.0
  scare_radius: 1.0
evaders:
  - position: [2.1, 0.7]
    estimate: {alpha: 0.45}
  - position: [-0.8, -1.4]
    model: inverse
    gamma: 1.0
    estimate: {gamma: 1.2}
herders:
  - [-3.0, 0.0]
  - [-1.5, 3.0]
reference:
  type: static
  targets: [[1.3, 0.5], [-1.5, -0.9]]
