name: free_fall
title: "Study 1: validation, free fall of two flexible links under gravity"
text: >
  Two 1 m links with EI = 1000 N m² and 1 kg/m, two modes each, released at rest from
  θ = (−90°, 5°) under gravity, without control (paper section 3.1). The arm swings as a double
  pendulum; the links bend slightly under the swinging loads.
runs:
  - {name: free_fall, label: free fall, scenario: ../free_fall_validation.yaml}
columns: [max_abs_tip_deflection_1, max_abs_tip_deflection_2, final_theta_1, final_theta_2]
