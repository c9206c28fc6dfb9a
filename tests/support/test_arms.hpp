#pragma once
// Arms shared by the tests: the paper's steel-strip arm and deliberately irregular variants
// (unequal links, payload, hub inertias) so that no symmetry hides an error.

#include <cmath>

#include "flexarm/model/model.hpp"

namespace flexarm::testing {

/// The paper's link: 0.5 m steel strip, 7850 kg/m^3, 210 GPa, 27 mm x 2 mm.
inline LinkParameters paperLink(int modes) {
  return {.length = 0.5,
          .mass_per_length = 7850.0 * 0.027 * 0.002,
          .flexural_rigidity = 210e9 * 0.027 * std::pow(0.002, 3) / 12.0,
          .modes = modes};
}

inline ArmParameters paperArm(int modes, double payload_mass = 0.0) {
  ArmParameters arm;
  arm.links = {paperLink(modes), paperLink(modes)};
  arm.payload.mass = payload_mass;
  return arm;
}

/// Two unequal links with different mode counts, hubs, payload mass and inertia, and gravity.
inline ArmParameters irregularArm(int modes_first = 2, int modes_second = 3) {
  ArmParameters arm;
  arm.links = {{.length = 0.8,
                .mass_per_length = 1.7,
                .flexural_rigidity = 40.0,
                .modes = modes_first,
                .hub_inertia = 0.013},
               {.length = 0.55,
                .mass_per_length = 0.9,
                .flexural_rigidity = 12.0,
                .modes = modes_second,
                .hub_inertia = 0.004}};
  arm.payload = {.mass = 0.21, .inertia = 0.0017};
  arm.gravity = 9.81;
  return arm;
}

/// Four links, flexible and rigid mixed.
inline ArmParameters mixedChainArm() {
  ArmParameters arm = irregularArm(2, 1);
  arm.links.push_back({.length = 0.3,
                       .mass_per_length = 0.6,
                       .flexural_rigidity = 5.0,
                       .modes = 0,
                       .hub_inertia = 0.002});
  arm.links[1].modes = 0;
  arm.links.push_back({.length = 0.25,
                       .mass_per_length = 0.5,
                       .flexural_rigidity = 3.0,
                       .modes = 2,
                       .hub_inertia = 0.001});
  return arm;
}

/// The irregular arm with a motor's stator at the elbow (link 1's tip mass and inertia), a tip
/// mass on link 2 besides the payload, and clamped-mass modes on link 1 (its distal load lumped
/// at the straight configuration); with `stiffening`, the links' foreshortening too.
inline ArmParameters loadedArm(bool stiffening) {
  ArmParameters arm = irregularArm(2, 3);
  arm.links[0].tip_mass = 0.35;
  arm.links[0].tip_inertia = 0.004;
  arm.links[0].mode_shapes = ModeShapes::kClampedMass;
  arm.links[1].tip_mass = 0.05;
  arm.links[1].tip_inertia = 0.0002;
  arm.geometric_stiffening = stiffening;
  return arm;
}

}  // namespace flexarm::testing
