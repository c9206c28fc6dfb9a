# warns: arm.links[i].modes: the closed-loop mode 6, below the controller's bandwidth, is at 66.41 Hz at the start with the scenario's modes and at 52.66 Hz with 4 more per link, 26 % apart
# Study 7's arm (geared motors of 0.03 kg m^2 at both joints, Kd = 1): the fast joint mode the
# loop makes, on which a sampled controller's stability hangs, moves by a quarter with more modes.
arm:
  links:
    - {length: 0.5, density: 7850, youngs_modulus: 210.0e9, section: {width: 0.027, thickness: 0.002}, modes: 2, hub_inertia: 0.03}
    - {length: 0.5, density: 7850, youngs_modulus: 210.0e9, section: {width: 0.027, thickness: 0.002}, modes: 2, hub_inertia: 0.03}
initial: {theta: [0.45102681179626236, -0.9020536235925247]}
control: {kp: [200, 200], kd: [1, 1]}
simulation: {duration: 0.1, output_step: 0.001}
