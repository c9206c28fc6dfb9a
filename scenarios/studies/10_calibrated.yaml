name: calibrated
title: "Study 10: arms that really vibrate at the paper's frequencies"
text: >
  If the paper's arm had its Table 1 frequencies, how much would it deflect? Two arms stiff
  enough: the paper's strip with its Young's modulus multiplied by 4.3738 (918.50 GPa, mass
  unchanged), found by bisection so that the first closed-loop mode at P1 is 3.6139 Hz under the
  paper's PD (tests/studies check it to 1e-4 Hz); and a real 4 mm strip of the same steel, twice
  the thickness (EI × 8, mass × 2, every clamped-free frequency × 2; 3.15 Hz at P1 under this
  PD). Both deflect far less than the paper's 6.334 mm at 0 g: the paper's deflections belong to
  an arm as soft as its stated one, whose first mode is near 1.8 Hz.
runs:
  - {name: stated, label: "the stated arm (2 mm, 210 GPa), unshaped", scenario: ../semicircle_flexible.yaml}
  - {name: calibrated, label: "E × 4.3738, unshaped", scenario: ../semicircle_flexible.yaml,
     set: {"arm.links[0].youngs_modulus": 918.50e9, "arm.links[1].youngs_modulus": 918.50e9}}
  - {name: calibrated_zvdd, label: "E × 4.3738, ZVDD", scenario: ../semicircle_zvdd.yaml,
     set: {"arm.links[0].youngs_modulus": 918.50e9, "arm.links[1].youngs_modulus": 918.50e9}}
  - {name: calibrated_100g, label: "E × 4.3738, 100 g, unshaped", scenario: ../semicircle_flexible.yaml,
     set: {"arm.links[0].youngs_modulus": 918.50e9, "arm.links[1].youngs_modulus": 918.50e9,
           arm.payload.mass: 0.1}}
  - {name: strip_4mm, label: "a 4 mm strip, unshaped", scenario: ../semicircle_flexible.yaml,
     set: {"arm.links[0].section.thickness": 0.004, "arm.links[1].section.thickness": 0.004}}
  - {name: strip_4mm_zvdd, label: "a 4 mm strip, ZVDD", scenario: ../semicircle_zvdd.yaml,
     set: {"arm.links[0].section.thickness": 0.004, "arm.links[1].section.thickness": 0.004}}
columns: [shaper_frequency, max_abs_tip_deflection_1, max_abs_tip_deflection_2, max_error_to_path_1, max_error_to_path_2, residual_max_tip_distance]
