#pragma once
// Controllers: the joint torques as a function of time and state (docs/control.md). Every
// controller has the same actuator options, applied after its law: symmetric torque limits and a
// sampling period (the simulator holds the torques between samples, a zero-order hold). The laws:
//  - ZeroTorque: free joints;
//  - PD: PD on the hub angles (paper eq. 16);
//  - PDDeflection: PD plus feedback of each link's tip deflection and its rate;
//  - StateFeedback: tau = tau_ref - K (x - x_ref), x = [q, v] (an LQR gain, say);
// each following a Command, optionally with the rigid arm's inverse dynamics of the command
// as feed-forward.

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "flexarm/control/command.hpp"
#include "flexarm/control/lqr.hpp"
#include "flexarm/control/settings.hpp"
#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {

class Controller {
 public:
  /// A law that follows `command` (which must outlive it), or none (null).
  explicit Controller(const Model& model, const Command* command = nullptr);
  virtual ~Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// The joint torques (size N) at time t for the state (q, v): the law, clipped to the torque
  /// limits. Does not allocate.
  void jointTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v,
                    Eigen::Ref<Eigen::VectorXd> torques);

  /// The command the law follows, if it follows one (its discontinuities restart the integrator).
  [[nodiscard]] const Command* command() const { return sampler_ ? &sampler_->command() : nullptr; }
  /// The commanded hub angles at t (zero without a command), for the outputs; uses the value the
  /// law has just sampled when t is its last time.
  void commandedAngles(double t, Eigen::Ref<Eigen::VectorXd> angles);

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
  /// Adds the torques the rigid arm (the same links, hubs, payload and gravity, no modes) needs
  /// to follow the command exactly (needs a command).
  void addRigidFeedforward();

 protected:
  /// The law itself, before the feed-forward and the limits.
  virtual void computeTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& v,
                              Eigen::Ref<Eigen::VectorXd> torques) = 0;
  [[nodiscard]] const Model& model() const { return model_; }
  /// The torques of the last call, after the feed-forward and the limits (zero before any).
  [[nodiscard]] const Eigen::VectorXd& appliedTorques() const { return applied_; }
  /// The command sampled at t (angles(), rates(), accelerations()); needs a command.
  const CommandSampler& commandAt(double t) {
    sampler_->at(t);
    return *sampler_;
  }

 private:
  const Model& model_;
  std::optional<CommandSampler> sampler_;
  Eigen::VectorXd torque_limit_;
  Eigen::VectorXd applied_;
  double sample_period_ = 0.0;
  // The feed-forward's rigid arm and its workspace.
  std::optional<Model> rigid_model_;
  std::unique_ptr<Workspace> rigid_workspace_;
};

/// Free joints: no torque.
class ZeroTorque final : public Controller {
 public:
  explicit ZeroTorque(const Model& model) : Controller(model) {}
  [[nodiscard]] bool readsDeflections() const override { return false; }

 protected:
  void computeTorques(double, const Eigen::Ref<const Eigen::VectorXd>&,
                      const Eigen::Ref<const Eigen::VectorXd>&,
                      Eigen::Ref<Eigen::VectorXd> torques) override {
    torques.setZero();
  }
};

/// Eq. 16: tau = Kp (theta_d - theta) + Kd (theta_d' - theta') on the hub angles and rates alone.
class PD final : public Controller {
 public:
  PD(const Model& model, Eigen::VectorXd kp, Eigen::VectorXd kd, const Command& command,
     Feedforward feedforward = Feedforward::kNone);
  [[nodiscard]] bool readsDeflections() const override { return false; }

 protected:
  void computeTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v,
                      Eigen::Ref<Eigen::VectorXd> torques) override;

 private:
  Eigen::VectorXd kp_, kd_;
};

/// PD plus deflection feedback, joint by joint:
///   tau_i = Kp_i (theta_d,i - theta_i) + Kd_i (theta_d,i' - theta_i') - Ku_i u_i(L_i)
///           - Kv_i u_i'(L_i),
/// u_i(L_i) the tip deflection of link i (what strain gauges along the link measure, through its
/// mode shapes) and u_i' its rate. Kv > 0 damps the link's modes; docs/control.md has the modal
/// analysis of the paper's arm.
class PDDeflection final : public Controller {
 public:
  PDDeflection(const Model& model, Eigen::VectorXd kp, Eigen::VectorXd kd,
               Eigen::VectorXd deflection_gain, Eigen::VectorXd deflection_rate_gain,
               const Command& command);

 protected:
  void computeTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v,
                      Eigen::Ref<Eigen::VectorXd> torques) override;

 private:
  Eigen::VectorXd kp_, kd_, ku_, kv_;
};

/// Full-state feedback tau = tau_ref - K (x - x_ref), x = [q, v] (2n), K of N x 2n. With a
/// command, x_ref's hub angles and rates follow it (its other entries stay those given).
class StateFeedback final : public Controller {
 public:
  StateFeedback(const Model& model, Eigen::MatrixXd gain, Eigen::VectorXd reference,
                Eigen::VectorXd reference_torques, const Command* command = nullptr);

 protected:
  void computeTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v,
                      Eigen::Ref<Eigen::VectorXd> torques) override;

 private:
  Eigen::MatrixXd gain_;
  Eigen::VectorXd reference_, reference_torques_, error_;
};

/// A law as linear feedback (modal/modal.hpp's JointFeedback: what its closed-loop modes are
/// computed with, for the warnings and an `auto` shaper alike) and, for LQR, the design it comes
/// from (designed at `linearised_at` as by makeController, which can take it, so that a run
/// designs it once).
struct LinearLaw {
  JointFeedback feedback;
  std::optional<LqrDesign> lqr;
};
LinearLaw linearLaw(const Model& model, const ControllerSettings& settings,
                    const Eigen::VectorXd& linearised_at);
/// linearLaw's feedback alone.
JointFeedback linearFeedback(const Model& model, const ControllerSettings& settings,
                             const Eigen::VectorXd& linearised_at);

/// The controller a scenario's settings describe (any law but kPrescribed), following `command`
/// (which must outlive it), with the settings' feed-forward, torque limits and sample rate. An
/// LQR gain is designed on the arm linearised at rest at `linearised_at` (hub angles; empty: the
/// command's angles at t = 0), or taken from `designed` (linearLaw's) when given.
std::unique_ptr<Controller> makeController(const Model& model, const ControllerSettings& settings,
                                           const Command& command,
                                           const Eigen::VectorXd& linearised_at = {},
                                           const LqrDesign* designed = nullptr);

}  // namespace flexarm
