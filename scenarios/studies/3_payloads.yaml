name: payloads
title: "Study 3: payloads of 0, 25 and 100 g, shaped and unshaped"
text: >
  Study 2's flexible arm with a point payload at the tip (paper section 3.3). The ZVDD shaper
  follows the first closed-loop mode of the arm with that payload.
runs:
  - {name: flexible_0g, label: "0 g, unshaped", scenario: ../semicircle_flexible.yaml}
  - {name: flexible_zvdd_0g, label: "0 g, ZVDD", scenario: ../semicircle_zvdd.yaml}
  - {name: flexible_25g, label: "25 g, unshaped", scenario: ../semicircle_flexible.yaml,
     set: {arm.payload.mass: 0.025}}
  - {name: flexible_zvdd_25g, label: "25 g, ZVDD", scenario: ../semicircle_zvdd.yaml,
     set: {arm.payload.mass: 0.025}}
  - {name: flexible_100g, label: "100 g, unshaped", scenario: ../semicircle_flexible.yaml,
     set: {arm.payload.mass: 0.1}}
  - {name: flexible_zvdd_100g, label: "100 g, ZVDD", scenario: ../semicircle_zvdd.yaml,
     set: {arm.payload.mass: 0.1}}
columns: [max_abs_tip_deflection_1, max_abs_tip_deflection_2, max_error_to_path_1, max_error_to_path_2, residual_max_tip_distance,
          residual_max_abs_tip_deflection_1, shaper_delay, added_motion_time, shaper_frequency]
