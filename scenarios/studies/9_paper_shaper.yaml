name: paper_shaper
title: "Study 9: the paper's shaper on flexarm's arm, beside flexarm's tuned shaper"
text: >
  The paper's procedure, as its numbers reveal it: ZVDD designed for its own Table 1 frequencies,
  3.6139 Hz (P1) for the arc and 5.3319 Hz (P3) for the line, damping 0.025, each segment shaped
  on its own and the line started when the shaped arc has ended (shaper.scheme: sequential). Its
  added motion time is the paper's "time delay", 0.6966 s, the sum of the two shapers' lengths.
  Beside it, flexarm's tuned ZVDD (the first closed-loop mode of flexarm's arm, 1.8–2.5 Hz along
  the path, and its damping), overlapped as in study 2 and sequential as the paper did. The
  paper's shorter shaper, designed for frequencies about twice the arm's, moves the command less
  far from the path (so the tip's distance to the path falls, as the paper reports) but leaves far
  more residual vibration than the tuned one.
runs:
  - {name: unshaped, label: unshaped, scenario: ../semicircle_flexible.yaml}
  - {name: papers_zvdd, label: "the paper's ZVDD (3.6139 / 5.3319 Hz, ζ 0.025, sequential)",
     scenario: ../semicircle_flexible.yaml,
     set: {shaper.type: zvdd, shaper.frequency: [3.6139, 5.3319], shaper.damping: 0.025,
           shaper.scheme: sequential}}
  - {name: tuned_zvdd, label: "flexarm's tuned ZVDD, overlapped", scenario: ../semicircle_zvdd.yaml}
  - {name: tuned_zvdd_sequential, label: "flexarm's tuned ZVDD, sequential",
     scenario: ../semicircle_zvdd.yaml, set: {shaper.scheme: sequential}}
  - {name: papers_zvdd_100g, label: "the paper's ZVDD for 100 g (3.5394 / 5.0696 Hz), 100 g",
     scenario: ../semicircle_flexible.yaml,
     set: {arm.payload.mass: 0.1, shaper.type: zvdd, shaper.frequency: [3.5394, 5.0696],
           shaper.damping: 0.025, shaper.scheme: sequential}}
  - {name: tuned_zvdd_100g, label: "flexarm's tuned ZVDD, 100 g", scenario: ../semicircle_zvdd.yaml,
     set: {arm.payload.mass: 0.1}}
columns: [max_abs_tip_deflection_1, max_abs_tip_deflection_2, max_error_to_path_1, max_error_to_path_2, max_error_to_command_1,
          command_max_deviation_from_path_1, residual_max_tip_distance, residual_max_abs_tip_deflection_1, added_motion_time]
