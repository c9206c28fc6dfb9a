// Clamped-free modes against the closed forms of Euler–Bernoulli cantilever theory.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flexarm/common/error.hpp"
#include "flexarm/model/beam_modes.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {
namespace {

TEST(ClampedFreeEigenvalues, MatchTabulatedRootsOfTheFrequencyEquation) {
  // Roots of cos(l) cosh(l) = -1 (e.g. Blevins, Formulas for Natural Frequency and Mode Shape,
  // table 8-1), to the digits tabulated there.
  const double tabulated[] = {1.87510406871196, 4.69409113297418, 7.85475743823761,
                              10.9955407348755, 14.1371683910465, 17.2787595320882};
  const std::vector<double> roots = clampedFreeEigenvalues(6);
  ASSERT_EQ(roots.size(), 6U);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(roots[static_cast<std::size_t>(j)], tabulated[j], 1e-12) << "mode " << j + 1;
  }
}

TEST(ClampedFreeEigenvalues, SatisfyTheFrequencyEquationAndApproachTheAsymptote) {
  const std::vector<double> roots = clampedFreeEigenvalues(kMaxModesPerLink);
  for (std::size_t j = 0; j < roots.size(); ++j) {
    const double l = roots[j];
    // The residual of a root correct to the last bit is of the order of l times the machine
    // epsilon (the rounding of l itself, times |g'| ~ 1).
    EXPECT_LE(std::abs(std::cos(l) + 1.0 / std::cosh(l)), 8.0 * l * 2.3e-16) << "mode " << j + 1;
    // lambda_j = a_j + 2 (-1)^(j+1) e^(-a_j) + O(e^(-2 a_j)) with a_j = (2j - 1) pi / 2.
    const double a = (2.0 * static_cast<double>(j) + 1.0) * std::numbers::pi / 2.0;
    const double sign = j % 2 == 0 ? 1.0 : -1.0;
    if (j >= 2) {
      EXPECT_NEAR(l, a + sign * 2.0 * std::exp(-a), 10.0 * std::exp(-2.0 * a) + 8.0 * l * 2.3e-16)
          << "mode " << j + 1;
    }
  }
}

TEST(CantileverMode, SatisfiesTheBoundaryConditions) {
  const double length = 0.7;
  const std::vector<double> roots = clampedFreeEigenvalues(kMaxModesPerLink);
  for (std::size_t j = 0; j < roots.size(); ++j) {
    const CantileverMode mode(length, roots[j]);
    const double beta = mode.beta();
    const ModeShapeValue root = mode.evaluate(0.0);
    const ModeShapeValue tip = mode.evaluate(length);
    // Clamped at x = 0: phi = phi' = 0. Free at x = L: phi'' = 0 (and phi''' = 0, not evaluated).
    EXPECT_NEAR(root.value, 0.0, 1e-12);
    EXPECT_NEAR(root.slope / beta, 0.0, 1e-12);
    EXPECT_NEAR(tip.curvature / (beta * beta), 0.0, 1e-9) << "mode " << j + 1;
    // Normalisation of this form of the shapes: phi_j(L) = 2 (-1)^(j+1).
    EXPECT_NEAR(tip.value, (j % 2 == 0 ? 2.0 : -2.0), 1e-9) << "mode " << j + 1;
  }
}

TEST(CantileverMode, DerivativesAgreeWithFiniteDifferences) {
  const double length = 0.5;
  const std::vector<double> roots = clampedFreeEigenvalues(6);
  for (double lambda : roots) {
    const CantileverMode mode(length, lambda);
    for (double x : {0.05, 0.17, 0.33, 0.49}) {
      const double h = 1e-5;
      const ModeShapeValue at = mode.evaluate(x);
      const double slope = (mode.evaluate(x + h).value - mode.evaluate(x - h).value) / (2 * h);
      const double curvature = (mode.evaluate(x + h).slope - mode.evaluate(x - h).slope) / (2 * h);
      EXPECT_NEAR(at.slope, slope, 1e-6 * mode.beta());
      EXPECT_NEAR(at.curvature, curvature, 1e-6 * mode.beta() * mode.beta());
    }
  }
}

TEST(LinkModel, ModalIntegralsMatchTheirClosedForms) {
  ArmParameters parameters;
  parameters.links.push_back(
      {.length = 0.7, .mass_per_length = 1.3, .flexural_rigidity = 5.0, .modes = kMaxModesPerLink});
  const Model model = Model::build(parameters);
  const LinkModel& link = model.link(0);
  const double rho = 1.3;
  const double length = 0.7;
  for (int j = 0; j < link.modes; ++j) {
    const double lambda = link.lambdas(j);
    const double beta = lambda / length;
    const double sigma =
        (std::cosh(lambda) + std::cos(lambda)) / (std::sinh(lambda) + std::sin(lambda));
    // Orthogonality: int phi_j phi_k = L delta_jk and int phi_j'' phi_k'' = beta^4 L delta_jk.
    for (int k = 0; k < link.modes; ++k) {
      const double mass = j == k ? rho * length : 0.0;
      const double stiffness = j == k ? 5.0 * std::pow(beta, 4) * length : 0.0;
      EXPECT_NEAR(link.modal_mass(j, k), mass, 1e-11 * rho * length);
      EXPECT_NEAR(link.modal_stiffness(j, k), stiffness,
                  1e-10 * 5.0 * std::pow(link.lambdas(link.modes - 1) / length, 4) * length);
    }
    // int phi = 2 sigma / beta and int x phi = 2 / beta^2 (integrating the beam equation).
    EXPECT_NEAR(link.shape_integral(j), rho * 2.0 * sigma / beta, 1e-12);
    EXPECT_NEAR(link.shape_moment(j), rho * 2.0 / (beta * beta), 1e-12);
    EXPECT_NEAR(link.natural_frequencies(j), beta * beta * std::sqrt(5.0 / rho), 1e-9);
  }
  EXPECT_DOUBLE_EQ(link.mass, rho * length);
}

TEST(LinkModel, PaperStripHasTheAnalyticCantileverFrequencies) {
  // The paper's steel strip: 7850 kg/m^3, 210 GPa, 27 mm x 2 mm, 0.5 m.
  const double rho_a = 7850.0 * 0.027 * 0.002;
  const double ei = 210e9 * 0.027 * std::pow(0.002, 3) / 12.0;
  ArmParameters parameters;
  parameters.links.push_back(
      {.length = 0.5, .mass_per_length = rho_a, .flexural_rigidity = ei, .modes = 2});
  const Model model = Model::build(parameters);
  EXPECT_NEAR(model.link(0).natural_frequencies(0) / (2 * std::numbers::pi), 6.684, 6.684e-4);
  EXPECT_NEAR(model.link(0).natural_frequencies(1) / (2 * std::numbers::pi), 41.89, 41.89e-4);
}

TEST(Model, RejectsInvalidParametersNamingTheKey) {
  const LinkParameters good{
      .length = 1.0, .mass_per_length = 1.0, .flexural_rigidity = 1.0, .modes = 2};
  auto message = [&](auto mutate) {
    ArmParameters parameters;
    parameters.links = {good, good};
    mutate(parameters);
    try {
      (void)Model::build(parameters);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([](ArmParameters& p) { p.links[1].length = 0.0; }),
            "arm.links[1].length: expected a positive length in m, got 0");
  EXPECT_EQ(message([](ArmParameters& p) { p.links[0].mass_per_length = -1.0; }),
            "arm.links[0].mass_per_length: expected a positive mass per length in kg/m, got -1");
  EXPECT_EQ(
      message([](ArmParameters& p) { p.links[0].flexural_rigidity = 0.0; }),
      "arm.links[0].flexural_rigidity: expected a positive flexural rigidity in N m^2, got 0");
  EXPECT_EQ(message([](ArmParameters& p) { p.links[0].modes = 1000000000; }),
            "arm.links[0].modes: expected an integer from 0 to 12, got 1000000000");
  EXPECT_EQ(message([](ArmParameters& p) { p.payload.mass = -0.1; }),
            "arm.payload.mass: expected a non-negative mass in kg, got -0.1");
  EXPECT_EQ(message([](ArmParameters& p) { p.links[1].modal_damping = 1.0; }),
            "arm.links[1].modal_damping: expected a damping ratio in [0, 1), got 1");
  EXPECT_EQ(message([](ArmParameters& p) { p.links.clear(); }),
            "arm.links: expected at least one link, got none");
  EXPECT_EQ(message([](ArmParameters& p) { p.links[0].length = std::nan(""); }),
            "arm.links[0].length: expected a positive length in m, got nan");
  // A rigid link needs no rigidity.
  EXPECT_EQ(message([](ArmParameters& p) {
              p.links[0].modes = 0;
              p.links[0].flexural_rigidity = 0.0;
            }),
            "no error");
}

}  // namespace
}  // namespace flexarm
