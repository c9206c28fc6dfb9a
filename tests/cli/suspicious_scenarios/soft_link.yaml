# warns: arm.links[0].flexural_rigidity: the link's first frequency as a bare cantilever is 0.01399 Hz, softer than any arm (below 0.1 Hz)
# A 2 m link of EI = 0.01 N m^2: a strand, not an arm.
arm:
  links:
    - {length: 2.0, mass_per_length: 1.0, flexural_rigidity: 0.01, modes: 2, hub_inertia: 0.02}
control: {kp: [20], kd: [2]}
simulation: {duration: 0.1, output_step: 0.01}
