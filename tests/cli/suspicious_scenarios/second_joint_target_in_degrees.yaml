# warns: trajectory.segments[1].to: 9 rad (segment 2's target for joint 2)
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
control: {kp: [200, 200], kd: [10, 10]}
trajectory:
  start_theta: [0, 0]
  segments:
    - {type: joint, to: [0.1, 0.1], duration: 0.2}
    - {type: joint, to: [0.2, 9.0], duration: 200.0}
simulation: {duration: 0.3, output_step: 0.005}
