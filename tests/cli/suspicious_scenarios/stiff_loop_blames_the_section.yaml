# warns: lower them or shorten the output step; but arm.links[0].section.thickness is outside what real arms have (warned above), the likelier cause
# The same slip: the finding about the stiff loop names the section, not the gains, as the likelier cause.
arm:
  links:
    - {length: 0.8, density: 2700, youngs_modulus: 70.0e9, section: {width: 0.04, thickness: 3}, modes: 2, hub_inertia: 0.02}
control: {kp: [20], kd: [2]}
simulation: {duration: 0.1, output_step: 0.01}
