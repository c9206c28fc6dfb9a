# A uniform cantilever in units (L = 1 m, rho A = 1 kg/m, EI = 1 N m^2: frequencies in units of
# sqrt(EI / rho A L^4)) on a hub, for its modes about a steady rotation:
#   flexarm modes scenarios/rotating_beam.yaml --hub-rate 2
# gives the first in-plane frequency 3.62 (rad/s) with geometric stiffening, where the paper's
# model (geometric_stiffening: false) gives 2.89 and buckles from 3.52 on.
arm:
  geometric_stiffening: true
  links:
    - {length: 1.0, mass_per_length: 1.0, flexural_rigidity: 1.0, modes: 6}
