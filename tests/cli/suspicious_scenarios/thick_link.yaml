# warns: arm.links[0].section.thickness: 0.12 m is more than a tenth of the 0.8 m length: the link is not slender
# A bar, not a beam: 12 cm thick on 0.8 m.
arm:
  links:
    - {length: 0.8, density: 2700, youngs_modulus: 70.0e9, section: {width: 0.04, thickness: 0.12}, modes: 2, hub_inertia: 0.02}
control: {kp: [20], kd: [2]}
simulation: {duration: 0.1, output_step: 0.01}
