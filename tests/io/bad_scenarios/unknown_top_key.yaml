# expect: armm: unknown key (expected one of: arm, initial, control, simulation, trajectory, shaper, metrics, optimize)
armm:
  links: [{length: 0.5, mass_per_length: 0.42, flexural_rigidity: 3.78, modes: 2}]
