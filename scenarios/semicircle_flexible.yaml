# The paper's tracking task (section 3.2): the tip follows a semicircle of radius 0.15 m centred
# 0.75 m from the base on the x axis, counter-clockwise from (0.9, 0) to (0.6, 0) in 2 s, then the
# straight line back to (0.9, 0) in 1 s, bang-bang tip acceleration on each, elbow up. The paper's
# arm: two 0.5 m steel strips (7850 kg/m^3, 210 GPa, 27 mm x 2 mm), two modes each, horizontal
# plane, PD on the hub angles with Kp = diag(200, 200), Kd = diag(10, 10); unshaped command.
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
  kp: [200, 200]
  kd: [10, 10]
simulation:
  duration: 5.0          # 3 s of motion, then 2 s to see the residual vibration
  output_step: 0.001
  rtol: 3.0e-5           # against rtol 1e-11: hub 1.7e-7 rad, tip 3.2e-4 (docs/performance.md)
  atol: 3.0e-7
# The paper's model keeps two clamped-free modes per link, with which the first closed-loop mode
# is 2-3 % above its converged value (docs/model.md, "Convergence of the assumed modes"): the
# paper's runs accept that, and warn only when a mode they shape or feed back moves by 5 %.
metrics:
  convergence_tolerance: 0.05
