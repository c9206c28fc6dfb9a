name: beyond
title: "Study 12: beyond the paper's assumptions (fast rotation, heavy tips, a motor at the elbow)"
text: >
  The paper's model holds for its slow, light arm. Three classical cases test where it stops and
  what the options geometric_stiffening, tip_mass and mode_shapes: clamped_mass add (docs/model.md).
  The runs: the spin-up of Kane, Ryan and Banerjee (1987), a 10 m beam (first frequency 3.8 rad/s)
  whose hub rate rises to Omega_s in 15 s, with and without geometric stiffening (without it the
  beam is not held once Omega_s passes its first frequency, and the run diverges); and the paper's
  own tracking task with the stiffening on and off (its links turn at under 1 rad/s against a first
  frequency of 42 rad/s: the foreshortening changes its peak deflections and errors by under 1 %). The tables: the rotating beam's first in-plane frequencies
  against the rate, against the classical centrifugally stiffened values (the flapwise values of
  Wright et al. 1982 less the rate squared); and the De Luca–Siciliano arm (IEEE SMC 1991) held
  straight, with clamped-free and clamped-mass modes, 1 to 6 per link, against its exact
  frequencies (a transfer matrix, tests/modal/beyond_paper_test.cpp), and its links' own loaded
  cantilever frequencies against the four the paper publishes.
runs:
  - {name: spin_up_2, label: "spin-up to 2 rad/s, stiffened", scenario: ../spin_up.yaml,
     set: {"trajectory.segments[0].rate": [2.0]}}
  - {name: spin_up_2_paper, label: "spin-up to 2 rad/s, paper's model", scenario: ../spin_up.yaml,
     set: {"trajectory.segments[0].rate": [2.0], arm.geometric_stiffening: false}}
  - {name: spin_up_4, label: "spin-up to 4 rad/s, stiffened", scenario: ../spin_up.yaml}
  - {name: spin_up_4_paper, label: "spin-up to 4 rad/s, paper's model", scenario: ../spin_up.yaml,
     set: {arm.geometric_stiffening: false}, expect: divergence}
  - {name: spin_up_6, label: "spin-up to 6 rad/s, stiffened", scenario: ../spin_up.yaml,
     set: {"trajectory.segments[0].rate": [6.0]}}
  - {name: spin_up_6_paper, label: "spin-up to 6 rad/s, paper's model", scenario: ../spin_up.yaml,
     set: {"trajectory.segments[0].rate": [6.0], arm.geometric_stiffening: false},
     expect: divergence}
  - {name: spin_up_10, label: "spin-up to 10 rad/s, stiffened", scenario: ../spin_up.yaml,
     set: {"trajectory.segments[0].rate": [10.0]}}
  - {name: spin_up_10_paper, label: "spin-up to 10 rad/s, paper's model", scenario: ../spin_up.yaml,
     set: {"trajectory.segments[0].rate": [10.0], arm.geometric_stiffening: false},
     expect: divergence}
  - {name: semicircle_stiffened, label: "the paper's task, unshaped, stiffened",
     scenario: ../semicircle_flexible.yaml, set: {arm.geometric_stiffening: true}}
  - {name: semicircle_zvdd_stiffened, label: "the paper's task, ZVDD, stiffened",
     scenario: ../semicircle_zvdd.yaml, set: {arm.geometric_stiffening: true}}
  - {name: semicircle_paper, label: "the paper's task, unshaped, paper's model",
     scenario: ../semicircle_flexible.yaml}
  - {name: semicircle_zvdd_paper, label: "the paper's task, ZVDD, paper's model",
     scenario: ../semicircle_zvdd.yaml}
columns: [max_abs_tip_deflection_1, max_abs_tip_deflection_2, max_error_to_path_1, max_error_to_path_2, time_reached, complete]
modal_tables:
  - title: "The rotating beam (units of sqrt(EI / rho A L^4)): in-plane frequencies about a steady rotation at gamma"
    frequencies: 2
    unit: rad/s
    reference: classical
    note: >
      Six clamped-free modes. Without stiffening each squared frequency falls by exactly gamma^2
      (2.89 at gamma = 2), and from gamma = 3.516 the straight beam is unstable; with it the
      first frequency rises as the classical values do, to within 0.01 % (tests: 1 %).
    rows:
      - {label: "gamma 0, paper's model", scenario: ../rotating_beam.yaml, set: {arm.geometric_stiffening: false}, analysis: rotating, hub_rate: 0, reference: [3.5160]}
      - {label: "gamma 0, stiffened", scenario: ../rotating_beam.yaml, analysis: rotating, hub_rate: 0, reference: [3.5160]}
      - {label: "gamma 1, paper's model", scenario: ../rotating_beam.yaml, set: {arm.geometric_stiffening: false}, analysis: rotating, hub_rate: 1, reference: [3.5432]}
      - {label: "gamma 1, stiffened", scenario: ../rotating_beam.yaml, analysis: rotating, hub_rate: 1, reference: [3.5432]}
      - {label: "gamma 2, paper's model", scenario: ../rotating_beam.yaml, set: {arm.geometric_stiffening: false}, analysis: rotating, hub_rate: 2, reference: [3.6218]}
      - {label: "gamma 2, stiffened", scenario: ../rotating_beam.yaml, analysis: rotating, hub_rate: 2, reference: [3.6218]}
      - {label: "gamma 3, paper's model", scenario: ../rotating_beam.yaml, set: {arm.geometric_stiffening: false}, analysis: rotating, hub_rate: 3, reference: [3.7435]}
      - {label: "gamma 3, stiffened", scenario: ../rotating_beam.yaml, analysis: rotating, hub_rate: 3, reference: [3.7435]}
      - {label: "gamma 4, paper's model", scenario: ../rotating_beam.yaml, set: {arm.geometric_stiffening: false}, analysis: rotating, hub_rate: 4, reference: [3.8977]}
      - {label: "gamma 4, stiffened", scenario: ../rotating_beam.yaml, analysis: rotating, hub_rate: 4, reference: [3.8977]}
      - {label: "gamma 5, paper's model", scenario: ../rotating_beam.yaml, set: {arm.geometric_stiffening: false}, analysis: rotating, hub_rate: 5, reference: [4.0738]}
      - {label: "gamma 5, stiffened", scenario: ../rotating_beam.yaml, analysis: rotating, hub_rate: 5, reference: [4.0738]}
  - title: "The De Luca–Siciliano arm held straight: frequencies against the number and kind of assumed modes"
    frequencies: 4
    reference: exact
    note: >
      Exact: the clamped two-span beam with the motor (1 kg) and rotor (0.1 kg m^2) at the middle
      and the payload at the tip, by a transfer matrix. Ritz bounds from above; clamped-free modes,
      whose tip is free of force and moment, cannot bend against the heavy elbow and converge
      slowly, clamped-mass modes carry the load in their shapes.
    rows:
      - {label: "clamped-free, 1 mode per link", scenario: ../de_luca_siciliano.yaml, set: {"arm.links[0].mode_shapes": clamped_free, "arm.links[1].mode_shapes": clamped_free, "arm.links[0].modes": 1, "arm.links[1].modes": 1}, reference: [0.4381336, 1.9727985]}
      - {label: "clamped-free, 2 modes per link", scenario: ../de_luca_siciliano.yaml, set: {"arm.links[0].mode_shapes": clamped_free, "arm.links[1].mode_shapes": clamped_free}, reference: [0.4381336, 1.9727985, 2.6689052, 16.117846]}
      - {label: "clamped-free, 4 modes per link", scenario: ../de_luca_siciliano.yaml, set: {"arm.links[0].mode_shapes": clamped_free, "arm.links[1].mode_shapes": clamped_free, "arm.links[0].modes": 4, "arm.links[1].modes": 4}, reference: [0.4381336, 1.9727985, 2.6689052, 16.117846]}
      - {label: "clamped-free, 6 modes per link", scenario: ../de_luca_siciliano.yaml, set: {"arm.links[0].mode_shapes": clamped_free, "arm.links[1].mode_shapes": clamped_free, "arm.links[0].modes": 6, "arm.links[1].modes": 6}, reference: [0.4381336, 1.9727985, 2.6689052, 16.117846]}
      - {label: "clamped-mass, 1 mode per link", scenario: ../de_luca_siciliano.yaml, set: {"arm.links[0].modes": 1, "arm.links[1].modes": 1}, reference: [0.4381336, 1.9727985]}
      - {label: "clamped-mass, 2 modes per link", scenario: ../de_luca_siciliano.yaml, reference: [0.4381336, 1.9727985, 2.6689052, 16.117846]}
      - {label: "clamped-mass, 4 modes per link", scenario: ../de_luca_siciliano.yaml, set: {"arm.links[0].modes": 4, "arm.links[1].modes": 4}, reference: [0.4381336, 1.9727985, 2.6689052, 16.117846]}
      - {label: "clamped-mass, 6 modes per link", scenario: ../de_luca_siciliano.yaml, set: {"arm.links[0].modes": 6, "arm.links[1].modes": 6}, reference: [0.4381336, 1.9727985, 2.6689052, 16.117846]}
  - title: "The De Luca–Siciliano links as loaded cantilevers: the frequencies De Luca and Siciliano publish"
    frequencies: 4
    reference: published
    note: >
      Each link clamped at its joint with everything outboard lumped rigidly at its tip (1.2 kg
      and 0.13383 kg m^2 for link 1; the payload for link 2): the four published values are these
      per-link frequencies (two per link), not the coupled arm's above.
    rows:
      - {label: "clamped-mass cantilevers, 2 per link", scenario: ../de_luca_siciliano.yaml, analysis: link_cantilevers, reference: [0.48, 1.80, 2.18, 15.91]}
