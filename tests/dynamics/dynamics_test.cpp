// The equations of motion against independent formulations of the same quantities: the
// closed-form rigid two-link arm, Lagrange's equations through finite differences of the mass
// matrix, kinetic energy integrated point by point from the kinematics, the payload terms of
// eq. 10, and gradients of the potential energies.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "flexarm/dynamics/dynamics.hpp"
#include "support/test_arms.hpp"

namespace flexarm {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// A random but reproducible state with deflections of realistic size (centimetres).
struct State {
  VectorXd q, v, a;
};
State randomState(const Model& model, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> angle(-2.0, 2.0);
  std::uniform_real_distribution<double> deflection(-0.02, 0.02);
  const int n = model.coordinateCount();
  State s{VectorXd(n), VectorXd(n), VectorXd(n)};
  for (const LinkModel& link : model.links()) {
    const int o = link.coordinate_offset;
    s.q(o) = angle(generator);
    s.v(o) = angle(generator);
    s.a(o) = angle(generator);
    for (int j = 1; j <= link.modes; ++j) {
      s.q(o + j) = deflection(generator);
      s.v(o + j) = 10.0 * deflection(generator);
      s.a(o + j) = 100.0 * deflection(generator);
    }
  }
  return s;
}

MatrixXd massMatrixAt(const Model& model, Workspace& ws, const VectorXd& q) {
  massMatrix(model, ws, q);
  return ws.mass_matrix;
}

TEST(RigidTwoLink, MatchesTheClosedFormEquations) {
  // Uniform rods m1, m2 with hubs J1, J2 (J2 turning with theta1 + theta2) and a payload mp, Jp.
  ArmParameters parameters;
  parameters.links = {{.length = 0.9, .mass_per_length = 2.0, .modes = 0, .hub_inertia = 0.03},
                      {.length = 0.6, .mass_per_length = 1.5, .modes = 0, .hub_inertia = 0.011}};
  parameters.payload = {.mass = 0.4, .inertia = 0.007};
  parameters.gravity = 9.81;
  const Model model = Model::build(parameters);
  Workspace ws(model);
  const double l1 = 0.9, l2 = 0.6, m1 = 1.8, m2 = 0.9, j1 = 0.03, j2 = 0.011, mp = 0.4, jp = 0.007;
  const double g = 9.81;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const State s = randomState(model, seed);
    const double t1 = s.q(0), t2 = s.q(1), w1 = s.v(0), w2 = s.v(1);
    const double c2 = std::cos(t2), s2 = std::sin(t2);
    MatrixXd expected(2, 2);
    expected(0, 0) = m1 * l1 * l1 / 3 + j1 + m2 * (l1 * l1 + l2 * l2 / 3 + l1 * l2 * c2) + j2 +
                     mp * (l1 * l1 + l2 * l2 + 2 * l1 * l2 * c2) + jp;
    expected(0, 1) =
        m2 * (l2 * l2 / 3 + l1 * l2 * c2 / 2) + j2 + mp * (l2 * l2 + l1 * l2 * c2) + jp;
    expected(1, 0) = expected(0, 1);
    expected(1, 1) = m2 * l2 * l2 / 3 + j2 + mp * l2 * l2 + jp;
    const double k = (m2 / 2 + mp) * l1 * l2 * s2;
    const VectorXd coriolis = (VectorXd(2) << -k * (2 * w1 * w2 + w2 * w2), k * w1 * w1).finished();
    const double c1 = std::cos(t1), c12 = std::cos(t1 + t2);
    const VectorXd gravity =
        (VectorXd(2) << g * ((m1 / 2 + m2 + mp) * l1 * c1 + (m2 / 2 + mp) * l2 * c12),
         g * (m2 / 2 + mp) * l2 * c12)
            .finished();

    EXPECT_LT((massMatrixAt(model, ws, s.q) - expected).norm(), 1e-12);
    velocityProducts(model, ws, s.q, s.v);
    EXPECT_LT((ws.generalized_forces - coriolis).norm(), 1e-12);
    gravityForces(model, ws, s.q);
    EXPECT_LT((ws.generalized_forces - gravity).norm(), 1e-12);
  }
}

class FlexibleArms : public ::testing::TestWithParam<int> {
 protected:
  static ArmParameters parameters(int which) {
    switch (which) {
      case 0:
        return testing::paperArm(2, 0.1);
      case 1:
        return testing::irregularArm(2, 3);
      case 2:
        return testing::irregularArm(4, 1);
      case 3:
        return testing::mixedChainArm();
      case 4:
        return testing::loadedArm(false);
      default:
        return testing::loadedArm(true);
    }
  }
  // The stiffened arm's points also move back along their link by the foreshortening.
  static bool stiffened(int which) { return which == 5; }
};

TEST_P(FlexibleArms, MassMatrixIsSymmetricPositiveDefinite) {
  const Model model = Model::build(parameters(GetParam()));
  Workspace ws(model);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const MatrixXd m = massMatrixAt(model, ws, randomState(model, seed).q);
    EXPECT_EQ((m - m.transpose()).norm(), 0.0);
    Eigen::LLT<MatrixXd> factor(m);
    EXPECT_EQ(factor.info(), Eigen::Success);
  }
}

TEST_P(FlexibleArms, KineticEnergyIsHalfTheMassMatrixQuadraticForm) {
  const Model model = Model::build(parameters(GetParam()));
  Workspace ws(model);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const State s = randomState(model, seed);
    const MatrixXd m = massMatrixAt(model, ws, s.q);
    const double quadratic = 0.5 * s.v.dot(m * s.v);
    EXPECT_NEAR(kineticEnergy(model, ws, s.q, s.v), quadratic, 1e-13 * quadratic);
  }
}

// Kinetic energy integrated over each link from point positions alone: an independent
// derivation of the mass matrix (eq. 1 and 10a) from the kinematics of the interface's
// conventions, with velocities by central differences along v.
// With `foreshortened`, each point also moves back along the link by 1/2 int_0^x (w')^2, the
// second-order axial shortening of an inextensible beam, integrated here by the midpoint rule on a
// grid 16 times finer.
double kineticEnergyFromPoints(const Model& model, const VectorXd& q, const VectorXd& v,
                               bool foreshortened = false, int samples = 400) {
  auto points = [&](const VectorXd& config, std::vector<Eigen::Vector2d>& out,
                    std::vector<double>& angles) {
    out.clear();
    angles.clear();
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();
    double alpha = 0.0;
    double previous_slope = 0.0;
    for (const LinkModel& link : model.links()) {
      const int o = link.coordinate_offset;
      alpha += previous_slope + config(o);
      const Eigen::Vector2d axis(std::cos(alpha), std::sin(alpha));
      const Eigen::Vector2d normal(-axis.y(), axis.x());
      angles.push_back(alpha);
      const double length = link.parameters.length;
      const auto slopeAt = [&](double x) {
        double slope = 0.0;
        for (int j = 0; j < link.modes; ++j) {
          slope += link.shapes[static_cast<std::size_t>(j)].evaluate(x).slope * config(o + 1 + j);
        }
        return slope;
      };
      double shortening = 0.0;  // 1/2 int_0^x (w')^2 up to the current point
      double reached = 0.0;
      const auto shortenTo = [&](double x) {
        const int fine = 16;
        const double step = (x - reached) / fine;
        for (int f = 0; f < fine && foreshortened; ++f) {
          const double slope = slopeAt(reached + (f + 0.5) * step);
          shortening += 0.5 * slope * slope * step;
        }
        reached = x;
      };
      double tip_u = 0.0, tip_slope = 0.0, tip_shortening = 0.0;
      for (int k = 0; k <= samples; ++k) {
        const double x = k < samples ? (k + 0.5) * length / samples : length;
        double u = 0.0;
        for (int j = 0; j < link.modes; ++j) {
          u += link.shapes[static_cast<std::size_t>(j)].evaluate(x).value * config(o + 1 + j);
        }
        shortenTo(x);
        out.push_back(origin + (x - shortening) * axis + u * normal);
        if (k == samples) {
          tip_u = u;
          tip_slope = slopeAt(x);
          tip_shortening = shortening;
        }
      }
      origin = origin + (length - tip_shortening) * axis + tip_u * normal;
      previous_slope = tip_slope;
      angles.push_back(alpha + tip_slope);  // tip tangent
    }
  };
  const double h = 1e-6;
  std::vector<Eigen::Vector2d> plus, minus;
  std::vector<double> angles_plus, angles_minus;
  points(q + h * v, plus, angles_plus);
  points(q - h * v, minus, angles_minus);
  double energy = 0.0;
  std::size_t point = 0;
  for (int i = 0; i < model.linkCount(); ++i) {
    const LinkModel& link = model.link(i);
    const double dx = link.parameters.length / samples;
    for (int k = 0; k < samples; ++k, ++point) {
      const Eigen::Vector2d velocity = (plus[point] - minus[point]) / (2 * h);
      energy += 0.5 * link.parameters.mass_per_length * dx * velocity.squaredNorm();
    }
    const Eigen::Vector2d tip_velocity = (plus[point] - minus[point]) / (2 * h);
    ++point;
    const double hub_rate = (angles_plus[2 * i] - angles_minus[2 * i]) / (2 * h);
    energy += 0.5 * link.parameters.hub_inertia * hub_rate * hub_rate;
    // The tip load: the link's own tip mass, and the payload on the last link.
    const double tip_rate = (angles_plus[2 * i + 1] - angles_minus[2 * i + 1]) / (2 * h);
    const bool last = i + 1 == model.linkCount();
    const double tip_mass = link.parameters.tip_mass + (last ? model.payload().mass : 0.0);
    const double tip_inertia = link.parameters.tip_inertia + (last ? model.payload().inertia : 0.0);
    energy += 0.5 * tip_mass * tip_velocity.squaredNorm() + 0.5 * tip_inertia * tip_rate * tip_rate;
  }
  return energy;
}

TEST_P(FlexibleArms, KineticEnergyAgreesWithPointwiseIntegrationOfTheKinematics) {
  const Model model = Model::build(parameters(GetParam()));
  Workspace ws(model);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const State s = randomState(model, seed);
    const double expected = kineticEnergyFromPoints(model, s.q, s.v, stiffened(GetParam()));
    // The midpoint rule with 400 panels is accurate to ~1e-6 relative on these integrands.
    EXPECT_NEAR(kineticEnergy(model, ws, s.q, s.v), expected, 2e-6 * expected) << "seed " << seed;
  }
}

TEST_P(FlexibleArms, VelocityProductsAreTheChristoffelTermsOfTheMassMatrix) {
  // Lagrange: h_i = sum_jk (dM_ij/dq_k - 1/2 dM_jk/dq_i) v_j v_k, with dM/dq by central
  // differences.
  const Model model = Model::build(parameters(GetParam()));
  Workspace ws(model);
  const int n = model.coordinateCount();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const State s = randomState(model, seed);
    std::vector<MatrixXd> derivative(static_cast<std::size_t>(n));
    const double h = 1e-6;
    for (int k = 0; k < n; ++k) {
      VectorXd plus = s.q, minus = s.q;
      plus(k) += h;
      minus(k) -= h;
      derivative[static_cast<std::size_t>(k)] =
          (massMatrixAt(model, ws, plus) - massMatrixAt(model, ws, minus)) / (2 * h);
    }
    VectorXd expected = VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < n; ++k) {
        expected(i) += (derivative[static_cast<std::size_t>(k)].row(i).dot(s.v)) * s.v(k);
        expected(i) -=
            0.5 * s.v.dot(derivative[static_cast<std::size_t>(i)] * s.v) * (k == 0 ? 1.0 : 0.0);
      }
    }
    velocityProducts(model, ws, s.q, s.v);
    EXPECT_LT((ws.generalized_forces - expected).norm(), 1e-7 * (1.0 + expected.norm()))
        << "seed " << seed << "\n"
        << ws.generalized_forces.transpose() << "\n"
        << expected.transpose();
  }
}

TEST_P(FlexibleArms, GravityForcesAreTheGradientOfTheGravityPotential) {
  const Model model = Model::build(parameters(GetParam()));
  Workspace ws(model);
  const int n = model.coordinateCount();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const VectorXd q = randomState(model, seed).q;
    VectorXd expected(n);
    for (int k = 0; k < n; ++k) {
      const double h = 1e-6;
      VectorXd plus = q, minus = q;
      plus(k) += h;
      minus(k) -= h;
      expected(k) = (gravityEnergy(model, ws, plus) - gravityEnergy(model, ws, minus)) / (2 * h);
    }
    gravityForces(model, ws, q);
    EXPECT_LT((ws.generalized_forces - expected).norm(), 1e-7 * (1.0 + expected.norm()));
  }
}

TEST_P(FlexibleArms, ElasticForcesAreTheGradientOfTheStrainEnergy) {
  const Model model = Model::build(parameters(GetParam()));
  const int n = model.coordinateCount();
  const VectorXd q = randomState(model, 3).q;
  VectorXd expected(n);
  for (int k = 0; k < n; ++k) {
    const double h = 1e-7;
    VectorXd plus = q, minus = q;
    plus(k) += h;
    minus(k) -= h;
    expected(k) = (elasticEnergy(model, plus) - elasticEnergy(model, minus)) / (2 * h);
  }
  VectorXd forces(n);
  elasticForces(model, q, VectorXd::Zero(n), forces);
  EXPECT_LT((forces - expected).norm(), 1e-6 * (1.0 + expected.norm()));
}

TEST_P(FlexibleArms, ForwardDynamicsSolvesTheAssembledEquations) {
  // The O(N) articulated recursion against M^-1 (Q - h - g - K q - D v) from the composite-inertia
  // mass matrix and the Newton–Euler forces: two algorithms, one equation.
  ArmParameters p = parameters(GetParam());
  for (LinkParameters& link : p.links) {
    link.modal_damping = 0.03;
  }
  const Model model = Model::build(p);
  Workspace ws(model);
  const int n = model.coordinateCount();
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const State s = randomState(model, seed);
    const VectorXd applied = s.a * 3.0;  // arbitrary forces on every coordinate
    const MatrixXd m = massMatrixAt(model, ws, s.q);
    inverseDynamics(model, ws, s.q, s.v, VectorXd::Zero(n));
    const VectorXd free_forces = ws.generalized_forces;
    const VectorXd expected = m.llt().solve(applied - free_forces);
    forwardDynamics(model, ws, s.q, s.v, applied);
    EXPECT_LT((ws.accelerations - expected).norm(), 1e-10 * (1.0 + expected.norm()));
    // And inverse dynamics of that acceleration gives back the applied forces.
    const VectorXd acceleration = ws.accelerations;
    inverseDynamics(model, ws, s.q, s.v, acceleration);
    EXPECT_LT((ws.generalized_forces - applied).norm(), 1e-9 * (1.0 + applied.norm()));
  }
}

TEST_P(FlexibleArms, TipJacobianAgreesWithFiniteDifferences) {
  const Model model = Model::build(parameters(GetParam()));
  Workspace ws(model);
  const int n = model.coordinateCount();
  const VectorXd q = randomState(model, 7).q;
  tipJacobian(model, ws, q);
  for (int k = 0; k < n; ++k) {
    const double h = 1e-6;
    VectorXd plus = q, minus = q;
    plus(k) += h;
    minus(k) -= h;
    const Eigen::Vector2d column =
        (tipPosition(model, ws, plus) - tipPosition(model, ws, minus)) / (2 * h);
    EXPECT_LT((ws.tip_jacobian.col(k) - column).norm(), 1e-8) << "coordinate " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Arms, FlexibleArms, ::testing::Values(0, 1, 2, 3, 4, 5));

TEST(GeometricStiffening, OffItIsThePapersModelExactly) {
  ArmParameters parameters = testing::loadedArm(false);
  const Model off = Model::build(parameters);
  parameters.geometric_stiffening = true;
  const Model on = Model::build(parameters);
  Workspace ws_off(off), ws_on(on);
  // At zero deflection the foreshortening terms vanish with their gradients: the same equations.
  State s = randomState(off, 2);
  for (const LinkModel& link : off.links()) {
    s.q.segment(link.coordinate_offset + 1, link.modes).setZero();
    s.v.segment(link.coordinate_offset + 1, link.modes).setZero();
  }
  EXPECT_LT((massMatrixAt(off, ws_off, s.q) - massMatrixAt(on, ws_on, s.q)).norm(), 1e-14);
  velocityProducts(off, ws_off, s.q, s.v);
  const VectorXd h_off = ws_off.generalized_forces;
  velocityProducts(on, ws_on, s.q, s.v);
  EXPECT_LT((h_off - ws_on.generalized_forces).norm(), 1e-12 * (1.0 + h_off.norm()));
}

TEST(TipMass, OnTheLastLinkIsThePayload) {
  ArmParameters payload = testing::irregularArm(2, 3);
  ArmParameters tip = payload;
  tip.links.back().tip_mass = payload.payload.mass;
  tip.links.back().tip_inertia = payload.payload.inertia;
  tip.payload = {};
  const Model a = Model::build(payload);
  const Model b = Model::build(tip);
  Workspace wa(a), wb(b);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const State s = randomState(a, seed);
    EXPECT_LT((massMatrixAt(a, wa, s.q) - massMatrixAt(b, wb, s.q)).norm(), 1e-13);
    forwardDynamics(a, wa, s.q, s.v, s.a);
    const VectorXd qdd = wa.accelerations;
    forwardDynamics(b, wb, s.q, s.v, s.a);
    EXPECT_LT((qdd - wb.accelerations).norm(), 1e-11 * (1.0 + qdd.norm()));
    EXPECT_NEAR(gravityEnergy(a, wa, s.q), gravityEnergy(b, wb, s.q), 1e-13);
  }
}

TEST(Payload, AddsTheMassMatrixOfEquation10a) {
  // I_p = m_p J^T J + J_p b b^T, with J the tip Jacobian and b the gradient of the tip tangent's
  // angle (the payload's rotary inertia turns with it).
  ArmParameters with = testing::irregularArm(2, 3);
  ArmParameters without = with;
  without.payload = {};
  const Model loaded = Model::build(with);
  const Model bare = Model::build(without);
  Workspace ws_loaded(loaded), ws_bare(bare);
  const int n = loaded.coordinateCount();
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const VectorXd q = randomState(loaded, seed).q;
    tipJacobian(loaded, ws_loaded, q);
    const MatrixXd jacobian = ws_loaded.tip_jacobian;
    VectorXd b = VectorXd::Zero(n);
    for (const LinkModel& link : loaded.links()) {
      b(link.coordinate_offset) = 1.0;
      for (int j = 0; j < link.modes; ++j) {
        b(link.coordinate_offset + 1 + j) = link.tip_slope(j);
      }
    }
    const MatrixXd expected = with.payload.mass * jacobian.transpose() * jacobian +
                              with.payload.inertia * b * b.transpose();
    const MatrixXd difference = massMatrixAt(loaded, ws_loaded, q) - massMatrixAt(bare, ws_bare, q);
    EXPECT_LT((difference - expected).norm(), 1e-13);
  }
}

TEST(Kinematics, StraightArmConventions) {
  // theta_2 = 0 and no deflection: a straight arm along theta_1; theta_2 is measured from the tip
  // tangent of link 1, so a tip slope rotates link 2 with it.
  const Model model = Model::build(testing::paperArm(2));
  Workspace ws(model);
  VectorXd q = VectorXd::Zero(6);
  q(0) = 0.3;
  Eigen::Vector2d tip = tipPosition(model, ws, q);
  EXPECT_NEAR(tip.x(), std::cos(0.3), 1e-15);
  EXPECT_NEAR(tip.y(), std::sin(0.3), 1e-15);
  q(1) = 0.001;
  updateKinematics(model, ws, q);
  const double slope = model.link(0).tip_slope(0) * 0.001;
  EXPECT_NEAR(ws.links[1].absolute_angle, 0.3 + slope, 1e-15);
  VectorXd deflections(2);
  tipDeflections(model, q, deflections);
  EXPECT_NEAR(deflections(0), 0.002, 1e-12);  // |phi_1(L)| = 2
  EXPECT_EQ(deflections(1), 0.0);
}

TEST(TipAcceleration, IsTheSecondTimeDerivativeOfTheTipPosition) {
  // Along the motion q(t) = q + v t + a t^2 / 2, d^2 p / dt^2 at t = 0 by a central difference of
  // the tip position (step 1e-4 s, an error of order 1e-8 of the acceleration), for arms with
  // rigid and flexible links, tip masses, a payload and the foreshortened (stiffened) kinematics.
  ArmParameters stiffened = testing::irregularArm(2, 3);
  stiffened.geometric_stiffening = true;
  stiffened.links[0].tip_mass = 0.3;
  for (const ArmParameters& parameters :
       {testing::paperArm(2), testing::mixedChainArm(), stiffened}) {
    const Model model = Model::build(parameters);
    Workspace ws(model);
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const State s = randomState(model, seed);
      const auto at = [&](double t) {
        const VectorXd q = s.q + s.v * t + 0.5 * s.a * t * t;
        return tipPosition(model, ws, q);
      };
      constexpr double h = 1e-4;
      const Eigen::Vector2d difference = (at(h) - 2.0 * at(0.0) + at(-h)) / (h * h);
      const Eigen::Vector2d acceleration = tipAcceleration(model, ws, s.q, s.v, s.a);
      EXPECT_LT((acceleration - difference).norm(), 1e-5 * std::max(1.0, acceleration.norm()))
          << "seed " << seed << ": " << acceleration.transpose() << " against "
          << difference.transpose();
    }
  }
}

TEST(RootMoments, AreTheClampedFreeClosedFormEIPhiDoublePrimeAtTheRoot) {
  // phi_j(x) = cosh - cos - sigma (sinh - sin) of beta_j x has phi_j''(0) = 2 beta_j^2: the root
  // moment of d is EI sum_j 2 (lambda_j / L)^2 d_j, with the clamped-free roots lambda_j.
  const Model model = Model::build(testing::paperArm(3));
  const double roots[] = {1.8751040687119611, 4.6940911329741745, 7.8547574382376126};
  VectorXd q = VectorXd::Zero(model.coordinateCount());
  q << 0.2, 0.01, -0.004, 0.002, -0.5, 0.003, 0.001, -0.0007;
  VectorXd moments(2);
  rootMoments(model, q, moments);
  for (int i = 0; i < 2; ++i) {
    const LinkModel& link = model.link(i);
    double expected = 0.0;
    for (int j = 0; j < 3; ++j) {
      const double beta = roots[j] / link.parameters.length;
      expected += 2.0 * beta * beta * q(link.coordinate_offset + 1 + j);
    }
    expected *= link.parameters.flexural_rigidity;
    EXPECT_NEAR(moments(i), expected, 1e-10 * std::abs(expected)) << "link " << i + 1;
  }
}

TEST(PublicEntries, RefuseVectorsOfTheWrongSizeAndAnotherModelsWorkspace) {
  const Model model = Model::build(testing::paperArm(2));
  const Model other = Model::build(testing::paperArm(3));
  Workspace ws(model);
  Workspace wrong(other);
  const VectorXd q = VectorXd::Zero(model.coordinateCount());
  const VectorXd short_q = VectorXd::Zero(model.coordinateCount() - 1);
  EXPECT_THROW(forwardDynamics(model, ws, short_q, q, q), std::invalid_argument);
  EXPECT_THROW(forwardDynamics(model, ws, q, q, short_q), std::invalid_argument);
  EXPECT_THROW(massMatrix(model, wrong, q), std::invalid_argument);
  EXPECT_THROW(inverseDynamics(model, ws, q, short_q, q), std::invalid_argument);
  EXPECT_THROW((void)tipPosition(model, ws, short_q), std::invalid_argument);
  EXPECT_THROW((void)elasticEnergy(model, short_q), std::invalid_argument);
  try {
    massMatrix(model, ws, short_q);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "massMatrix: q has 5 entries, the model 6");
  }
  EXPECT_NO_THROW(forwardDynamics(model, ws, q, q, q));
}

}  // namespace
}  // namespace flexarm
