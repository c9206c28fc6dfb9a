# warns: trajectory.segments[0].to: 45 rad (segment 1's target for joint 1) is 7.162 turns; if degrees were meant, use to_deg
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
control: {kp: [200, 200], kd: [10, 10]}
trajectory:
  start_theta: [0, 0]
  segments:
    - {type: joint, to: [45, 10], duration: 100.0}
simulation: {duration: 0.2, output_step: 0.005}
