# B-spline tracking (paper section 3.4), curve BS2: a cubic B-spline sweeping from below the x axis
# up and over to the y axis, five control points, traversed in 3 s with bang-bang timing along its
# arc length; the tip stays between 0.55 m and 0.90 m from the base (docs/studies.md). Kp =
# diag(5000, 5000), Kd = diag(100, 100). Flexible links, PD alone.
arm:
  gravity: 0.0
  links:
    - {length: 0.5, density: 7850, youngs_modulus: 210.0e9,
       section: {width: 0.027, thickness: 0.002}, modes: 2}
    - {length: 0.5, density: 7850, youngs_modulus: 210.0e9,
       section: {width: 0.027, thickness: 0.002}, modes: 2}
trajectory:
  start: [0.7, -0.3]
  elbow: up
  segments:
    - type: bspline
      degree: 3
      control_points: [[0.7, -0.3], [0.9, 0.1], [0.5, 0.5], [0.2, 0.6], [0.0, 0.7]]
      duration: 3.0
      timing: bang_bang
control:
  kp: [5000, 5000]
  kd: [100, 100]
simulation:
  duration: 5.0
  output_step: 0.001
  rtol: 1.0e-5           # against rtol 1e-11: hub 4.5e-8 rad, tip 5.5e-4 (docs/performance.md)
  atol: 1.0e-7
# The paper's model keeps two clamped-free modes per link, with which the first closed-loop mode
# is 2-3 % above its converged value (docs/model.md, "Convergence of the assumed modes"): the
# paper's runs accept that, and warn only when a mode they shape or feed back moves by 5 %.
metrics:
  convergence_tolerance: 0.05
