# warns: shaper.frequency: 0.29 Hz is 6.286 times below the closed-loop mode it shapes (link mode 1, 1.823 Hz at the start); 2 pi times it is the mode's 1.823 Hz
# Hz divided by 2 pi once too often.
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
shaper: {type: zv, frequency: 0.29, damping: 0.0}
simulation: {duration: 0.2, output_step: 0.005}
