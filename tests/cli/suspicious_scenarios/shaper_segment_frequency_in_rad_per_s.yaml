# warns: shaper.frequency[1] (segment 2): 11.4 Hz is 6.253 times above the closed-loop mode it shapes (link mode 1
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
shaper: {type: zvdd, frequency: [1.8, 11.4], damping: 0.02}
simulation: {duration: 0.2, output_step: 0.005}
