#include "flexarm/control/controller.hpp"

#include "flexarm/common/error.hpp"
#include "flexarm/control/lqr.hpp"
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

// u_i(L_i) and its rate for every link, from the modal coordinates and rates.
void tipDeflectionsAndRates(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v, int i, double& deflection,
                            double& rate) {
  const LinkModel& link = model.link(i);
  const int o = link.coordinate_offset + 1;
  deflection = 0.0;
  rate = 0.0;
  for (int j = 0; j < link.modes; ++j) {
    deflection += link.tip_shape(j) * q(o + j);
    rate += link.tip_shape(j) * v(o + j);
  }
}

}  // namespace

Controller::Controller(const Model& model, const Command* command)
    : model_(model), applied_(Eigen::VectorXd::Zero(model.linkCount())) {
  if (command != nullptr) {
    sampler_.emplace(*command, model.linkCount());
  }
}

void Controller::jointTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& v,
                              Eigen::Ref<Eigen::VectorXd> torques) {
  computeTorques(t, q, v, torques);
  if (rigid_model_) {
    const CommandSampler& command = commandAt(t);
    inverseDynamics(*rigid_model_, *rigid_workspace_, command.angles(), command.rates(),
                    command.accelerations());
    torques += rigid_workspace_->generalized_forces;
  }
  if (torque_limit_.size() > 0) {
    torques = torques.cwiseMax(-torque_limit_).cwiseMin(torque_limit_);
  }
  applied_ = torques;
}

void Controller::commandedAngles(double t, Eigen::Ref<Eigen::VectorXd> angles) {
  if (!sampler_) {
    angles.setZero();
    return;
  }
  angles = commandAt(t).angles();
}

void Controller::setTorqueLimit(const Eigen::VectorXd& limit) {
  torque_limit_ = limit;
}

void Controller::setSampleRate(double hz) {
  sample_period_ = hz > 0.0 ? 1.0 / hz : 0.0;
}

void Controller::addRigidFeedforward() {
  if (!sampler_) {
    throw InputError("feedforward: the rigid arm's inverse dynamics needs a command to follow");
  }
  rigid_model_.emplace(rigidCounterpart(model_));
  rigid_workspace_ = std::make_unique<Workspace>(*rigid_model_);
}

PD::PD(const Model& model, Eigen::VectorXd kp, Eigen::VectorXd kd, const Command& command,
       Feedforward feedforward)
    : Controller(model, &command), kp_(std::move(kp)), kd_(std::move(kd)) {
  if (feedforward == Feedforward::kRigidInverseDynamics) {
    addRigidFeedforward();
  }
}

void PD::computeTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v,
                        Eigen::Ref<Eigen::VectorXd> torques) {
  const CommandSampler& command = commandAt(t);
  const std::vector<int>& joints = model().jointIndices();
  for (int i = 0; i < model().linkCount(); ++i) {
    const int o = joints[static_cast<std::size_t>(i)];
    // Eq. 16: PD on the hub angles and rates alone.
    torques(i) = kp_(i) * (command.angles()(i) - q(o)) + kd_(i) * (command.rates()(i) - v(o));
  }
}

PDDeflection::PDDeflection(const Model& model, Eigen::VectorXd kp, Eigen::VectorXd kd,
                           Eigen::VectorXd deflection_gain, Eigen::VectorXd deflection_rate_gain,
                           const Command& command)
    : Controller(model, &command),
      kp_(std::move(kp)),
      kd_(std::move(kd)),
      ku_(std::move(deflection_gain)),
      kv_(std::move(deflection_rate_gain)) {}

void PDDeflection::computeTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& v,
                                  Eigen::Ref<Eigen::VectorXd> torques) {
  const CommandSampler& command = commandAt(t);
  const std::vector<int>& joints = model().jointIndices();
  for (int i = 0; i < model().linkCount(); ++i) {
    const int o = joints[static_cast<std::size_t>(i)];
    double deflection = 0.0;
    double rate = 0.0;
    tipDeflectionsAndRates(model(), q, v, i, deflection, rate);
    torques(i) = kp_(i) * (command.angles()(i) - q(o)) + kd_(i) * (command.rates()(i) - v(o)) -
                 ku_(i) * deflection - kv_(i) * rate;
  }
}

StateFeedback::StateFeedback(const Model& model, Eigen::MatrixXd gain, Eigen::VectorXd reference,
                             Eigen::VectorXd reference_torques, const Command* command)
    : Controller(model, command),
      gain_(std::move(gain)),
      reference_(std::move(reference)),
      reference_torques_(std::move(reference_torques)),
      error_(Eigen::VectorXd::Zero(2 * Eigen::Index{model.coordinateCount()})) {}

void StateFeedback::computeTorques(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const Eigen::Ref<const Eigen::VectorXd>& v,
                                   Eigen::Ref<Eigen::VectorXd> torques) {
  const Eigen::Index n = model().coordinateCount();
  error_.head(n) = q - reference_.head(n);
  error_.tail(n) = v - reference_.tail(n);
  if (command() != nullptr) {
    const CommandSampler& sampled = commandAt(t);
    const std::vector<int>& joints = model().jointIndices();
    for (int i = 0; i < model().linkCount(); ++i) {
      const int o = joints[static_cast<std::size_t>(i)];
      error_(o) = q(o) - sampled.angles()(i);
      error_(n + o) = v(o) - sampled.rates()(i);
    }
  }
  torques = reference_torques_;
  torques.noalias() -= gain_ * error_;
}

LinearLaw linearLaw(const Model& model, const ControllerSettings& settings,
                    const Eigen::VectorXd& linearised_at) {
  const int n = model.coordinateCount();
  const int joints = model.linkCount();
  LinearLaw law;
  JointFeedback& feedback = law.feedback;
  feedback =
      JointFeedback{Eigen::MatrixXd::Zero(joints, n), Eigen::MatrixXd::Zero(joints, n), {}, {}};
  switch (settings.law) {
    case ControlLaw::kPd:
    case ControlLaw::kPdDeflection:
      for (int i = 0; i < joints; ++i) {
        const LinkModel& link = model.link(i);
        const int o = link.coordinate_offset;
        feedback.position(i, o) = settings.kp(i);
        feedback.rate(i, o) = settings.kd(i);
        if (settings.law == ControlLaw::kPdDeflection) {
          feedback.position.block(i, o + 1, 1, link.modes) =
              settings.deflection_gain(i) * link.tip_shape.transpose();
          feedback.rate.block(i, o + 1, 1, link.modes) =
              settings.deflection_rate_gain(i) * link.tip_shape.transpose();
        }
      }
      break;
    case ControlLaw::kLqr: {
      // About the rest state it was designed for: its deflections and holding torques.
      law.lqr = designLqr(model, linearised_at, settings.lqr);
      feedback.position = law.lqr->gain.leftCols(n);
      feedback.rate = law.lqr->gain.rightCols(n);
      feedback.reference_deflections = law.lqr->equilibrium;
      feedback.reference_torques = law.lqr->holding_torques;
      break;
    }
    case ControlLaw::kPrescribed:
      throw InputError("control.type: prescribed motion has no feedback");
  }
  return law;
}

JointFeedback linearFeedback(const Model& model, const ControllerSettings& settings,
                             const Eigen::VectorXd& linearised_at) {
  return linearLaw(model, settings, linearised_at).feedback;
}

std::unique_ptr<Controller> makeController(const Model& model, const ControllerSettings& settings,
                                           const Command& command,
                                           const Eigen::VectorXd& linearised_at,
                                           const LqrDesign* designed) {
  std::unique_ptr<Controller> controller;
  switch (settings.law) {
    case ControlLaw::kPd:
      controller = std::make_unique<PD>(model, settings.kp, settings.kd, command);
      break;
    case ControlLaw::kPdDeflection:
      controller =
          std::make_unique<PDDeflection>(model, settings.kp, settings.kd, settings.deflection_gain,
                                         settings.deflection_rate_gain, command);
      break;
    case ControlLaw::kLqr: {
      Eigen::VectorXd at = linearised_at;
      if (at.size() == 0) {
        Eigen::VectorXd rates(command.jointCount()), accelerations(command.jointCount());
        at.resize(command.jointCount());
        command.evaluate(0.0, at, rates, accelerations);
      }
      const LqrDesign design = designed != nullptr ? *designed : designLqr(model, at, settings.lqr);
      // The reference: the equilibrium's deflections (zero without gravity), the command's hub
      // angles and rates; the torques that hold the arm there.
      Eigen::VectorXd reference = Eigen::VectorXd::Zero(2 * Eigen::Index{model.coordinateCount()});
      reference.head(model.coordinateCount()) = design.equilibrium;
      // With the rigid arm's inverse dynamics as feed-forward, that supplies the holding torques
      // (gravity's among them) along the whole command, not just at the linearisation point.
      const bool feedforward = settings.feedforward == Feedforward::kRigidInverseDynamics;
      controller = std::make_unique<StateFeedback>(
          model, design.gain, reference,
          feedforward ? Eigen::VectorXd::Zero(model.linkCount()) : design.holding_torques,
          &command);
      break;
    }
    case ControlLaw::kPrescribed:
      throw InputError("control.type: prescribed motion has no torque law to build");
  }
  if (settings.feedforward == Feedforward::kRigidInverseDynamics) {
    controller->addRigidFeedforward();
  }
  controller->setTorqueLimit(settings.torque_limit);
  controller->setSampleRate(settings.sample_rate);
  return controller;
}

}  // namespace flexarm
