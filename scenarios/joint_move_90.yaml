# A 90° rest-to-rest move of the paper's arm about its first joint, the elbow held at -60°: the
# hub angle command under the paper's bang-bang law in 1.5 s, then 2 s to watch the residual
# vibration. The paper's arm and PD gains (semicircle_flexible.yaml); horizontal plane.
arm:
  gravity: 0.0
  links:
    - {length: 0.5, density: 7850, youngs_modulus: 210.0e9,
       section: {width: 0.027, thickness: 0.002}, modes: 2}
    - {length: 0.5, density: 7850, youngs_modulus: 210.0e9,
       section: {width: 0.027, thickness: 0.002}, modes: 2}
  payload: {mass: 0.0}
trajectory:
  start_theta_deg: [0, -60]
  segments:
    - {type: joint, to_deg: [90, -60], duration: 1.5, timing: bang_bang}
control:
  kp: [200, 200]
  kd: [10, 10]
simulation:
  duration: 3.5
  output_step: 0.001
  rtol: 3.0e-5
  atol: 3.0e-7
metrics:
  convergence_tolerance: 0.05
