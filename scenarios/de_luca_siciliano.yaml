# The two-link flexible arm of De Luca and Siciliano (IEEE Trans. SMC 21(4), 1991), a benchmark of
# the field: links of 0.5 m, rho A = 0.2 kg/m, EI = 1 N m^2; hubs (rotors) of 0.1 kg m^2; the
# 1 kg stator of motor 2 at link 1's tip; a payload of 0.1 kg and 0.0005 kg m^2. Each link's
# assumed modes are those of a cantilever carrying everything outboard of it (clamped-mass), at
# the initial configuration (straight). Held at theta = 0 its frequencies are 0.438, 1.973,
# 2.669, 16.12 Hz (exact, tests/modal/beyond_paper_test.cpp); with two such modes per link
# flexarm gives them within 2 % (in Python: flexarm.clamped_frequencies(model, [0, 0]); the
# study "beyond the paper's assumptions" tabulates them; `flexarm modes` on this file analyses the
# arm with its joints free, as it has no controller).
arm:
  links:
    - {length: 0.5, mass_per_length: 0.2, flexural_rigidity: 1.0, modes: 2, hub_inertia: 0.1,
       mode_shapes: clamped_mass, tip_mass: {mass: 1.0}}
    - {length: 0.5, mass_per_length: 0.2, flexural_rigidity: 1.0, modes: 2, hub_inertia: 0.1,
       mode_shapes: clamped_mass}
  payload: {mass: 0.1, inertia: 0.0005}
initial: {theta: [0.0, 0.0]}
