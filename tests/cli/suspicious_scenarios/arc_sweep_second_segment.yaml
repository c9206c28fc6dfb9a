# warns: trajectory.segments[1].sweep: -8 rad (segment 2's arc) is 1.273 turns
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
control: {kp: [200, 200], kd: [10, 10]}
trajectory:
  start: [0.9, 0.0]
  elbow: up
  segments:
    - {type: line, to: [0.85, 0.0], duration: 0.2}
    - {type: arc, center: [0.75, 0.0], sweep: -8, duration: 60.0}
simulation: {duration: 0.3, output_step: 0.005}
