name: controllers
title: "Study 8: PD, PD with tip-deflection-rate feedback and LQR on the paper's task"
text: >
  Beyond the paper: study 2's task under three feedback laws, each unshaped and with the ZVDD
  shaper at the law's own first closed-loop mode, with no payload and with 100 g. PD is the
  paper's (Kp = 200 N m/rad, Kd = 10 N m s/rad). PD + deflection adds −Kv u̇_i(L) at each joint
  with Kv = 8 N m s/m, which raises the first mode's damping at the start of the path from 1.9 %
  to 10.6 % (flexarm modes; Kv = 20 destabilises it). LQR uses one gain for the whole path,
  designed for the arm (with its payload) at rest at the start of the path, with Bryson's weights of scenarios/semicircle_lqr.yaml: 1 mrad on each hub
  angle, 1 mm on each tip deflection, 0.3 rad/s on each hub rate, 1 N m on each torque. The
  design rules are stated before the runs and none is tuned to this table.
runs:
  - {name: pd, label: "PD", scenario: ../semicircle_flexible.yaml}
  - {name: pd_zvdd, label: "PD, ZVDD", scenario: ../semicircle_zvdd.yaml}
  - {name: pd_deflection, label: "PD + deflection", scenario: ../semicircle_flexible.yaml,
     set: {control.type: pd_deflection, control.deflection_rate_gain: [8, 8]}}
  - {name: pd_deflection_zvdd, label: "PD + deflection, ZVDD", scenario: ../semicircle_zvdd.yaml,
     set: {control.type: pd_deflection, control.deflection_rate_gain: [8, 8]}}
  - {name: lqr, label: "LQR", scenario: ../semicircle_lqr.yaml}
  - {name: lqr_zvdd, label: "LQR, ZVDD", scenario: ../semicircle_lqr.yaml, set: {shaper.type: zvdd}}
  - {name: pd_100g, label: "PD, 100 g", scenario: ../semicircle_flexible.yaml,
     set: {arm.payload.mass: 0.1}}
  - {name: pd_zvdd_100g, label: "PD, ZVDD, 100 g", scenario: ../semicircle_zvdd.yaml,
     set: {arm.payload.mass: 0.1}}
  - {name: pd_deflection_100g, label: "PD + deflection, 100 g", scenario: ../semicircle_flexible.yaml,
     set: {control.type: pd_deflection, control.deflection_rate_gain: [8, 8], arm.payload.mass: 0.1}}
  - {name: pd_deflection_zvdd_100g, label: "PD + deflection, ZVDD, 100 g",
     scenario: ../semicircle_zvdd.yaml,
     set: {control.type: pd_deflection, control.deflection_rate_gain: [8, 8], arm.payload.mass: 0.1}}
  - {name: lqr_100g, label: "LQR, 100 g", scenario: ../semicircle_lqr.yaml,
     set: {arm.payload.mass: 0.1}}
  - {name: lqr_zvdd_100g, label: "LQR, ZVDD, 100 g", scenario: ../semicircle_lqr.yaml,
     set: {shaper.type: zvdd, arm.payload.mass: 0.1}}
columns: [max_abs_tip_deflection_1, max_abs_tip_deflection_2, max_error_to_path_1, max_error_to_path_2, residual_max_tip_distance, residual_max_abs_tip_deflection_1,
          max_abs_torque_1, max_abs_torque_2, shaper_delay]
