# warns: arm.links[0]: link 1's tip turns up to 0.166 rad from its chord: beyond 0.15 rad the small-slope beam
# A payload that is all rotary inertia at the tip of a strip moved quickly: the tip turns against it
# by more than the small-slope beam allows, while its deflection stays within 10 % of the length.
arm:
  payload: {mass: 0.0, inertia: 0.45}
  links:
    - {length: 1.0, mass_per_length: 0.5, flexural_rigidity: 50.0, modes: 3, hub_inertia: 0.45}
control: {kp: [50], kd: [5]}
trajectory:
  start_theta: [0]
  segments:
    - {type: joint, to: [0.5], duration: 0.4}
simulation: {duration: 1.0, output_step: 0.002}
