# warns: shaper.frequency: auto shapes link mode 1 (7.53 Hz at the start, 54.5 % of its energy in the links' bending), a mode that is nearly as much the joints' as the links'
# The aluminium link under Kp = 25: its servo and link modes share the bending almost evenly.
arm:
  payload: {mass: 0.2, inertia: 1.0e-4}
  links:
    - length: 0.8
      density: 2700
      youngs_modulus: 70.0e9
      section: {width: 0.04, thickness: 0.003}
      modes: 3
      hub_inertia: 0.02
control: {kp: [25], kd: [0.5]}
trajectory:
  start_theta: [0]
  segments:
    - {type: joint, to_deg: [90], duration: 1.5, timing: quintic}
shaper: {type: zvdd}
simulation: {output_step: 0.002}
