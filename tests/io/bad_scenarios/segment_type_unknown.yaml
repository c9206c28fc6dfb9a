# expect: trajectory.segments[0].type: expected line, arc, bspline, joint or spin_up, got 'spiral'
arm: {links: [{length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}, {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}]}
trajectory:
  start: [0.9, 0.0]
  segments: [{type: spiral, to: [0.8, 0.1], duration: 1}]
