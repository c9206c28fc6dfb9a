# B-spline tracking (paper section 3.4), curve BS1: an S-shaped cubic B-spline through the right
# half of the workspace, five control points, traversed in 3 s with bang-bang timing along its arc
# length. The control points keep the tip between 0.40 m and 0.90 m from the base, away from the
# singular circles of the arm (the stretched arm at 1 m, the folded arm at 0 m), so that the
# inverse kinematics stays well conditioned (docs/studies.md). High gains, as the paper uses for
# B-splines: Kp = diag(5000, 5000), Kd = diag(100, 100). Flexible links, PD alone.
arm:
  gravity: 0.0
  links:
    - {length: 0.5, density: 7850, youngs_modulus: 210.0e9,
       section: {width: 0.027, thickness: 0.002}, modes: 2}
    - {length: 0.5, density: 7850, youngs_modulus: 210.0e9,
       section: {width: 0.027, thickness: 0.002}, modes: 2}
trajectory:
  start: [0.9, 0.0]
  elbow: up
  segments:
    - type: bspline
      degree: 3
      control_points: [[0.9, 0.0], [0.8, 0.3], [0.6, 0.0], [0.45, -0.25], [0.4, 0.1]]
      duration: 3.0
      timing: bang_bang
control:
  kp: [5000, 5000]
  kd: [100, 100]
simulation:
  duration: 5.0
  output_step: 0.001
  rtol: 3.0e-5           # against rtol 1e-11: hub 2.8e-7 rad, tip 3.7e-4 (docs/performance.md)
  atol: 3.0e-7
# The paper's model keeps two clamped-free modes per link, with which the first closed-loop mode
# is 2-3 % above its converged value (docs/model.md, "Convergence of the assumed modes"): the
# paper's runs accept that, and warn only when a mode they shape or feed back moves by 5 %.
metrics:
  convergence_tolerance: 0.05
