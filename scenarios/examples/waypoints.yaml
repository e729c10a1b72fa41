# Two evaders driven through three sets of targets (piecewise-constant
# reference). Each waypoint's targets hold from its time until the next one.
description: "Waypoints: two inverse-model evaders visit three target sets"
T: 0.01
duration: 60
evaders:
  - position: [1.0, 0.5]
  - position: [-1.0, -0.5]
herders:
  - [-2.5, 0.0]
  - [2.5, 0.0]
reference:
  type: waypoints
  waypoints:
    - time: 0
      targets: [[0.5, 0.5], [-0.5, -0.5]]
    - time: 20
      targets: [[0.5, -0.5], [-0.5, 0.5]]
    - time: 40
      targets: [[0.0, 0.8], [0.0, -0.8]]
solver:
  options:
    lm: {lambda: 0.1, stop_on_residual: false}  # the paper's LM
