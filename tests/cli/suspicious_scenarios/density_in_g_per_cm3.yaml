# warns: arm.links[0].density: 2.7 kg/m^3 is outside the densities of solid materials (about 100 to 23000 kg/m^3); if g/cm^3 were meant, give 2700
# An aluminium link with its density in g/cm^3.
arm:
  links:
    - {length: 0.8, density: 2.7, youngs_modulus: 70.0e9, section: {width: 0.04, thickness: 0.003}, modes: 2, hub_inertia: 0.02}
control: {kp: [20], kd: [2]}
simulation: {duration: 0.1, output_step: 0.01}
