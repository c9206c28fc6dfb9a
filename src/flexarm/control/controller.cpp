#include "flexarm/control/controller.hpp"

#include "flexarm/dynamics/dynamics.hpp"

namespace flexarm {
namespace {

// The rigid arm with the same links, hubs, payload and gravity: the model a feed-forward computed
// from "the rigid arm's inverse dynamics" uses (the flexible arm's deflections are not known to
// the planner).
Model rigidCounterpart(const Model& model) {
  ArmParameters parameters = model.parameters();
  for (LinkParameters& link : parameters.links) {
    link.modes = 0;
  }
  return Model::build(parameters);
}

}  // namespace

Controller::Controller(const Model& model) : model_(model) {}

void Controller::jointTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& v,
                              Eigen::Ref<Eigen::VectorXd> torques) {
  computeTorques(t, q, v, torques);
  if (torque_limit_.size() > 0) {
    torques = torques.cwiseMax(-torque_limit_).cwiseMin(torque_limit_);
  }
}

void Controller::setTorqueLimit(const Eigen::VectorXd& limit) {
  torque_limit_ = limit;
}

void Controller::setSampleRate(double hz) {
  sample_period_ = hz > 0.0 ? 1.0 / hz : 0.0;
}

PdController::PdController(const Model& model, Eigen::VectorXd kp, Eigen::VectorXd kd,
                           const JointCommand& command, Feedforward feedforward)
    : Controller(model), kp_(std::move(kp)), kd_(std::move(kd)), command_(command) {
  const int joints = model.linkCount();
  angles_ = Eigen::VectorXd::Zero(joints);
  rates_ = Eigen::VectorXd::Zero(joints);
  accelerations_ = Eigen::VectorXd::Zero(joints);
  if (feedforward == Feedforward::kRigidInverseDynamics) {
    rigid_model_.emplace(rigidCounterpart(model));
    rigid_workspace_ = std::make_unique<Workspace>(*rigid_model_);
  }
}

void PdController::computeTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& v,
                                  Eigen::Ref<Eigen::VectorXd> torques) {
  command_.evaluate(t, angles_, rates_, accelerations_);
  const std::vector<int>& joints = model().jointIndices();
  for (int i = 0; i < model().linkCount(); ++i) {
    const int o = joints[static_cast<std::size_t>(i)];
    // Eq. 16: PD on the hub angles and rates alone.
    torques(i) = kp_(i) * (angles_(i) - q(o)) + kd_(i) * (rates_(i) - v(o));
  }
  if (rigid_model_) {
    inverseDynamics(*rigid_model_, *rigid_workspace_, angles_, rates_, accelerations_);
    torques += rigid_workspace_->generalized_forces;
  }
}

std::unique_ptr<Controller> makeController(const Model& model, const ControllerSettings& settings,
                                           const JointCommand& command) {
  auto controller = std::make_unique<PdController>(model, settings.kp, settings.kd, command,
                                                   settings.feedforward);
  controller->setTorqueLimit(settings.torque_limit);
  controller->setSampleRate(settings.sample_rate);
  return controller;
}

}  // namespace flexarm
