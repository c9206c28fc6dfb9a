# warns: shaper.frequency: 11.45 Hz is 6.281 times above the closed-loop mode it shapes (link mode 1, 1.823 Hz at the start); 11.45 rad/s is 1.822 Hz: if rad/s were meant, give 1.822
# The issue's example: the shaper frequency in rad/s.
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
    - {length: 0.5, mass_per_length: 0.4239, flexural_rigidity: 3.78, modes: 2}
control: {kp: [200, 200], kd: [10, 10]}
trajectory:
  start: [0.9, 0.0]
  elbow: up
  segments:
    - {type: arc, center: [0.75, 0.0], sweep_deg: 180, duration: 2.0, timing: bang_bang}
    - {type: line, to: [0.9, 0.0], duration: 1.0, timing: bang_bang}
shaper: {type: zvdd, frequency: 11.45, damping: 0.02}
simulation: {duration: 0.2, output_step: 0.005}
