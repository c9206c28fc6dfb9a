# warns: shaper.frequency: 11.3 Hz is
# Under LQR too the shaper is checked against the closed loop's modes.
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
control:
  type: lqr
  lqr_weights: {theta: [1.0e6, 1.0e6], tip_deflection: [1.0e6, 1.0e6], dtheta: [11, 11], torque: [1, 1]}
trajectory:
  start: [0.9, 0.0]
  elbow: up
  segments:
    - {type: arc, center: [0.75, 0.0], sweep_deg: 180, duration: 2.0, timing: bang_bang}
    - {type: line, to: [0.9, 0.0], duration: 1.0, timing: bang_bang}
shaper: {type: zv, frequency: 11.3, damping: 0.0}
simulation: {duration: 0.2, output_step: 0.005}
