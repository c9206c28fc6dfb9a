# warns: initial.theta: 90 rad (the hub angle of link 1)
# Three links, one angle in degrees.
arm:
  links:
    - {length: 0.4, mass_per_length: 0.4, flexural_rigidity: 4.0, modes: 1}
    - {length: 0.3, mass_per_length: 0.4, flexural_rigidity: 4.0, modes: 1}
    - {length: 0.2, mass_per_length: 0.4, flexural_rigidity: 4.0, modes: 1}
initial: {theta: [90, 0, 0]}
control: {kp: [100, 100, 100], kd: [5, 5, 5]}
simulation: {duration: 0.2, output_step: 0.005}
