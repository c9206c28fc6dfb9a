# warns: trajectory.start_theta: 30 rad (the hub angle of link 1) is 4.775 turns; if degrees were meant, use start_theta_deg
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
control: {kp: [200, 200], kd: [10, 10]}
trajectory:
  start_theta: [30, -60]
  segments:
    - {type: joint, to: [30.2, -60.1], duration: 0.5}
simulation: {duration: 0.6, output_step: 0.005}
