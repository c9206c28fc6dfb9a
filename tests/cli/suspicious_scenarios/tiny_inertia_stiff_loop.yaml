# warns: control.kp: the closed loop has a mode at
# A light rigid link on a tiny hub under the paper's gains: a loop of some 3.5 kHz that rows every
# millisecond cannot show.
arm:
  links:
    - {length: 0.1, mass_per_length: 0.001, modes: 0, hub_inertia: 1.0e-7}
control: {kp: [200], kd: [0.001]}
initial: {theta: [0.1]}
simulation: {duration: 0.01, output_step: 0.001}
