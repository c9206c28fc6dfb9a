// The spin-up manoeuvre of Kane, Ryan and Banerjee (J. Guidance 10(2), 1987): a cantilever on a
// hub whose rate rises to Omega_s in T_s = 15 s by theta' = (Omega_s/T_s)(t - (T_s/2pi)
// sin(2 pi t/T_s)), then turns steadily. With geometric stiffening the tip deflection stays bounded
// at any Omega_s and follows a reference computed here independently (a Ritz model on polynomials
// with the centrifugal stiffening, integrated by classical Runge–Kutta); the energy of the beam
// changes by exactly the work of the torque that drives the hub.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/pipeline/run.hpp"
#include "support/polynomial_ritz.hpp"

namespace flexarm {
namespace {

constexpr double kLength = 10.0, kDensity = 1.2, kStiffness = 14000.0, kSpinUpTime = 15.0;
constexpr double kDuration = 20.0, kOutputStep = 0.005;

std::string spinUpScenario(double rate, bool stiffening) {
  return "arm:\n"
         "  geometric_stiffening: " +
         std::string(stiffening ? "true" : "false") +
         "\n"
         "  links:\n"
         "    - {length: 10.0, mass_per_length: 1.2, flexural_rigidity: 14000.0, modes: 4}\n"
         "control: {type: prescribed}\n"
         "trajectory:\n"
         "  start_theta: [0.0]\n"
         "  segments:\n"
         "    - {type: spin_up, rate: [" +
         std::to_string(rate) +
         "], duration: 15.0}\n"
         "simulation: {duration: 20.0, output_step: 0.005, rtol: 1.0e-10, atol: 1.0e-12}\n";
}

// The hub's rate and acceleration of the spin-up (Kane et al. 1987, eq. 57).
void spinUp(double rate, double t, double& speed, double& acceleration) {
  const double period = kSpinUpTime;
  if (t >= period) {
    speed = rate;
    acceleration = 0.0;
    return;
  }
  const double phase = 2.0 * std::numbers::pi * t / period;
  speed = rate / period * (t - period / (2.0 * std::numbers::pi) * std::sin(phase));
  acceleration = rate / period * (1.0 - std::cos(phase));
}

// The reference: w(x, t) = sum_k c_k(t) (x/L)^(k+1), k = 1..terms, linear in w with the
// centrifugal stiffening (the first-order model of Kane et al. that keeps the foreshortening),
//   M c'' + (K + theta'^2 (K_G - M)) c = -theta'' b,
// M = int rho p p^T, K = int EI p'' p''^T, K_G = int rho (L^2 - x^2)/2 p' p'^T, b = int rho x p;
// without the stiffening (K_G left out) it is the paper's model, whose elastic rows are exactly
// linear when the hub is prescribed: M d'' + (K - theta'^2 M) d = -theta'' int rho x phi.
// Returns the coefficients c(t) at every output step (one row each).
Eigen::MatrixXd referenceCoefficients(double rate, int terms, bool stiffening) {
  const testing::PolynomialCantilever beam =
      testing::polynomialCantilever(terms, kLength, kDensity, kStiffness);
  const Eigen::MatrixXd& mass = beam.mass;
  const Eigen::MatrixXd& stiffness = beam.stiffness;
  const Eigen::MatrixXd geometric =
      stiffening ? beam.geometric : Eigen::MatrixXd::Zero(terms, terms).eval();
  const Eigen::VectorXd& load = beam.load;
  const Eigen::LLT<Eigen::MatrixXd> factor(mass);
  const auto derivative = [&](double t, const Eigen::VectorXd& state) {
    double speed = 0, acceleration = 0;
    spinUp(rate, t, speed, acceleration);
    const Eigen::VectorXd c = state.head(terms), dc = state.tail(terms);
    Eigen::VectorXd out(2 * Eigen::Index{terms});
    out.head(terms) = dc;
    out.tail(terms) =
        factor.solve(-(stiffness + speed * speed * (geometric - mass)) * c - acceleration * load);
    return out;
  };
  const int substeps = 10;
  const double h = kOutputStep / substeps;
  const auto rows = static_cast<Eigen::Index>(std::lround(kDuration / kOutputStep)) + 1;
  Eigen::MatrixXd coefficients(rows, terms);
  Eigen::VectorXd state = Eigen::VectorXd::Zero(2 * Eigen::Index{terms});
  for (Eigen::Index row = 0; row < rows; ++row) {
    coefficients.row(row) = state.head(terms).transpose();
    for (int s = 0; s < substeps; ++s) {
      const double t = static_cast<double>(row) * kOutputStep + s * h;
      const Eigen::VectorXd k1 = derivative(t, state);
      const Eigen::VectorXd k2 = derivative(t + h / 2, state + h / 2 * k1);
      const Eigen::VectorXd k3 = derivative(t + h / 2, state + h / 2 * k2);
      const Eigen::VectorXd k4 = derivative(t + h, state + h * k3);
      state += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  return coefficients;
}

// The reference's tip deflection w(L, t): every (x/L)^(k+1) is 1 at the tip.
Eigen::VectorXd referenceTipDeflection(double rate, int terms, bool stiffening = true) {
  return referenceCoefficients(rate, terms, stiffening).rowwise().sum();
}

class SpinUp : public ::testing::TestWithParam<double> {};

TEST_P(SpinUp, WithStiffeningTheTipStaysBoundedAndFollowsTheIndependentReference) {
  const double rate = GetParam();
  const Result result = runScenario(parseScenario(spinUpScenario(rate, true), "spin_up.yaml"));
  ASSERT_TRUE(result.summary.complete);
  const Eigen::VectorXd reference = referenceTipDeflection(rate, 8);
  ASSERT_EQ(result.rows(), reference.size());
  const double peak = reference.cwiseAbs().maxCoeff();
  double largest_difference = 0.0;
  const Eigen::VectorXd deflection = result.columnValues("tip_deflection_1");
  for (long row = 0; row < result.rows(); ++row) {
    largest_difference = std::max(largest_difference, std::abs(deflection(row) - reference(row)));
  }
  EXPECT_LT(peak, 0.1 * kLength) << "bounded: a small deflection of the 10 m beam";
  EXPECT_GT(peak, 0.1) << "the manoeuvre does bend the beam";
  // The reference is linear in w; flexarm keeps the foreshortening exactly: they differ at second
  // order in w / L, a few per cent of the peak at most.
  EXPECT_LT(largest_difference, 0.03 * peak) << "peak " << peak;
}

TEST_P(SpinUp, TheBeamsEnergyChangesByTheWorkOfTheDrivingTorque) {
  const double rate = GetParam();
  const Scenario scenario = parseScenario(spinUpScenario(rate, true), "spin_up.yaml");
  const Result result = runScenario(scenario);
  ASSERT_TRUE(result.summary.complete);
  const Model model = Model::build(scenario.arm);
  Workspace ws(model);
  const Result::Rows coordinates = result.q();
  const Result::Rows rates = result.v();
  const Eigen::VectorXd torque = result.columnValues("torque_1");
  const auto energy = [&](long row) {
    const Eigen::VectorXd q = coordinates.row(row).transpose(), v = rates.row(row).transpose();
    return kineticEnergy(model, ws, q, v) + elasticEnergy(model, q);
  };
  // The work of the hub torque, int tau theta' dt, by Simpson's rule on the output rows.
  const auto power = [&](long row) { return torque(row) * rates(row, 0); };
  double work = 0.0;
  double largest_error = 0.0;
  for (long row = 2; row < result.rows(); row += 2) {
    work += kOutputStep / 3.0 * (power(row - 2) + 4.0 * power(row - 1) + power(row));
    largest_error = std::max(largest_error, std::abs(energy(row) - energy(0) - work));
  }
  EXPECT_GT(work, 0.0);
  EXPECT_LT(largest_error, 1e-6 * work) << "work " << work;
}

TEST_P(SpinUp, WithoutStiffeningTheBeamIsNotHeldAboveItsFirstFrequency) {
  // The paper's model: the centrifugal load softens the bent beam and nothing stiffens it, so
  // above the first frequency (3.8 rad/s) the deflection grows far beyond the stiffened beam's.
  const double rate = GetParam();
  const Result result = runScenario(parseScenario(spinUpScenario(rate, false), "spin_up.yaml"));
  const double peak = referenceTipDeflection(rate, 8).cwiseAbs().maxCoeff();
  const double unstiffened = result.columnValues("tip_deflection_1").cwiseAbs().maxCoeff();
  EXPECT_TRUE(!result.summary.complete || unstiffened > 3.0 * peak)
      << "peak without stiffening " << unstiffened << ", with " << peak;
}

INSTANTIATE_TEST_SUITE_P(KaneRyanBanerjee, SpinUp, ::testing::Values(4.0, 10.0));

TEST(SpinUpWithoutStiffening, TheHubRatePassesTheFirstFrequencyAfterAbout12sAtOmega4) {
  // docs/model.md: the first frequency of the beam is 3.80 rad/s, and at Omega_s = 4 the hub
  // rate passes it after about 12 s (from when on the paper's model diverges).
  const Scenario scenario = parseScenario(spinUpScenario(4.0, false), "spin_up.yaml");
  const Model model = Model::build(scenario.arm);
  Workspace ws(model);
  const double first = clampedFrequencies(model, ws, Eigen::VectorXd::Zero(1))(0);
  EXPECT_NEAR(first, 3.80, 0.005);
  double low = 0.0, high = kSpinUpTime;
  for (int k = 0; k < 60; ++k) {
    double speed = 0, acceleration = 0;
    spinUp(4.0, 0.5 * (low + high), speed, acceleration);
    (speed < first ? low : high) = 0.5 * (low + high);
  }
  EXPECT_NEAR(low, 12.0, 0.5);
}

struct Divergence {
  double rate;          // Omega_s, rad/s
  double documented_s;  // when docs/model.md and docs/studies.md say the run stops
};

class SpinUpWithoutStiffening : public ::testing::TestWithParam<Divergence> {};

TEST_P(SpinUpWithoutStiffening, StopsWhenTheLinearTheorysTipDeflectionPassesTheLinksLength) {
  // The run stops as diverged at the first output row where the tip deflection phi(L)^T d
  // exceeds the link's length (docs/model.md, "Validity"): the row where the reference's tip
  // does, and the time the documentation gives.
  const auto [rate, documented] = GetParam();
  const Result result = runScenario(parseScenario(spinUpScenario(rate, false), "spin_up.yaml"));
  ASSERT_FALSE(result.summary.complete);
  EXPECT_FALSE(result.summary.within_model);
  const Eigen::VectorXd tip = referenceTipDeflection(rate, 8, false);
  Eigen::Index row = 0;
  while (row < tip.size() && std::abs(tip(row)) <= kLength) {
    ++row;
  }
  ASSERT_LT(row, tip.size()) << "the reference does not diverge";
  const double predicted = static_cast<double>(row) * kOutputStep;
  EXPECT_NEAR(result.summary.time_reached, predicted, 1.5 * kOutputStep);
  // To the tenth of a second the documentation prints.
  EXPECT_NEAR(result.summary.time_reached, documented, 0.05) << result.summary.message;
}

INSTANTIATE_TEST_SUITE_P(KaneRyanBanerjee, SpinUpWithoutStiffening,
                         ::testing::Values(Divergence{4.0, 13.4}, Divergence{6.0, 9.2},
                                           Divergence{10.0, 7.1}));

// The study's runs (scenarios/spin_up.yaml, study 12) at a hub rate Omega_s.
Result studyRun(double rate, bool stiffening) {
  std::ostringstream rates;
  rates << "[" << rate << "]";
  return runScenario(loadScenario(std::string(FLEXARM_SOURCE_DIR) + "/scenarios/spin_up.yaml",
                                  {{"trajectory.segments[0].rate", rates.str()},
                                   {"arm.geometric_stiffening", stiffening ? "true" : "false"}}));
}

struct Peak {
  double rate;           // Omega_s, rad/s
  double documented_mm;  // docs/studies.md (and docs/model.md: 0.40 m at 4, 0.87 m at 10)
};

class SpinUpPeak : public ::testing::TestWithParam<Peak> {};

TEST_P(SpinUpPeak, TheStiffenedTipDeflectionPeaksWhereTheDocumentationSays) {
  // The reference comparison above is what makes the figure right; this holds the figure printed.
  const auto [rate, documented] = GetParam();
  const Result result = studyRun(rate, true);
  ASSERT_TRUE(result.summary.complete);
  const double peak = result.columnValues("tip_deflection_1").cwiseAbs().maxCoeff();
  EXPECT_NEAR(1000 * peak, documented, 0.5);
}

INSTANTIATE_TEST_SUITE_P(KaneRyanBanerjee, SpinUpPeak,
                         ::testing::Values(Peak{2.0, 207}, Peak{4.0, 401}, Peak{6.0, 576},
                                           Peak{10.0, 866}));

TEST(SpinUpBelowTheFirstFrequency, ThePapersModelPeaks11PercentAboveTheStiffenedBeam) {
  // docs/studies.md: at 2 rad/s, below the first frequency, the paper's model stays bounded but
  // its peak is 11 % high, the centrifugal softening without the stiffening; the linear
  // references with and without the stiffening differ alike.
  const double stiffened =
      studyRun(2.0, true).columnValues("tip_deflection_1").cwiseAbs().maxCoeff();
  const Result paper = studyRun(2.0, false);
  ASSERT_TRUE(paper.summary.complete);
  const double unstiffened = paper.columnValues("tip_deflection_1").cwiseAbs().maxCoeff();
  const double excess = unstiffened / stiffened - 1;
  EXPECT_GE(excess, 0.105);
  EXPECT_LT(excess, 0.115);
  const double reference_excess = referenceTipDeflection(2.0, 8, false).cwiseAbs().maxCoeff() /
                                      referenceTipDeflection(2.0, 8, true).cwiseAbs().maxCoeff() -
                                  1;
  EXPECT_NEAR(reference_excess, excess, 0.01);
}

}  // namespace
}  // namespace flexarm
