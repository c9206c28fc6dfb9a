name: path_shaping
title: "Study 11: shaping the path's timing instead of the hub angles"
text: >
  Beyond the paper, and beyond the anchors' shapers: shaper.space: path convolves each segment's
  timing law s(t) with the ZVDD shaper (its frequency following the first closed-loop mode as in
  study 2) and runs the segments in turn, so the command's tip never leaves the geometric path
  (its own distance from the path is zero); the hub angles are the rigid inverse kinematics of
  that. Against the joint-space ZVDD, which cuts inside curves, on the semicircle and both
  B-splines. The map from s to the hub angles is nonlinear (θ̈ = J⁻¹(t s̈ + κ ṡ² n) − …), so the
  shaper's cancellation, exact for a linear system driven by the shaped input, holds only where
  the path is nearly straight and slow: the centripetal term κ ṡ² is not a convolution of the
  unshaped one. The B-spline runs use their scenarios' PD (Kp = 5000, Kd = 100) without
  feed-forward.
runs:
  - {name: semicircle_unshaped, label: "semicircle, unshaped", scenario: ../semicircle_flexible.yaml}
  - {name: semicircle_joint, label: "semicircle, joint-space ZVDD", scenario: ../semicircle_zvdd.yaml}
  - {name: semicircle_joint_sequential, label: "semicircle, joint-space ZVDD, sequential",
     scenario: ../semicircle_zvdd.yaml, set: {shaper.scheme: sequential}}
  - {name: semicircle_path, label: "semicircle, path-space ZVDD", scenario: ../semicircle_zvdd.yaml,
     set: {shaper.space: path}}
  - {name: bs1_unshaped, label: "BS1, unshaped", scenario: ../bspline1.yaml}
  - {name: bs1_joint, label: "BS1, joint-space ZVDD", scenario: ../bspline1.yaml,
     set: {shaper.type: zvdd}}
  - {name: bs1_path, label: "BS1, path-space ZVDD", scenario: ../bspline1.yaml,
     set: {shaper.type: zvdd, shaper.space: path}}
  - {name: bs2_unshaped, label: "BS2, unshaped", scenario: ../bspline2.yaml}
  - {name: bs2_joint, label: "BS2, joint-space ZVDD", scenario: ../bspline2.yaml,
     set: {shaper.type: zvdd}}
  - {name: bs2_path, label: "BS2, path-space ZVDD", scenario: ../bspline2.yaml,
     set: {shaper.type: zvdd, shaper.space: path}}
columns: [max_abs_tip_deflection_1, max_abs_tip_deflection_2, max_error_to_path_1, max_error_to_command_1, command_max_deviation_from_path_1,
          residual_max_tip_distance, residual_tip_distance_at_rest, residual_max_abs_tip_deflection_1, added_motion_time]
