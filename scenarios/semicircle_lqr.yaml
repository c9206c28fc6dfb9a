# Study 2's task and arm under a linear-quadratic regulator instead of PD (beyond the paper).
# The gain is designed once, for the arm linearised at rest at the start of the path, and follows
# the command's hub angles and rates with zero deflection as the reference state:
#   tau = tau_hold - K (x - x_ref),  K = R^-1 B^T P,  A^T P + P A - P B R^-1 B^T P + Q = 0.
# Weights by Bryson's rule, 1/(largest acceptable value)^2: 1 mrad on each hub angle, 1 mm on
# each tip deflection, 0.3 rad/s on each hub rate, 1 N m on each torque.
arm:
  gravity: 0.0
  links:
    - {length: 0.5, density: 7850, youngs_modulus: 210.0e9,
       section: {width: 0.027, thickness: 0.002}, modes: 2}
    - {length: 0.5, density: 7850, youngs_modulus: 210.0e9,
       section: {width: 0.027, thickness: 0.002}, modes: 2}
  payload: {mass: 0.0}
trajectory:
  start: [0.9, 0.0]
  elbow: up
  segments:
    - {type: arc, center: [0.75, 0.0], sweep_deg: 180, duration: 2.0, timing: bang_bang}
    - {type: line, to: [0.9, 0.0], duration: 1.0, timing: bang_bang}
control:
  type: lqr
  lqr_weights:
    theta: [1.0e6, 1.0e6]           # 1/(1 mrad)^2
    tip_deflection: [1.0e6, 1.0e6]  # 1/(1 mm)^2
    dtheta: [11, 11]                # 1/(0.3 rad/s)^2
    torque: [1, 1]                  # 1/(1 N m)^2
simulation:
  duration: 5.0
  output_step: 0.001
  rtol: 3.0e-5
  atol: 3.0e-7
