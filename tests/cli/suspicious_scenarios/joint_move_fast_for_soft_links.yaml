# warns: arm.geometric_stiffening: link 2 turns at up to
# A quick joint move of a long, soft arm: the outer link turns at a fair fraction of its first
# frequency.
arm:
  links:
    - {length: 2.0, mass_per_length: 1.0, flexural_rigidity: 50.0, modes: 2, hub_inertia: 0.1}
    - {length: 2.0, mass_per_length: 1.0, flexural_rigidity: 20.0, modes: 2, hub_inertia: 0.1}
control: {kp: [5000, 5000], kd: [200, 200]}
trajectory:
  start_theta: [0, 0]
  segments:
    - {type: joint, to: [1.5, 1.5], duration: 1.0}
simulation: {duration: 0.1, output_step: 0.005}
