// A digital controller reads its sensors: once per sample, the named outputs of the arm's rows
// under the torques held since the last sample. A PD law written on measured angles and rates is
// the built-in PD sampled at the same rate.
#include "flexarm/control/digital_controller.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "flexarm/common/error.hpp"
#include "flexarm/simulate/simulator.hpp"
#include "support/recorded_rows.hpp"
#include "support/test_arms.hpp"

namespace flexarm {
namespace {

class MeasuredPd final : public DigitalController {
 public:
  MeasuredPd(const Model& model, double rate, Eigen::Vector2d target)
      : DigitalController(model, rate, {"theta_1", "theta_2", "dtheta_1", "dtheta_2"}),
        target_(std::move(target)) {}
  std::vector<double> times;

 protected:
  void step(double t, const Eigen::VectorXd& y, Eigen::Ref<Eigen::VectorXd> torques) override {
    times.push_back(t);
    torques(0) = 20.0 * (target_(0) - y(0)) - 2.0 * y(2);
    torques(1) = 15.0 * (target_(1) - y(1)) - 1.0 * y(3);
  }

 private:
  Eigen::Vector2d target_;
};

TEST(DigitalController, APdOnMeasuredAnglesIsTheSampledPdAndStepsOncePerSample) {
  // The paper's links with hubs of 0.05 kg m^2 (a sampled PD needs the inertia a real joint has:
  // on the bare links the hold makes it unstable even at 1 kHz).
  ArmParameters arm = testing::paperArm(2);
  for (LinkParameters& link : arm.links) {
    link.hub_inertia = 0.05;
  }
  const Model model = Model::build(arm);
  const Eigen::Vector2d target(0.4, -0.7);
  const HoldCommand hold(target);
  SimulationSettings settings;
  settings.duration = 0.5;
  settings.output_step = 1e-3;
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(6);
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(6);

  PD sampled(model, Eigen::Vector2d(20, 15), Eigen::Vector2d(2, 1), hold);
  sampled.setSampleRate(1000.0);
  testing::RecordedRows expected;
  ASSERT_TRUE(simulate(model, sampled, q0, v0, settings, expected).complete);

  MeasuredPd digital(model, 1000.0, target);
  testing::RecordedRows measured;
  ASSERT_TRUE(simulate(model, digital, q0, v0, settings, measured).complete);

  ASSERT_EQ(digital.times.size(), 500U);  // 0, 1 ms, ..., 499 ms
  for (std::size_t k = 0; k < digital.times.size(); ++k) {
    EXPECT_NEAR(digital.times[k], 1e-3 * static_cast<double>(k), 1e-12);
  }
  ASSERT_EQ(measured.positions.size(), expected.positions.size());
  for (std::size_t row = 0; row < expected.positions.size(); ++row) {
    EXPECT_LT((measured.positions[row] - expected.positions[row]).cwiseAbs().maxCoeff(), 1e-12)
        << row;
  }
}

// A law that reads the names it is given and applies no torque.
class Listener final : public DigitalController {
 public:
  Listener(const Model& model, double rate, const std::vector<std::string>& names)
      : DigitalController(model, rate, names) {}

 protected:
  void step(double, const Eigen::VectorXd&, Eigen::Ref<Eigen::VectorXd> torques) override {
    torques.setZero();
  }
};

TEST(DigitalController, RefusesWhatItCannotMeasure) {
  const Model model = Model::build(testing::paperArm(2));
  EXPECT_THROW(Listener(model, 0.0, {"theta_1"}), InputError);
  EXPECT_THROW(Listener(model, 100.0, {"theta_1", "strain_gauge"}), InputError);
  EXPECT_THROW(Listener(model, 100.0, {"theta_ref_1"}), InputError);  // the command's, not a sensor
  EXPECT_NO_THROW(Listener(model, 100.0, {"root_moment_2", "d_2_1", "tip_acceleration_x"}));
}

}  // namespace
}  // namespace flexarm
