name: bsplines
title: "Study 5: B-spline paths BS1 and BS2, rigid against flexible, then shaped feed-forward plus PD"
text: >
  Two cubic B-splines of five control points each (paper section 3.4) under high gains,
  Kp = diag(5000, 5000), Kd = diag(100, 100): the rigid arm and the flexible arm with PD alone,
  then the flexible arm with a ZVDD-shaped command and the rigid arm's inverse dynamics of that
  shaped command as feed-forward torque.
runs:
  - {name: bs1_rigid, label: "BS1, rigid, PD", scenario: ../bspline1.yaml,
     set: {"arm.links[0].modes": 0, "arm.links[1].modes": 0}}
  - {name: bs1_flexible, label: "BS1, flexible, PD", scenario: ../bspline1.yaml}
  - {name: bs1_flexible_shaped_ff, label: "BS1, flexible, shaped FF + PD", scenario: ../bspline1.yaml,
     set: {shaper.type: zvdd, control.feedforward: rigid_inverse_dynamics}}
  - {name: bs2_rigid, label: "BS2, rigid, PD", scenario: ../bspline2.yaml,
     set: {"arm.links[0].modes": 0, "arm.links[1].modes": 0}}
  - {name: bs2_flexible, label: "BS2, flexible, PD", scenario: ../bspline2.yaml}
  - {name: bs2_flexible_shaped_ff, label: "BS2, flexible, shaped FF + PD", scenario: ../bspline2.yaml,
     set: {shaper.type: zvdd, control.feedforward: rigid_inverse_dynamics}}
columns: [max_abs_tip_deflection_1, max_abs_tip_deflection_2, max_error_time_aligned_1, max_error_to_path_1, residual_max_tip_distance, shaper_delay]
