name: semicircle
title: "Study 2: semicircle and line, rigid against flexible, unshaped against ZVDD-shaped"
text: >
  The tip follows the semicircle of radius 0.15 m centred 0.75 m from the base in 2 s, then the
  line back in 1 s, bang-bang on each, under PD with Kp = diag(200, 200), Kd = diag(10, 10)
  (paper section 3.2). The shaped command uses ZVDD at the first closed-loop mode, which follows
  the configuration along the path. Errors are per segment: the distance from the tip to the path
  first; then to the command the arm was given (the rigid tip at the commanded, shaped, hub
  angles); then time-aligned (|p(t) − p_ref(t)|, which counts the shaper's delay). The residual is
  measured once each command has come to rest; the added motion time is how much later the
  shaped command comes to rest (the paper's "time delay").
runs:
  - {name: rigid, label: rigid arm, scenario: ../semicircle_rigid.yaml}
  - {name: flexible, label: "flexible, unshaped", scenario: ../semicircle_flexible.yaml}
  - {name: flexible_zvdd, label: "flexible, ZVDD-shaped", scenario: ../semicircle_zvdd.yaml}
columns: [max_abs_tip_deflection_1, max_abs_tip_deflection_2, max_error_to_path_1, max_error_to_path_2, max_error_to_command_1, max_error_to_command_2,
          max_error_time_aligned_1, max_error_time_aligned_2, residual_max_tip_distance, residual_max_abs_tip_deflection_1, added_motion_time]
