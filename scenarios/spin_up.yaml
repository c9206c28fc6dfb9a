# The spin-up manoeuvre of Kane, Ryan and Banerjee (J. Guidance 10(2), 1987): a 10 m cantilever
# (rho A = 1.2 kg/m, EI = 14 000 N m^2, first frequency 3.8 rad/s) on a hub whose rate rises to
# 4 rad/s in 15 s, theta' = (4/15)(t - (15/2 pi) sin(2 pi t/15)), then turns steadily. The joint
# is prescribed; the beam's deflection is the answer. With geometric stiffening (the links'
# foreshortening) the tip stays within 0.4 m; the paper's model (geometric_stiffening: false)
# diverges past the first frequency.
arm:
  geometric_stiffening: true
  links:
    - {length: 10.0, mass_per_length: 1.2, flexural_rigidity: 14000.0, modes: 4}
control: {type: prescribed}
trajectory:
  start_theta: [0.0]
  segments:
    - {type: spin_up, rate: [4.0], duration: 15.0}
simulation:
  duration: 20.0
  output_step: 0.005
