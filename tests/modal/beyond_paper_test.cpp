// Beyond the paper's slow, light arm: a cantilever carrying a heavy tip (clamped-mass modes against
// the exact frequency equation), the De Luca–Siciliano two-link arm with a motor at the elbow
// (against its published per-link frequencies and the exact frequencies of the held arm, computed
// here by a transfer matrix), and a beam on a hub turning steadily (against the classical
// centrifugally stiffened frequencies and a Ritz model on polynomials written here).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "flexarm/common/error.hpp"
#include "flexarm/modal/modal.hpp"
#include "support/polynomial_ritz.hpp"

namespace flexarm {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The roots of f on (from, to), by a scan of step `step` and bisection to machine precision.
std::vector<double> rootsOf(const std::function<double(double)>& f, double from, double to,
                            double step, int count) {
  std::vector<double> roots;
  double a = from;
  double fa = f(a);
  while (a < to && static_cast<int>(roots.size()) < count) {
    const double b = a + step;
    const double fb = f(b);
    if (std::signbit(fa) != std::signbit(fb)) {
      double low = a, high = b, f_low = fa;
      for (int k = 0; k < 200 && high - low > 1e-15 * high; ++k) {
        const double middle = 0.5 * (low + high);
        const double f_middle = f(middle);
        if (std::signbit(f_middle) == std::signbit(f_low)) {
          low = middle;
          f_low = f_middle;
        } else {
          high = middle;
        }
      }
      roots.push_back(0.5 * (low + high));
    }
    a = b;
    fa = fb;
  }
  return roots;
}

// The frequency equation of a cantilever with a tip mass and rotary inertia, as the issue gives
// it (mu = M / rho A L, j = J / rho A L^3).
double loadedCantileverEquation(double l, double mu, double j) {
  const double c = std::cos(l), s = std::sin(l), ch = std::cosh(l), sh = std::sinh(l);
  return 1 + c * ch + mu * l * (c * sh - s * ch) - j * l * l * l * (c * sh + s * ch) +
         mu * j * l * l * l * l * (1 - c * ch);
}

// One link of unit length, density and stiffness, clamped at a held hub, the tip load as payload.
Model loadedCantilever(int modes, ModeShapes shapes, double mu, double j) {
  ArmParameters arm;
  arm.links = {{.length = 1.0,
                .mass_per_length = 1.0,
                .flexural_rigidity = 1.0,
                .modes = modes,
                .mode_shapes = shapes}};
  arm.payload = {.mass = mu, .inertia = j};
  return Model::build(arm);
}

TEST(ClampedMassModes, GiveTheLoadedCantileversExactFrequenciesWithOneModeEach) {
  for (const std::array<double, 2>& load : std::vector<std::array<double, 2>>{
           {1.0, 0.1}, {0.3, 0.0}, {0.0, 0.05}, {5.0, 0.5}, {1e-3, 1e-4}}) {
    const double mu = load[0], j = load[1];
    const std::vector<double> roots = rootsOf(
        [mu, j](double l) { return loadedCantileverEquation(l, mu, j); }, 0.1, 20.0, 1e-3, 4);
    ASSERT_EQ(roots.size(), 4U);
    for (int modes = 1; modes <= 4; ++modes) {
      const Model model = loadedCantilever(modes, ModeShapes::kClampedMass, mu, j);
      Workspace ws(model);
      const Eigen::VectorXd omega = clampedFrequencies(model, ws, Eigen::VectorXd::Zero(1));
      for (int k = 0; k < modes; ++k) {
        // omega = lambda^2 sqrt(EI / rho A L^4) = lambda^2 here.
        const double exact =
            roots[static_cast<std::size_t>(k)] * roots[static_cast<std::size_t>(k)];
        EXPECT_NEAR(omega(k), exact, 1e-8 * exact)
            << "mu " << mu << ", j " << j << ", " << modes << " modes, mode " << k + 1;
      }
    }
  }
}

TEST(ClampedMassModes, WhereClampedFreeModesConvergeSlowlyUnderATipInertia) {
  // mu = 1, j = 0.1: the free-tip basis cannot bend the tip against its rotary inertia, so its
  // second frequency stays well above the exact one however many modes it has, while it
  // approaches from above (a Ritz bound).
  const double mu = 1.0, j = 0.1;
  const std::vector<double> roots =
      rootsOf([mu, j](double l) { return loadedCantileverEquation(l, mu, j); }, 0.1, 20.0, 1e-3, 2);
  const double exact = roots[1] * roots[1];
  double previous = INFINITY;
  for (int modes = 2; modes <= 8; ++modes) {
    const Model model = loadedCantilever(modes, ModeShapes::kClampedFree, mu, j);
    Workspace ws(model);
    const double second = clampedFrequencies(model, ws, Eigen::VectorXd::Zero(1))(1);
    EXPECT_GT(second, exact);
    EXPECT_LT(second, previous);
    previous = second;
  }
  EXPECT_GT(previous, 1.01 * exact) << "8 clamped-free modes";
}

TEST(ClampedMassModes, ModalDampingGivesTheLoadedCantileverTheRatioAskedFor) {
  // Clamped-mass modes are the loaded cantilever's modes, orthogonal under its mass and stiffness:
  // with D_jj = 2 zeta omega_j times the loaded modal mass every mode has the ratio zeta exactly.
  ArmParameters arm;
  arm.links = {{.length = 1.0,
                .mass_per_length = 1.0,
                .flexural_rigidity = 1.0,
                .modes = 3,
                .modal_damping = 0.02,
                .mode_shapes = ModeShapes::kClampedMass}};
  arm.payload = {.mass = 1.0, .inertia = 0.1};
  const Model model = Model::build(arm);
  Workspace ws(model);
  const ModalAnalysis held = rotatingModes(model, ws, Eigen::VectorXd::Zero(1), 0.0);
  ASSERT_EQ(held.modes.size(), 3U);
  for (const Mode& mode : held.modes) {
    EXPECT_NEAR(mode.damping_ratio, 0.02, 1e-9) << mode.frequency_hz << " Hz";
  }
}

// ---- De Luca and Siciliano's arm (IEEE SMC 21(4), 1991) ----------------------------------------

constexpr double kLength = 0.5, kDensity = 0.2, kStiffness = 1.0;
constexpr double kHub = 0.1, kMotorMass = 1.0, kPayloadMass = 0.1, kPayloadInertia = 0.0005;

ArmParameters deLucaArm(int modes, ModeShapes shapes) {
  ArmParameters arm;
  const LinkParameters link{.length = kLength,
                            .mass_per_length = kDensity,
                            .flexural_rigidity = kStiffness,
                            .modes = modes,
                            .hub_inertia = kHub,
                            .mode_shapes = shapes};
  arm.links = {link, link};
  arm.links[0].tip_mass = kMotorMass;
  arm.payload = {.mass = kPayloadMass, .inertia = kPayloadInertia};
  arm.load_configuration = {0.0, 0.0};
  return arm;
}

TEST(DeLucaSiciliano, PublishedFrequenciesAreThePerLinkClampedMassFrequencies) {
  // Each link clamped at its joint with everything outboard lumped rigidly at its tip: for link 1
  // the motor, link 2 and the payload (1.2 kg; 0.13383 kg m^2 about the tip, rotor included).
  const Model model = Model::build(deLucaArm(2, ModeShapes::kClampedMass));
  EXPECT_NEAR(model.links()[0].mode_load_mass, 1.2, 1e-12);
  EXPECT_NEAR(model.links()[0].mode_load_inertia,
              kHub + kDensity * std::pow(kLength, 3) / 3 + kPayloadMass * kLength * kLength +
                  kPayloadInertia,
              1e-12);
  EXPECT_NEAR(model.links()[0].mode_load_inertia, 0.13383, 1e-5);
  std::vector<double> hz;
  for (const LinkModel& link : model.links()) {
    for (int k = 0; k < link.modes; ++k) {
      hz.push_back(link.natural_frequencies(k) / kTwoPi);
    }
  }
  std::sort(hz.begin(), hz.end());
  const std::array<double, 4> published{0.48, 1.80, 2.18, 15.91};
  for (std::size_t k = 0; k < published.size(); ++k) {
    EXPECT_NEAR(hz[k], published[k], 0.005 * published[k]) << "frequency " << k + 1;
  }
}

// Exact frequencies of the arm with both joints held straight: a clamped beam of two spans with a
// mass and rotary inertia at the middle (the motor, and the rotor turning with link 2) and at the
// tip (the payload), by the transfer matrix of the state [w, w', w'', w'''] along each span.
std::vector<double> heldDeLucaFrequenciesHz(int count) {
  const auto span = [](double beta, double length) {
    // w^(k)(x) = sum_m w^(m)(0) beta^(k-m) F_{(m-k) mod 4}(beta x), with the Krylov functions
    // F_0 = (ch + c)/2, F_1 = (sh + s)/2, F_2 = (ch - c)/2, F_3 = (sh - s)/2 (F_r' = F_{r-1}).
    const double z = beta * length;
    const std::array<double, 4> f{
        0.5 * (std::cosh(z) + std::cos(z)), 0.5 * (std::sinh(z) + std::sin(z)),
        0.5 * (std::cosh(z) - std::cos(z)), 0.5 * (std::sinh(z) - std::sin(z))};
    Eigen::Matrix4d transfer;
    for (int k = 0; k < 4; ++k) {
      for (int m = 0; m < 4; ++m) {
        transfer(k, m) = std::pow(beta, k - m) * f[static_cast<std::size_t>(((m - k) % 4 + 4) % 4)];
      }
    }
    return transfer;
  };
  // A rigid body of mass M and inertia J on the beam: the shear jumps by M omega^2 w / EI and the
  // moment by -J omega^2 w' / EI (at the tip these are the loaded-tip boundary conditions).
  const auto body = [](double omega, double mass, double inertia) {
    Eigen::Matrix4d jump = Eigen::Matrix4d::Identity();
    jump(3, 0) = mass * omega * omega / kStiffness;
    jump(2, 1) = -inertia * omega * omega / kStiffness;
    return jump;
  };
  const auto determinant = [&](double omega) {
    const double beta = std::pow(kDensity * omega * omega / kStiffness, 0.25);
    const Eigen::Matrix4d whole = body(omega, kPayloadMass, kPayloadInertia) * span(beta, kLength) *
                                  body(omega, kMotorMass, kHub) * span(beta, kLength);
    // Clamped root: w = w' = 0; free of force and moment beyond the tip: w'' = w''' = 0 there.
    return whole.block<2, 2>(2, 2).determinant();
  };
  std::vector<double> omegas = rootsOf(determinant, 0.05, 200.0, 1e-3, count);
  for (double& omega : omegas) {
    omega /= kTwoPi;
  }
  return omegas;
}

TEST(DeLucaSiciliano, TheHeldArmReachesItsExactFrequenciesWithTwoClampedMassModesPerLink) {
  const std::vector<double> exact = heldDeLucaFrequenciesHz(4);
  ASSERT_EQ(exact.size(), 4U);
  // The figures, to their digits: the transfer matrix above is the arm it describes.
  const std::array<double, 4> quoted{0.438, 1.973, 2.669, 16.12};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(exact[k], quoted[k], 0.0015 * quoted[k]) << "exact frequency " << k + 1;
  }
  const Model model = Model::build(deLucaArm(2, ModeShapes::kClampedMass));
  Workspace ws(model);
  const Eigen::VectorXd hz = clampedFrequencies(model, ws, Eigen::VectorXd::Zero(2)) / kTwoPi;
  // Two clamped-mass modes per link: within 7.2e-5 (f4 is 7.1e-5 above, f1 to f3 under 6.5e-6;
  // docs/studies.md).
  for (std::size_t k = 0; k < 4; ++k) {
    const auto e = static_cast<Eigen::Index>(k);
    EXPECT_NEAR(hz(e), exact[k], 7.2e-5 * exact[k]) << "clamped-mass, frequency " << k + 1;
    EXPECT_GE(hz(e), exact[k] * (1 - 1e-9)) << "a Ritz model bounds from above";
  }
  // Clamped-mass modes converge: with six per link the four are within 1e-7 (6.4e-8 reached).
  const Model fine = Model::build(deLucaArm(6, ModeShapes::kClampedMass));
  Workspace fine_ws(fine);
  const Eigen::VectorXd fine_hz =
      clampedFrequencies(fine, fine_ws, Eigen::VectorXd::Zero(2)) / kTwoPi;
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(fine_hz(static_cast<Eigen::Index>(k)), exact[k], 1e-7 * exact[k])
        << "six modes, frequency " << k + 1;
  }
}

// ---- A beam on a steadily turning hub ----------------------------------------------------------

// In-plane frequencies of a uniform cantilever (no hub radius) on a hub turning at gamma, in units
// of sqrt(EI / rho A L^4), by Ritz on polynomials: the strain energy, the centrifugal tension's
// stiffening gamma^2 int (1 - x^2)/2 w'^2 and the in-plane softening -gamma^2 int w^2.
Eigen::VectorXd rotatingBeamRitz(double gamma, int terms) {
  const testing::PolynomialCantilever beam = testing::polynomialCantilever(terms, 1.0, 1.0, 1.0);
  const Eigen::MatrixXd stiffness = beam.stiffness + gamma * gamma * (beam.geometric - beam.mass);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(stiffness, beam.mass);
  return solver.eigenvalues().cwiseSqrt();
}

Model rotatingBeam(int modes, bool stiffening) {
  ArmParameters arm;
  arm.links = {{.length = 1.0, .mass_per_length = 1.0, .flexural_rigidity = 1.0, .modes = modes}};
  arm.geometric_stiffening = stiffening;
  return Model::build(arm);
}

TEST(RotatingBeam, InPlaneFrequenciesRiseWithTheRateAsTheClassicalStiffenedValues) {
  // The flapwise frequencies of a rotating cantilever (Wright et al. 1982, Hodges and Rutkowski
  // 1981: 3.5160, 3.6816, 4.1373, 4.7973, 5.5850, 6.4495 at gamma = 0..5); in the plane of
  // rotation the centrifugal softening takes gamma^2 off their squares.
  const std::array<double, 6> flap{3.5160, 3.6816, 4.1373, 4.7973, 5.5850, 6.4495};
  const Model model = rotatingBeam(6, true);
  Workspace ws(model);
  for (int gamma = 0; gamma <= 5; ++gamma) {
    const double classical = std::sqrt(flap[gamma] * flap[gamma] - gamma * gamma);
    const ModalAnalysis analysis = rotatingModes(model, ws, Eigen::VectorXd::Zero(1), gamma);
    ASSERT_FALSE(analysis.modes.empty());
    EXPECT_TRUE(analysis.real_eigenvalues.empty()) << "gamma " << gamma;
    const double first = kTwoPi * analysis.modes[0].frequency_hz;
    // Within 6e-5 (4.9e-5 at gamma = 5, the largest): the published values' four decimals allow
    // up to 2e-5 of it, six modes the rest.
    EXPECT_NEAR(first, classical, 6e-5 * classical) << "gamma " << gamma;
    const Eigen::VectorXd ritz = rotatingBeamRitz(gamma, 9);
    EXPECT_NEAR(first, ritz(0), 1e-4 * ritz(0)) << "gamma " << gamma;
    const double second = kTwoPi * analysis.modes[1].frequency_hz;
    EXPECT_NEAR(second, ritz(1), 1e-3 * ritz(1)) << "gamma " << gamma << ", mode 2";
  }
  // The quoted in-plane values of the issue.
  EXPECT_NEAR(kTwoPi * rotatingModes(model, ws, Eigen::VectorXd::Zero(1), 2).modes[0].frequency_hz,
              3.62, 0.005);
  EXPECT_NEAR(kTwoPi * rotatingModes(model, ws, Eigen::VectorXd::Zero(1), 4).modes[0].frequency_hz,
              3.90, 0.005);
}

TEST(RotatingBeam, WithoutStiffeningTheFrequenciesFallAsOmegaSquaredMinusGammaSquaredAndBuckle) {
  // The paper's model keeps the centrifugal softening and loses the stiffening: with modes
  // orthogonal under the mass, each squared frequency falls by exactly gamma^2.
  const Model model = rotatingBeam(4, false);
  Workspace ws(model);
  const Eigen::VectorXd at_rest = clampedFrequencies(model, ws, Eigen::VectorXd::Zero(1));
  const double gamma = 2.0;
  const ModalAnalysis analysis = rotatingModes(model, ws, Eigen::VectorXd::Zero(1), gamma);
  ASSERT_EQ(analysis.modes.size(), 4U);
  for (int k = 0; k < 4; ++k) {
    const double expected = std::sqrt(at_rest(k) * at_rest(k) - gamma * gamma);
    EXPECT_NEAR(kTwoPi * analysis.modes[static_cast<std::size_t>(k)].frequency_hz, expected,
                1e-6 * expected);
  }
  // Past the first frequency the straight beam is unstable: a real pair +-sqrt(gamma^2 - w1^2).
  const ModalAnalysis fast = rotatingModes(model, ws, Eigen::VectorXd::Zero(1), 4.0);
  ASSERT_EQ(fast.real_eigenvalues.size(), 2U);
  const double growth = std::sqrt(16.0 - at_rest(0) * at_rest(0));
  EXPECT_NEAR(std::abs(fast.real_eigenvalues[0]), growth, 1e-6 * growth);
  EXPECT_NEAR(std::abs(fast.real_eigenvalues[1]), growth, 1e-6 * growth);
}

TEST(RotatingBeam, AtRestTheStiffenedModelHasThePapersFrequencies) {
  // Foreshortening is second order in the deflections: at rest it changes no frequency.
  const Model plain = rotatingBeam(4, false), stiffened = rotatingBeam(4, true);
  Workspace plain_ws(plain), stiffened_ws(stiffened);
  const ModalAnalysis a = rotatingModes(plain, plain_ws, Eigen::VectorXd::Zero(1), 0.0);
  const ModalAnalysis b = rotatingModes(stiffened, stiffened_ws, Eigen::VectorXd::Zero(1), 0.0);
  ASSERT_EQ(a.modes.size(), b.modes.size());
  for (std::size_t k = 0; k < a.modes.size(); ++k) {
    EXPECT_NEAR(a.modes[k].frequency_hz, b.modes[k].frequency_hz, 1e-9 * a.modes[k].frequency_hz);
  }
}

TEST(RotatingModes, RefuseGravityWithATurningHub) {
  ArmParameters arm;
  arm.links = {{.length = 1.0, .mass_per_length = 1.0, .flexural_rigidity = 1.0, .modes = 2}};
  arm.gravity = 9.81;
  const Model model = Model::build(arm);
  Workspace ws(model);
  EXPECT_THROW(rotatingModes(model, ws, Eigen::VectorXd::Zero(1), 1.0), InputError);
  EXPECT_NO_THROW(rotatingModes(model, ws, Eigen::VectorXd::Zero(1), 0.0));
}

TEST(RigidArms, HaveNoClampedOrRotatingElasticModes) {
  ArmParameters arm;
  arm.links = {{.length = 0.5, .mass_per_length = 0.4, .modes = 0, .hub_inertia = 0.01},
               {.length = 0.5, .mass_per_length = 0.4, .modes = 0}};
  const Model model = Model::build(arm);
  Workspace ws(model);
  EXPECT_EQ(clampedFrequencies(model, ws, Eigen::VectorXd::Zero(2)).size(), 0);
  const ModalAnalysis rotating = rotatingModes(model, ws, Eigen::VectorXd::Zero(2), 3.0);
  EXPECT_TRUE(rotating.modes.empty());
  EXPECT_TRUE(rotating.real_eigenvalues.empty());
}

}  // namespace
}  // namespace flexarm
