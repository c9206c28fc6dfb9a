# warns: initial.theta: 25.84 rad (the hub angle of link 1) is 4.113 turns; if degrees were meant, use theta_deg
# The issue's example: degrees under the radian key.
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
initial: {theta: [25.84, -51.68]}
control: {kp: [200, 200], kd: [10, 10]}
simulation: {duration: 0.2, output_step: 0.005}
