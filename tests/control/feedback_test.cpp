// The laws beyond joint PD: deflection feedback and full-state feedback with its LQR design. Each
// law is its formula; the Riccati solution is optimal (no other gain near it costs less, the cost
// of a gain computed independently by its Lyapunov equation); deflection feedback damps the first
// mode along the paper's path, and the simulated response rings and decays as its modes predict.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "flexarm/control/controller.hpp"
#include "flexarm/control/lqr.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/simulate/simulator.hpp"
#include "flexarm/trajectory/path_inverse_kinematics.hpp"
#include "support/paper_task.hpp"
#include "support/test_arms.hpp"

namespace flexarm {
namespace {

const Eigen::Vector2d kP1(0.45102681179626236, -0.9020536235925247);  // tip at (0.9, 0), elbow up

TEST(PDDeflection, IsPdMinusTheTipDeflectionAndItsRateTimesTheirGains) {
  const Model model = Model::build(testing::paperArm(2));
  const HoldCommand command(kP1);
  PDDeflection controller(model, Eigen::Vector2d(200, 150), Eigen::Vector2d(10, 7),
                          Eigen::Vector2d(30, -20), Eigen::Vector2d(8, 5), command);
  Eigen::VectorXd q(6), v(6), torques(2);
  q << 0.4, 0.003, -0.001, -0.8, 0.002, 0.0004;
  v << 0.4, 0.05, 0.01, 0.1, -0.02, 0.03;
  controller.jointTorques(0.0, q, v, torques);
  for (int i = 0; i < 2; ++i) {
    const LinkModel& link = model.link(i);
    const int o = link.coordinate_offset;
    const double u = link.tip_shape.dot(q.segment(o + 1, 2));
    const double u_rate = link.tip_shape.dot(v.segment(o + 1, 2));
    const double kp = i == 0 ? 200 : 150, kd = i == 0 ? 10 : 7;
    const double ku = i == 0 ? 30 : -20, kv = i == 0 ? 8 : 5;
    EXPECT_NEAR(torques(i), kp * (kP1(i) - q(o)) - kd * v(o) - ku * u - kv * u_rate, 1e-12);
  }
}

TEST(StateFeedback, IsMinusKTimesTheStateErrorWithTheCommandsHubAngles) {
  const Model model = Model::build(testing::paperArm(2));
  const HoldCommand command(kP1);
  Eigen::MatrixXd gain(2, 12);
  for (Eigen::Index r = 0; r < 2; ++r) {
    for (Eigen::Index c = 0; c < 12; ++c) {
      gain(r, c) = std::sin(1.0 + r + 0.3 * c) * (1.0 + c);
    }
  }
  Eigen::VectorXd reference = Eigen::VectorXd::LinSpaced(12, -0.01, 0.02);
  const Eigen::Vector2d held(0.7, -0.2);
  StateFeedback controller(model, gain, reference, held, &command);
  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(6, 0.1, 0.6);
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(6, -1.0, 1.0);
  Eigen::VectorXd torques(2);
  controller.jointTorques(0.0, q, v, torques);
  Eigen::VectorXd expected_reference = reference;
  expected_reference(0) = kP1(0);  // the command's hub angles and (zero) rates replace x_ref's
  expected_reference(3) = kP1(1);
  expected_reference(6) = 0.0;
  expected_reference(9) = 0.0;
  Eigen::VectorXd state(12);
  state << q, v;
  const Eigen::Vector2d expected = held - gain * (state - expected_reference);
  EXPECT_LT((torques - expected).norm(), 1e-12);
}

// The cost x0^T P_K x0 of a stabilising gain K on x' = A x + B u, u = -K x: P_K solves the
// Lyapunov equation (A - B K)^T P + P (A - B K) + Q + K^T R K = 0, solved here as one linear
// system in the entries of P (Kronecker products), independently of the Riccati solver.
double costOfGain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                  const Eigen::MatrixXd& R, const Eigen::MatrixXd& K, const Eigen::VectorXd& x0) {
  const Eigen::Index m = A.rows();
  const Eigen::MatrixXd closed = A - B * K;
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(m, m);
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(m * m, m * m);
  // vec(A_c^T P + P A_c) = (I (x) A_c^T + A_c^T (x) I) vec(P), column-major vec.
  for (Eigen::Index i = 0; i < m; ++i) {
    for (Eigen::Index j = 0; j < m; ++j) {
      system.block(i * m, j * m, m, m) += identity(i, j) * closed.transpose();
      system.block(i * m, j * m, m, m) += closed(j, i) * identity;
    }
  }
  const Eigen::MatrixXd right = -(Q + K.transpose() * R * K);
  const Eigen::VectorXd p =
      system.partialPivLu().solve(Eigen::Map<const Eigen::VectorXd>(right.data(), m * m));
  const Eigen::Map<const Eigen::MatrixXd> P(p.data(), m, m);
  return x0.dot(P * x0);
}

TEST(Lqr, TheRiccatiGainStabilisesAndNoNearbyGainCostsLess) {
  const Model model = Model::build(testing::paperArm(2));
  LqrWeights weights;
  weights.theta = Eigen::Vector2d(1e4, 1e4);
  weights.tip_deflection = Eigen::Vector2d(1e6, 1e6);
  weights.dtheta = Eigen::Vector2d(10, 10);
  weights.modal = 1.0;
  weights.torque = Eigen::Vector2d(1.0, 1.0);
  const LqrDesign design = designLqr(model, kP1, weights);
  // P's condition number is about 5e9 here: a relative residual of a few 1e-10 is round-off
  // (SciPy's solve_continuous_are reaches 9e-11 on the same matrices; python/tests compare K).
  EXPECT_LT(design.riccati.residual, 1e-9);
  const Eigen::MatrixXd closed = design.A - design.B * design.gain;
  const Eigen::VectorXcd eigenvalues = closed.eigenvalues();
  EXPECT_LT(eigenvalues.real().maxCoeff(), 0.0);
  // The cost of the gain by Lyapunov equals x0^T P x0, and perturbing the gain in any of a few
  // directions raises it (second order: the gain is a minimum).
  const Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(12, 0.01, -0.02);
  const double optimal = costOfGain(design.A, design.B, design.Q, design.R, design.gain, x0);
  EXPECT_NEAR(optimal, x0.dot(design.riccati.P * x0), 1e-8 * std::abs(optimal));
  for (int direction = 0; direction < 4; ++direction) {
    Eigen::MatrixXd change(2, 12);
    for (Eigen::Index r = 0; r < 2; ++r) {
      for (Eigen::Index c = 0; c < 12; ++c) {
        change(r, c) = std::cos(0.7 * (direction + 1) * (r + 1) + 0.37 * c);
      }
    }
    change *= 1e-3 * design.gain.norm() / change.norm();
    for (double sign : {-1.0, 1.0}) {
      const double cost =
          costOfGain(design.A, design.B, design.Q, design.R, design.gain + sign * change, x0);
      EXPECT_GT(cost, optimal) << "direction " << direction;
    }
  }
}

TEST(DeflectionFeedback, RaisesTheFirstModesDampingAllAlongThePapersPath) {
  const Model model = Model::build(testing::paperArm(2));
  Workspace workspace(model);
  const trajectory::PathInverseKinematics path = testing::paperPath();
  ControllerSettings pd;
  pd.kp = Eigen::Vector2d(200, 200);
  pd.kd = Eigen::Vector2d(10, 10);
  ControllerSettings with_deflection = pd;
  with_deflection.law = ControlLaw::kPdDeflection;
  with_deflection.deflection_gain = Eigen::Vector2d::Zero();
  with_deflection.deflection_rate_gain = Eigen::Vector2d(8, 8);
  // docs/control.md: K_v = 8 multiplies the first mode's damping by 5.7 to 6.2 along the whole
  // path, every 10 ms of its 3 s.
  double smallest_gain = 1e9, largest_gain = 0.0;
  for (int step = 0; step <= 300; ++step) {
    const double t = 0.01 * step;
    const Eigen::VectorXd theta = path.at(t).theta;
    const ModalAnalysis plain =
        feedbackModes(model, workspace, theta, linearFeedback(model, pd, theta));
    const ModalAnalysis damped =
        feedbackModes(model, workspace, theta, linearFeedback(model, with_deflection, theta));
    ASSERT_FALSE(plain.modes.empty());
    ASSERT_FALSE(damped.modes.empty());
    // Stable, and the first mode at least three times as damped as under PD alone.
    EXPECT_TRUE(damped.real_eigenvalues.empty() ||
                *std::max_element(damped.real_eigenvalues.begin(), damped.real_eigenvalues.end()) <
                    0.0);
    for (const Mode& mode : damped.modes) {
      EXPECT_GT(mode.damping_ratio, 0.0) << "t = " << t;
    }
    const double gain = damped.modes.front().damping_ratio / plain.modes.front().damping_ratio;
    smallest_gain = std::min(smallest_gain, gain);
    largest_gain = std::max(largest_gain, gain);
  }
  // 5.7 and 6.2 to the two digits the documentation prints.
  EXPECT_GE(smallest_gain, 5.65);
  EXPECT_LT(smallest_gain, 5.75);
  EXPECT_GE(largest_gain, 6.15);
  EXPECT_LT(largest_gain, 6.25);
}

TEST(DeflectionFeedback, IsStableAtTheStartOfThePathWithARateGainOf12AndUnstableWith20) {
  // Neither gain is collocated with its torque, so the damping it adds has a limit
  // (docs/control.md): past it a closed-loop eigenvalue crosses into the right half-plane.
  const Model model = Model::build(testing::paperArm(2));
  Workspace workspace(model);
  const auto largestRealPart = [&](double rate_gain) {
    ControllerSettings settings;
    settings.law = ControlLaw::kPdDeflection;
    settings.kp = Eigen::Vector2d(200, 200);
    settings.kd = Eigen::Vector2d(10, 10);
    settings.deflection_gain = Eigen::Vector2d::Zero();
    settings.deflection_rate_gain = Eigen::Vector2d::Constant(rate_gain);
    const ModalAnalysis analysis =
        feedbackModes(model, workspace, kP1, linearFeedback(model, settings, kP1));
    double largest = -INFINITY;
    for (const Mode& mode : analysis.modes) {
      largest = std::max(largest, mode.eigenvalue.real());
    }
    for (const double eigenvalue : analysis.real_eigenvalues) {
      largest = std::max(largest, eigenvalue);
    }
    return largest;
  };
  EXPECT_LT(largestRealPart(12.0), 0.0);
  EXPECT_GT(largestRealPart(20.0), 0.0);
}

// Keeps q of every row.
class Positions final : public SampleSink {
 public:
  void record(double t, const Eigen::VectorXd& q, const Eigen::VectorXd&,
              const Eigen::VectorXd&) override {
    times.push_back(t);
    rows.push_back(q);
  }
  std::vector<double> times;
  std::vector<Eigen::VectorXd> rows;
};

TEST(DeflectionFeedback, TheSimulatedResponseIsItsFirstModesFreeMotion) {
  // Started in the first mode (the real part of its state-space eigenvector, small), the
  // simulated arm moves as Re(v e^{lambda t}): it rings at the mode's frequency and decays at its
  // damping.
  const Model model = Model::build(testing::paperArm(2));
  Workspace workspace(model);
  ControllerSettings settings;
  settings.law = ControlLaw::kPdDeflection;
  settings.kp = Eigen::Vector2d(200, 200);
  settings.kd = Eigen::Vector2d(10, 10);
  settings.deflection_gain = Eigen::Vector2d::Zero();
  settings.deflection_rate_gain = Eigen::Vector2d(8, 8);
  const ModalAnalysis modes =
      feedbackModes(model, workspace, kP1, linearFeedback(model, settings, kP1), true);
  const Mode& first = modes.modes.front();
  const int n = model.coordinateCount();
  const double epsilon = 1e-4 / first.vector.head(n).cwiseAbs().maxCoeff();
  const HoldCommand command(kP1);
  const auto controller = makeController(model, settings, command);
  const Eigen::VectorXd q0 = modes.equilibrium + epsilon * first.vector.head(n).real();
  const Eigen::VectorXd v0 = epsilon * first.vector.tail(n).real();
  SimulationSettings simulation;
  simulation.duration = 2.0;
  simulation.output_step = 1e-3;
  simulation.rtol = 1e-10;
  simulation.atol = 1e-13;
  Positions rows;
  ASSERT_TRUE(simulate(model, *controller, q0, v0, simulation, rows).complete);
  double worst = 0.0;
  for (std::size_t k = 0; k < rows.times.size(); ++k) {
    const std::complex<double> growth = std::exp(first.eigenvalue * rows.times[k]);
    const Eigen::VectorXd predicted =
        modes.equilibrium + epsilon * (first.vector.head(n) * growth).real();
    // Relative to the mode's envelope at that time (1e-4 rad at the start).
    worst = std::max(worst,
                     (rows.rows[k] - predicted).cwiseAbs().maxCoeff() / (1e-4 * std::abs(growth)));
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(first.damping_ratio, 0.09);  // the damping it predicts, 10 %: not PD's 1.9 %
}

}  // namespace
}  // namespace flexarm
