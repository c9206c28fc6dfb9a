# warns: arm.geometric_stiffening: link 1 turns at up to 3 rad/s, 79 % of its first frequency 3.8 rad/s
# A fast spin-up in the paper's model, which leaves the centrifugal stiffening out.
arm:
  links:
    - {length: 10.0, mass_per_length: 1.2, flexural_rigidity: 14000.0, modes: 2}
control: {type: prescribed}
trajectory:
  start_theta: [0.0]
  segments:
    - {type: spin_up, rate: [3.0], duration: 15.0}
simulation: {duration: 15.0, output_step: 0.01}
