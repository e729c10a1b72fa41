# A short time-varying run with the explicit design (action dynamics
# integrated with RK4). Phases default to 2*pi/j.
description: "Sinusoid reference, explicit design, RK4"
T: 0.05
duration: 60
evaders:
  - position: [0.0, 0.5]
  - position: [0.0, -0.5]
    model: exponential
herders:
  - [-2.0, 0.0]
  - [-2.0, 1.0]
  - [-2.0, -1.0]
reference:
  type: sinusoid
  tracks:
    - {start: [0.0, 0.5], speed: 0.02, frequency: 0.1}
    - {start: [0.0, -0.5], speed: 0.02, frequency: 0.05, amplitude: 0.3}
controller:
  design: explicit
  integrator: rk4
  K_f: 0.25
  K_h: 50
