#pragma once
// The joint-space command a controller follows: hub angles, rates and accelerations in time.

#include <Eigen/Core>
#include <vector>

namespace flexarm {

class JointCommand {
 public:
  virtual ~JointCommand() = default;
  /// Commanded hub angles, rates and accelerations (each of size N) at time t.
  virtual void evaluate(double t, Eigen::Ref<Eigen::VectorXd> angles,
                        Eigen::Ref<Eigen::VectorXd> rates,
                        Eigen::Ref<Eigen::VectorXd> accelerations) const = 0;
  /// Times where the command's acceleration jumps; the integrator restarts there.
  [[nodiscard]] virtual std::vector<double> discontinuities() const { return {}; }
};

/// Holds fixed angles (rates and accelerations zero).
class HoldCommand final : public JointCommand {
 public:
  explicit HoldCommand(Eigen::VectorXd angles) : angles_(std::move(angles)) {}
  void evaluate(double /*t*/, Eigen::Ref<Eigen::VectorXd> angles, Eigen::Ref<Eigen::VectorXd> rates,
                Eigen::Ref<Eigen::VectorXd> accelerations) const override {
    angles = angles_;
    rates.setZero();
    accelerations.setZero();
  }

 private:
  Eigen::VectorXd angles_;
};

}  // namespace flexarm
