# warns: trajectory.segments[0].sweep_deg: 400 degrees (segment 1's arc) goes round the circle more than once
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
control: {kp: [200, 200], kd: [10, 10]}
trajectory:
  start: [0.9, 0.0]
  elbow: up
  segments:
    - {type: arc, center: [0.75, 0.0], sweep_deg: 400, duration: 60.0}
simulation: {duration: 0.2, output_step: 0.005}
