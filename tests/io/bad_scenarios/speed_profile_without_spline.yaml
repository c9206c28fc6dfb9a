# expect: trajectory.segments[0].speed_profile: only a spline timing law takes one (timing: spline)
arm:
  links:
    - {length: 0.5, mass_per_length: 0.4, flexural_rigidity: 3.8, modes: 2}
control: {kp: [50], kd: [2]}
trajectory:
  start_theta: [0.0]
  segments:
    - {type: joint, to: [1.0], duration: 1.0, timing: quintic, speed_profile: [1.0]}
