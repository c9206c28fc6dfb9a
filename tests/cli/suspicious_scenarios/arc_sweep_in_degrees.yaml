# warns: trajectory.segments[0].sweep: 90 rad (segment 1's arc) is 14.32 turns of the circle; if degrees were meant, use sweep_deg
# The issue's example: sweep in degrees under the radian key.
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
control: {kp: [200, 200], kd: [10, 10]}
trajectory:
  start: [0.9, 0.0]
  elbow: up
  segments:
    - {type: arc, center: [0.75, 0.0], sweep: 90, duration: 1.5, timing: bang_bang}
simulation: {duration: 0.05, output_step: 0.005}
