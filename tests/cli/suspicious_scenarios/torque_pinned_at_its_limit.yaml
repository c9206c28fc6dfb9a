# warns: control.torque_limit: a joint is at its torque limit on 100 % of the rows
# A 90-degree move in half a second on a motor of 0.05 N m: the joint is pinned at its limit.
arm:
  links:
    - {length: 0.5, mass_per_length: 0.42, flexural_rigidity: 3.78, modes: 2, hub_inertia: 0.01}
control: {kp: [200], kd: [10], torque_limit: [0.05]}
trajectory:
  start_theta: [0]
  segments:
    - {type: joint, to_deg: [90], duration: 0.5}
simulation: {duration: 2.0, output_step: 0.005}
