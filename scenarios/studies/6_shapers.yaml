name: shapers
title: "Study 6: every shaper on study 2, and its robustness to the payload"
text: >
  Beyond the paper: each shaper of `flexarm shaper` on study 2's flexible arm, its frequency
  following the first closed-loop mode along the path. Then the same shapers tuned for the arm
  without payload (shaper.design_payload = 0) while the arm carries 100 g: how much of the
  benefit survives a mistuned frequency. The unshaped 100 g run is the baseline.
runs:
  - {name: unshaped, label: unshaped, scenario: ../semicircle_flexible.yaml}
  - {name: zv, label: "ZV", scenario: ../semicircle_flexible.yaml, set: {shaper.type: zv}}
  - {name: zvd, label: "ZVD", scenario: ../semicircle_flexible.yaml, set: {shaper.type: zvd}}
  - {name: zvdd, label: "ZVDD", scenario: ../semicircle_flexible.yaml, set: {shaper.type: zvdd}}
  - {name: zvddd, label: "ZVDDD", scenario: ../semicircle_flexible.yaml, set: {shaper.type: zvddd}}
  - {name: mzv, label: "MZV", scenario: ../semicircle_flexible.yaml, set: {shaper.type: mzv}}
  - {name: ei, label: "EI", scenario: ../semicircle_flexible.yaml, set: {shaper.type: ei}}
  - {name: ei2, label: "two-hump EI", scenario: ../semicircle_flexible.yaml, set: {shaper.type: ei2}}
  - {name: ei3, label: "three-hump EI", scenario: ../semicircle_flexible.yaml, set: {shaper.type: ei3}}
  - {name: si, label: "SI (0.8–1.2)", scenario: ../semicircle_flexible.yaml, set: {shaper.type: si}}
  - {name: unshaped_100g, label: "unshaped, 100 g", scenario: ../semicircle_flexible.yaml, set: {arm.payload.mass: 0.1}}
  - {name: zv_tuned0g_100g, label: "ZV, tuned for 0 g, 100 g", scenario: ../semicircle_flexible.yaml,
     set: {shaper.type: zv, shaper.design_payload: 0.0, arm.payload.mass: 0.1}}
  - {name: zvd_tuned0g_100g, label: "ZVD, tuned for 0 g, 100 g", scenario: ../semicircle_flexible.yaml,
     set: {shaper.type: zvd, shaper.design_payload: 0.0, arm.payload.mass: 0.1}}
  - {name: zvdd_tuned0g_100g, label: "ZVDD, tuned for 0 g, 100 g", scenario: ../semicircle_flexible.yaml,
     set: {shaper.type: zvdd, shaper.design_payload: 0.0, arm.payload.mass: 0.1}}
  - {name: zvddd_tuned0g_100g, label: "ZVDDD, tuned for 0 g, 100 g", scenario: ../semicircle_flexible.yaml,
     set: {shaper.type: zvddd, shaper.design_payload: 0.0, arm.payload.mass: 0.1}}
  - {name: mzv_tuned0g_100g, label: "MZV, tuned for 0 g, 100 g", scenario: ../semicircle_flexible.yaml,
     set: {shaper.type: mzv, shaper.design_payload: 0.0, arm.payload.mass: 0.1}}
  - {name: ei_tuned0g_100g, label: "EI, tuned for 0 g, 100 g", scenario: ../semicircle_flexible.yaml,
     set: {shaper.type: ei, shaper.design_payload: 0.0, arm.payload.mass: 0.1}}
  - {name: ei2_tuned0g_100g, label: "two-hump EI, tuned for 0 g, 100 g", scenario: ../semicircle_flexible.yaml,
     set: {shaper.type: ei2, shaper.design_payload: 0.0, arm.payload.mass: 0.1}}
  - {name: ei3_tuned0g_100g, label: "three-hump EI, tuned for 0 g, 100 g", scenario: ../semicircle_flexible.yaml,
     set: {shaper.type: ei3, shaper.design_payload: 0.0, arm.payload.mass: 0.1}}
  - {name: si_tuned0g_100g, label: "SI (0.8–1.2), tuned for 0 g, 100 g", scenario: ../semicircle_flexible.yaml,
     set: {shaper.type: si, shaper.design_payload: 0.0, arm.payload.mass: 0.1}}
columns: [max_abs_tip_deflection_1, max_abs_tip_deflection_2, max_error_to_path_1, max_error_to_path_2, residual_max_tip_distance, residual_max_abs_tip_deflection_1, shaper_delay]
