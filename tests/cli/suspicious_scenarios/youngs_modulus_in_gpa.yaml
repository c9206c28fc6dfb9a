# warns: arm.links[0].youngs_modulus: 70 Pa is outside the moduli of structural materials (about 0.1 to 1200 GPa); if GPa were meant, give 7e+10
# An aluminium link with its modulus in GPa.
arm:
  links:
    - {length: 0.8, density: 2700, youngs_modulus: 70, section: {width: 0.04, thickness: 0.003}, modes: 2, hub_inertia: 0.02}
control: {kp: [20], kd: [2]}
simulation: {duration: 0.1, output_step: 0.01}
