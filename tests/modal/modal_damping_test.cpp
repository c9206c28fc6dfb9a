// modal_damping gives the loaded cantilever exactly the damping ratio asked for (docs/model.md,
// "Modal damping"), whichever mode family the link uses: a single link carrying a tip mass and a
// payload, held at its hub, has only its cantilever modes, and their damping ratios (from the
// eigenvalues of the whole arm's linearisation, an independent assembly of the same mass) are the
// modal_damping given. The frequencies natural_frequencies reports are that held arm's.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "flexarm/modal/modal.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {
namespace {

// A 0.8 m aluminium strip, 40 x 3 mm, three modes, carrying a 50 g tip mass and a 0.2 kg payload.
ArmParameters loadedAluminiumLink(ModeShapes shapes, double zeta) {
  ArmParameters arm;
  LinkParameters link;
  link.length = 0.8;
  link.mass_per_length = 2700.0 * 0.04 * 0.003;
  link.flexural_rigidity = 70e9 * 0.04 * 0.003 * 0.003 * 0.003 / 12.0;
  link.modes = 3;
  link.hub_inertia = 0.02;
  link.tip_mass = 0.05;
  link.tip_inertia = 2e-5;
  link.modal_damping = zeta;
  link.mode_shapes = shapes;
  arm.links = {link};
  arm.payload = {.mass = 0.2, .inertia = 1e-4};
  return arm;
}

class ModalDamping : public ::testing::TestWithParam<ModeShapes> {};

TEST_P(ModalDamping, TheHeldLoadedLinkHasExactlyTheRatioAskedForInEveryMode) {
  for (const double zeta : {0.015, 0.05, 0.2}) {
    const Model model = Model::build(loadedAluminiumLink(GetParam(), zeta));
    Workspace workspace(model);
    const ModalAnalysis held = rotatingModes(model, workspace, Eigen::VectorXd::Zero(1), 0.0);
    ASSERT_EQ(held.modes.size(), 3U);
    for (const Mode& mode : held.modes) {
      EXPECT_NEAR(mode.damping_ratio, zeta, 1e-6) << mode.frequency_hz << " Hz";
    }
  }
}

TEST_P(ModalDamping, NaturalFrequenciesAreTheHeldLoadedLinks) {
  const Model model = Model::build(loadedAluminiumLink(GetParam(), 0.0));
  Workspace workspace(model);
  const ModalAnalysis held = rotatingModes(model, workspace, Eigen::VectorXd::Zero(1), 0.0);
  const Eigen::VectorXd& own = model.link(0).natural_frequencies;
  ASSERT_EQ(held.modes.size(), 3U);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(
        2.0 * std::numbers::pi * held.modes[static_cast<std::size_t>(j)].frequency_hz / own(j), 1.0,
        1e-8)
        << "mode " << j + 1;
  }
}

INSTANTIATE_TEST_SUITE_P(BothFamilies, ModalDamping,
                         ::testing::Values(ModeShapes::kClampedFree, ModeShapes::kClampedMass));

TEST(ModalDamping, TheUnloadedClampedFreeLinkKeepsItsShapesFrequencies) {
  // Without a load the clamped-free shapes are the cantilever's modes: beta_1 L = 1.875104.
  ArmParameters arm = loadedAluminiumLink(ModeShapes::kClampedFree, 0.0);
  arm.links[0].tip_mass = 0.0;
  arm.links[0].tip_inertia = 0.0;
  arm.payload = {};
  const Model model = Model::build(arm);
  const LinkParameters& link = arm.links[0];
  const double beta = 1.875104068711961 / link.length;
  EXPECT_NEAR(model.link(0).natural_frequencies(0) /
                  (beta * beta * std::sqrt(link.flexural_rigidity / link.mass_per_length)),
              1.0, 1e-9);
}

}  // namespace
}  // namespace flexarm
