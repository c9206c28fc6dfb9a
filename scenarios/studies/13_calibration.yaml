name: calibration
title: "Study 13: calibration to measured data: the paper's Table 1, and a synthetic lab experiment"
text: >
  flexarm fit on two kinds of data (docs/calibration.md). First the paper's Table 1 taken as
  measurements (table1_frequencies.csv): the first closed-loop frequency at P1–P4 with 0, 25 and
  100 g, fitted by the links' Young's moduli, then by the moduli and the densities, and by the
  moduli on the 0 g row alone, to see which of the paper's numbers one arm can reproduce: the
  level of the frequencies, their change along the path, their fall with the payload. Then a
  synthetic experiment: an arm whose first link is 10 % softer and whose second 5 % stiffer than
  the scenario says, with a 50 g payload and 1 % modal damping the scenario leaves out, follows
  the scenario's own ZVDD-shaped command (designed on the nominal arm, as a lab would send it);
  its root strain gauges, tip accelerometer and motor torques are read every 10 ms with Gaussian
  noise of 1 % of each signal's RMS, and the nominal scenario is fitted to the readings.
kind: calibration
scenario: ../semicircle_flexible.yaml
frequencies: table1_frequencies.csv
frequency_fits:
  - label: "E of each link"
    parameters: ["arm.links[0].youngs_modulus", "arm.links[1].youngs_modulus"]
  - label: "E and density of each link"
    parameters: ["arm.links[0].youngs_modulus", "arm.links[1].youngs_modulus",
                 "arm.links[0].density", "arm.links[1].density"]
  - label: "E of each link, 0 g rows only"
    parameters: ["arm.links[0].youngs_modulus", "arm.links[1].youngs_modulus"]
    payloads: [0.0]
experiment:
  scenario: ../semicircle_zvdd.yaml
  truth: {"arm.links[0].youngs_modulus": 1.89e11, "arm.links[1].youngs_modulus": 2.205e11,
          "arm.payload.mass": 0.05, "arm.links[0].modal_damping": 0.01,
          "arm.links[1].modal_damping": 0.01}
  columns: [root_strain_1, root_strain_2, tip_acceleration_x, tip_acceleration_y, torque_1,
            torque_2]
  every: 10
  noise: 0.01
  seed: 20261221
  parameters: ["arm.links[0].youngs_modulus", "arm.links[1].youngs_modulus", "arm.payload.mass",
               "arm.links[0].modal_damping", "arm.links[1].modal_damping"]
