# expect: optimize.max_torque: expected the largest torque each joint may give, in N m (without it the shortest motion has no bound)
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4, flexural_rigidity: 3.8, modes: 2}
control: {kp: [50], kd: [2]}
trajectory:
  start_theta: [0.0]
  segments:
    - {type: joint, to: [1.0], duration: 1.0}
optimize:
  max_residual: 1.0e-3
