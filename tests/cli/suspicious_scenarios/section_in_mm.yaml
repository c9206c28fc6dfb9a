# warns: arm.links[0].section.thickness: 3 m is more than the link's 0.8 m length; if mm were meant, give 0.003
# A 3 mm strip typed in mm: a 259 kg beam, whose stiff loop is then blamed on it, not on the gains.
arm:
  links:
    - {length: 0.8, density: 2700, youngs_modulus: 70.0e9, section: {width: 0.04, thickness: 3}, modes: 2, hub_inertia: 0.02}
control: {kp: [20], kd: [2]}
simulation: {duration: 0.1, output_step: 0.01}
