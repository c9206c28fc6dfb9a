name: sampling
title: "Study 7: a digital controller sampled at 1 kHz and 200 Hz against the continuous one"
text: >
  Beyond the paper: study 2's ZVDD-shaped flexible arm with the PD controller sampled with a
  zero-order hold, as a real digital controller runs it. A sampled derivative gain is stable only
  while T |λ| < 2 for the fastest closed-loop decay λ of the continuous loop (`flexarm modes`
  lists it among real_eigenvalues). With hubs of no inertia λ is near −1e5 1/s; these runs give
  each joint a geared motor's inertia, J = 0.03 kg m² (a 1.2e-5 kg m² rotor through a 50:1
  gearbox), which brings it to about −6900 1/s with Kd = 10 (the fast decay of joint 2's relative
  angle against link 1's tip slope, which the hub inertias barely touch). Sampled at 1 kHz
  (T |λ| = 6.9) or 200 Hz (35) that loop diverges within milliseconds, as the first runs show.
  With Kd = 1 N m s/rad (λ about −690 1/s) the 1 kHz controller is stable and tracks as the
  continuous one does, while 200 Hz (T |λ| = 3.5) still diverges.
runs:
  - {name: continuous, label: "continuous, Kd = 10", scenario: ../semicircle_zvdd.yaml,
     set: {"arm.links[0].hub_inertia": 0.03, "arm.links[1].hub_inertia": 0.03}}
  - {name: sampled_1khz, label: "1 kHz, Kd = 10", scenario: ../semicircle_zvdd.yaml, expect: divergence,
     set: {control.sample_rate: 1000, "arm.links[0].hub_inertia": 0.03,
           "arm.links[1].hub_inertia": 0.03}}
  - {name: sampled_200hz, label: "200 Hz, Kd = 10", scenario: ../semicircle_zvdd.yaml, expect: divergence,
     set: {control.sample_rate: 200, "arm.links[0].hub_inertia": 0.03,
           "arm.links[1].hub_inertia": 0.03}}
  - {name: continuous_kd1, label: "continuous, Kd = 1", scenario: ../semicircle_zvdd.yaml,
     set: {control.kd: [1, 1], "arm.links[0].hub_inertia": 0.03, "arm.links[1].hub_inertia": 0.03}}
  - {name: sampled_1khz_kd1, label: "1 kHz, Kd = 1", scenario: ../semicircle_zvdd.yaml,
     set: {control.sample_rate: 1000, control.kd: [1, 1], "arm.links[0].hub_inertia": 0.03,
           "arm.links[1].hub_inertia": 0.03}}
  - {name: sampled_200hz_kd1, label: "200 Hz, Kd = 1", scenario: ../semicircle_zvdd.yaml,
     expect: divergence,
     set: {control.sample_rate: 200, control.kd: [1, 1], "arm.links[0].hub_inertia": 0.03,
           "arm.links[1].hub_inertia": 0.03}}
columns: [complete, time_reached, max_abs_tip_deflection_1, max_abs_tip_deflection_2, max_error_to_path_1, max_error_to_path_2, residual_max_tip_distance,
          residual_max_abs_tip_deflection_1]
