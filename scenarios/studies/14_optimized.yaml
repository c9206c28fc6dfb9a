name: optimized
title: "Study 14: the shortest motion that leaves the arm still, beside the shapers"
text: >
  Beyond the paper: flexarm optimize (docs/shaping.md, "Optimised timing") keeps each segment's
  path and searches its timing, a spline law per segment, for the shortest motion whose residual
  vibration stays within a bound on five arms (the nominal one and four whose first closed-loop
  mode is 10 % and 5 % lower and higher, each receiving the command designed on the nominal arm),
  with every joint's torque within 0.5 N m. On the paper's semicircle and line the residual bound
  is what path-space ZVDD leaves on the nominal arm (max_residual: baseline), with 0 and 100 g;
  on a 90° move of the first joint (the elbow at −60°), 1 mm. Beside it the scenario's own command
  unshaped, shaped by ZVDD in joint and in path space, and by EI, all on the same arms and watched
  over the same window once they rest (2 s).
kind: optimize
cases:
  - {name: task_0g, label: "semicircle and line, 0 g", scenario: ../semicircle_flexible.yaml,
     set: {optimize.max_residual: baseline, optimize.max_torque: 0.5}}
  - {name: task_100g, label: "semicircle and line, 100 g", scenario: ../semicircle_flexible.yaml,
     set: {arm.payload.mass: 0.1, optimize.max_residual: baseline, optimize.max_torque: 0.5}}
  - {name: joint_90, label: "90° joint move", scenario: ../joint_move_90.yaml,
     set: {optimize.max_residual: 1.0e-3, optimize.max_torque: 0.5}}
