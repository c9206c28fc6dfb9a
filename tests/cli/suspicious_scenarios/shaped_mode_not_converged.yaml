# warns: arm.links[i].modes: the shaped link mode 1 is at 1.823 Hz at the start with the scenario's modes and at 1.787 Hz with 4 more per link, 2 % apart: not converged to 1 % (metrics.convergence_tolerance)
# The paper's arm with its two clamped-free modes per link, ZVDD-shaped at its first closed-loop
# mode, without the paper scenarios' acceptance of that truncation (metrics.convergence_tolerance).
arm:
  links:
    - {length: 0.5, density: 7850, youngs_modulus: 210.0e9, section: {width: 0.027, thickness: 0.002}, modes: 2}
    - {length: 0.5, density: 7850, youngs_modulus: 210.0e9, section: {width: 0.027, thickness: 0.002}, modes: 2}
control: {kp: [200, 200], kd: [10, 10]}
trajectory:
  start: [0.9, 0.0]
  elbow: up
  segments:
    - {type: arc, center: [0.75, 0.0], sweep_deg: 180, duration: 2.0, timing: bang_bang}
    - {type: line, to: [0.9, 0.0], duration: 1.0, timing: bang_bang}
shaper: {type: zvdd}
