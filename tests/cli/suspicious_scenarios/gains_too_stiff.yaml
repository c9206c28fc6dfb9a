# warns: control.kp: the closed loop has a mode at
# The issue's example of a loop too stiff: rigid links under gains of 1e12.
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, modes: 0, hub_inertia: 0.01}
    - {length: 0.5, mass_per_length: 0.4239, modes: 0, hub_inertia: 0.01}
control: {kp: [1.0e12, 1.0e12], kd: [10, 10]}
simulation: {duration: 0.01, output_step: 0.001}
