#pragma once
// Controllers: the joint torques as a function of time and state. Every controller has the same
// actuator options, applied after its law: symmetric torque limits and a sampling period (the
// simulator holds the torques between samples, a zero-order hold). The laws:
//  - ZeroTorque: free joints;
//  - PdController: PD on the hub angles (paper eq. 16), optionally with the rigid arm's inverse
//    dynamics of the command as feed-forward.

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "flexarm/control/joint_command.hpp"
#include "flexarm/control/settings.hpp"
#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {

class Controller {
 public:
  explicit Controller(const Model& model);
  virtual ~Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// The joint torques (size N) at time t for the state (q, v): the law, clipped to the torque
  /// limits. Does not allocate.
  void jointTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v,
                    Eigen::Ref<Eigen::VectorXd> torques);

  /// The command the law follows, if it follows one (its discontinuities restart the integrator).
  [[nodiscard]] virtual const JointCommand* command() const { return nullptr; }

  /// Whether the law reads the modal coordinates and their rates (a deflection feedback, a full
  /// state feedback, a user's law) or the hub angles and rates alone. The simulator's Newton
  /// Jacobian differences the law over the components it reads; a law that says false and reads
  /// them anyway gets a Jacobian without that feedback (slower Newton iterations, the same
  /// solution).
  [[nodiscard]] virtual bool readsDeflections() const { return true; }

  /// Symmetric limits |tau_i| <= limit_i (N m, one per joint); an empty vector removes them.
  void setTorqueLimit(const Eigen::VectorXd& limit);
  /// A digital controller sampling at `hz` (0: continuous). The simulator evaluates it at the
  /// samples only and holds its torques in between.
  void setSampleRate(double hz);
  /// 1 / sample rate, s; 0 for a continuous controller.
  [[nodiscard]] double samplePeriod() const { return sample_period_; }

 protected:
  /// The law itself, before the limits.
  virtual void computeTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& v,
                              Eigen::Ref<Eigen::VectorXd> torques) = 0;
  [[nodiscard]] const Model& model() const { return model_; }

 private:
  const Model& model_;
  Eigen::VectorXd torque_limit_;
  double sample_period_ = 0.0;
};

/// Free joints: no torque.
class ZeroTorque final : public Controller {
 public:
  using Controller::Controller;
  [[nodiscard]] bool readsDeflections() const override { return false; }

 protected:
  void computeTorques(double, const Eigen::Ref<const Eigen::VectorXd>&,
                      const Eigen::Ref<const Eigen::VectorXd>&,
                      Eigen::Ref<Eigen::VectorXd> torques) override {
    torques.setZero();
  }
};

/// Eq. 16: tau = Kp (theta_d - theta) + Kd (theta_d' - theta') on the hub angles and rates alone,
/// plus, with Feedforward::kRigidInverseDynamics, the torques the rigid arm (the same links, hubs
/// and payload without modes) needs to follow the command exactly.
class PdController final : public Controller {
 public:
  /// `command` must outlive the controller.
  PdController(const Model& model, Eigen::VectorXd kp, Eigen::VectorXd kd,
               const JointCommand& command, Feedforward feedforward = Feedforward::kNone);
  [[nodiscard]] const JointCommand* command() const override { return &command_; }
  [[nodiscard]] bool readsDeflections() const override { return false; }

 protected:
  void computeTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v,
                      Eigen::Ref<Eigen::VectorXd> torques) override;

 private:
  Eigen::VectorXd kp_, kd_;
  const JointCommand& command_;
  std::optional<Model> rigid_model_;
  std::unique_ptr<Workspace> rigid_workspace_;
  Eigen::VectorXd angles_, rates_, accelerations_;
};

/// The controller a scenario's settings describe, following `command` (which must outlive it),
/// with the settings' torque limits and sample rate.
std::unique_ptr<Controller> makeController(const Model& model, const ControllerSettings& settings,
                                           const JointCommand& command);

}  // namespace flexarm
