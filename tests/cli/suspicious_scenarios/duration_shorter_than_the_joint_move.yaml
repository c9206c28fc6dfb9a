# warns: simulation.duration: the run ends at 0.5 s, before the command comes to rest at 1 s
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
control: {kp: [200, 200], kd: [10, 10]}
trajectory:
  start_theta: [0, 0]
  segments:
    - {type: joint, to: [0.3, -0.2], duration: 1.0}
simulation: {duration: 0.5, output_step: 0.005}
