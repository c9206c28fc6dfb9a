# warns: arm.links[0]: link 1's tip deflects up to
# A quick move of a long soft strip: the tip bends by most of the length, far outside the small-deflection beam.
arm:
  links:
    - {length: 1.0, mass_per_length: 0.5, flexural_rigidity: 2.0, modes: 3, hub_inertia: 0.05}
control: {kp: [50], kd: [5]}
trajectory:
  start_theta: [0]
  segments:
    - {type: joint, to: [1.0], duration: 0.5}
simulation: {duration: 1.0, output_step: 0.002}
