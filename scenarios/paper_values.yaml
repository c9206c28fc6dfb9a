# The paper's own numbers (Command shaped trajectory tracking control for a two-link flexible
# manipulator; ../shared/paper/paper-results.md), set beside flexarm's in the report's tables by
# `flexarm reproduce`. They are evidence to compare with and explain, never targets: nothing in a
# model, a scenario or a default reads this file.
#
# runs: "study/run" -> {a figure of that study's table, by its results.csv name: the paper's value as
# printed, in the report's display units (mm for lengths, s for times)}; a text value is a figure
# the paper gives only in words.
# frequencies: Table 1, the first natural frequency at the frequency study's points, per payload.

frequencies:
  shaper_damping_ratio: 0.025     # "Damping ratio used for the shaper"
  points: [P1, P2, P3, P4]
  rows:
    - {payload_g: 0, hz: [3.6139, 3.6983, 5.3319, 4.3257], change_percent: [2.33, 47.49, 19.69]}
    - {payload_g: 25, hz: [3.5812, 3.6604, 5.2140, 4.2647], change_percent: [2.21, 45.59, 19.08]}
    - {payload_g: 100, hz: [3.5394, 3.6128, 5.0696, 4.1886], change_percent: [2.07, 43.23, 18.34]}

# "The time delay for tracking the trajectory is 0.6966 sec" (the shaped semicircle and line).
time_delay_s: 0.6966

runs:
  # Semicircle and line under PD Kp = 200, Kd = 10: peak tip deflections [mm] and the maximum
  # tracking error "between desired and obtained trajectory" [mm], curved / linear part.
  semicircle/flexible:
    {max_abs_tip_deflection_1: 6.334, max_abs_tip_deflection_2: 1.135, max_error_to_path_1: 6.887, max_error_to_path_2: 8.242}
  semicircle/flexible_zvdd:
    {max_abs_tip_deflection_1: 4.468, max_abs_tip_deflection_2: 0.8729, max_error_to_path_1: 5.214, max_error_to_path_2: 3.041,
     added_motion_time: 0.6966}
  payloads/flexible_0g:
    {max_abs_tip_deflection_1: 6.334, max_abs_tip_deflection_2: 1.135, max_error_to_path_1: 6.887, max_error_to_path_2: 8.242}
  payloads/flexible_zvdd_0g:
    {max_abs_tip_deflection_1: 4.468, max_abs_tip_deflection_2: 0.8729, max_error_to_path_1: 5.214, max_error_to_path_2: 3.041,
     added_motion_time: 0.6966}
  payloads/flexible_25g: {max_abs_tip_deflection_1: 6.443, max_abs_tip_deflection_2: 2.193}
  payloads/flexible_zvdd_25g: {max_abs_tip_deflection_1: 5.011, max_abs_tip_deflection_2: 0.8729}
  payloads/flexible_100g:
    {max_abs_tip_deflection_1: 9.849, max_abs_tip_deflection_2: 5.51, max_error_to_path_1: 12, max_error_to_path_2: 7.099}
  payloads/flexible_zvdd_100g:
    {max_abs_tip_deflection_1: 7.37, max_abs_tip_deflection_2: 2.802, max_error_to_path_1: 7.41, max_error_to_path_2: 3.188}
  paper_shaper/unshaped:
    {max_abs_tip_deflection_1: 6.334, max_abs_tip_deflection_2: 1.135, max_error_to_path_1: 6.887, max_error_to_path_2: 8.242}
  paper_shaper/papers_zvdd:
    {max_abs_tip_deflection_1: 4.468, max_abs_tip_deflection_2: 0.8729, max_error_to_path_1: 5.214, max_error_to_path_2: 3.041,
     added_motion_time: 0.6966}
  # B-splines under Kp = 5000, Kd = 100: the tracking error, in words.
  bsplines/bs1_flexible: {max_error_to_path_1: "70–80, more than 100 at places"}
  bsplines/bs1_flexible_shaped_ff: {max_error_to_path_1: "at most 16, a few mm over most of the path"}
  bsplines/bs2_flexible: {max_error_to_path_1: "50–70"}
  bsplines/bs2_flexible_shaped_ff: {max_error_to_path_1: "at most about 20"}
