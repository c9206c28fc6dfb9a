#pragma once
// The joint-space command a controller follows (or that prescribed motion imposes): hub angles,
// rates and accelerations in time. command/ builds the commands of tip paths, joint moves, arrays
// and shaping; a controller samples one through a CommandSampler.

#include <Eigen/Core>
#include <vector>

namespace flexarm {

namespace trajectory {
class Trajectory;
}

class Command {
 public:
  virtual ~Command() = default;
  /// N: the number of hub angles it commands.
  [[nodiscard]] virtual int jointCount() const = 0;
  /// Commanded hub angles, rates and accelerations (each of size N) at time t. Does not allocate;
  /// evaluating is free of side effects, so one command may serve several threads.
  virtual void evaluate(double t, Eigen::Ref<Eigen::VectorXd> angles,
                        Eigen::Ref<Eigen::VectorXd> rates,
                        Eigen::Ref<Eigen::VectorXd> accelerations) const = 0;
  /// Times where the command's acceleration jumps; the integrator restarts there.
  [[nodiscard]] virtual std::vector<double> discontinuities() const { return {}; }
  /// From when on the command rests (its motion and any shaper's tail over), s.
  [[nodiscard]] virtual double restTime() const { return 0.0; }
  /// The boundaries of the command's rest-to-rest parts, [0, t_1, ..., end] (the pieces a shaper
  /// may shape one by one): by default the whole motion is one part.
  [[nodiscard]] virtual std::vector<double> partTimes() const { return {0.0, restTime()}; }
  /// The tip path the command makes the rigid arm follow, if it comes from one (null otherwise):
  /// the desired tip of the outputs and the tracking figures.
  [[nodiscard]] virtual const trajectory::Trajectory* tipPath() const { return nullptr; }
};

/// Holds fixed angles (rates and accelerations zero).
class HoldCommand final : public Command {
 public:
  explicit HoldCommand(Eigen::VectorXd angles) : angles_(std::move(angles)) {}
  [[nodiscard]] int jointCount() const override { return static_cast<int>(angles_.size()); }
  void evaluate(double /*t*/, Eigen::Ref<Eigen::VectorXd> angles, Eigen::Ref<Eigen::VectorXd> rates,
                Eigen::Ref<Eigen::VectorXd> accelerations) const override {
    angles = angles_;
    rates.setZero();
    accelerations.setZero();
  }

 private:
  Eigen::VectorXd angles_;
};

/// A command's value at the last time asked, kept: the integrator asks for the same time
/// repeatedly (the Newton iterations of a step), and the recorder of the output rows asks for the
/// time the controller has just used. Owned by whoever samples (a controller), not shared.
class CommandSampler {
 public:
  CommandSampler(const Command& command, int joints)
      : command_(command),
        angles_(Eigen::VectorXd::Zero(joints)),
        rates_(Eigen::VectorXd::Zero(joints)),
        accelerations_(Eigen::VectorXd::Zero(joints)) {}
  /// Evaluates the command at t unless t is the last time asked.
  void at(double t) {
    if (!valid_ || t != time_) {
      command_.evaluate(t, angles_, rates_, accelerations_);
      time_ = t;
      valid_ = true;
    }
  }
  [[nodiscard]] const Command& command() const { return command_; }
  [[nodiscard]] const Eigen::VectorXd& angles() const { return angles_; }
  [[nodiscard]] const Eigen::VectorXd& rates() const { return rates_; }
  [[nodiscard]] const Eigen::VectorXd& accelerations() const { return accelerations_; }

 private:
  const Command& command_;
  Eigen::VectorXd angles_, rates_, accelerations_;
  double time_ = 0.0;
  bool valid_ = false;
};

}  // namespace flexarm
