# warns: initial.theta: -7 rad (the hub angle of link 2) is 1.114 turns
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
initial: {theta: [0.1, -7.0]}
control: {kp: [200, 200], kd: [10, 10]}
simulation: {duration: 0.2, output_step: 0.005}
