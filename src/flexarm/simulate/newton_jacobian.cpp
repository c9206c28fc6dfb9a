#include "flexarm/simulate/newton_jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "flexarm/dynamics/dynamics.hpp"

namespace flexarm {

NewtonJacobianWorkspace::NewtonJacobianWorkspace(const Model& model)
    : q(Eigen::VectorXd::Zero(model.coordinateCount())),
      v(Eigen::VectorXd::Zero(model.coordinateCount())),
      torques(Eigen::VectorXd::Zero(model.linkCount())),
      base_torques(Eigen::VectorXd::Zero(model.linkCount())),
      forces(Eigen::MatrixXd::Zero(model.coordinateCount(),
                                   Eigen::Index{2} * model.coordinateCount())) {
  // Sized by factoring the identity: LLT(n) leaves its info field uninitialised, and moving it
  // in reads that (undefined behaviour, reported by UBSan).
  mass_factor.compute(Eigen::MatrixXd::Identity(model.coordinateCount(), model.coordinateCount()));
}

namespace {

// forces(:, k) -= dtau/dx_k on the joint rows, by forward differences over the state components
// the law reads (q then v, in scratch.q, scratch.v): all of them, or the hub angles and rates
// alone. Increments of relative size sqrt(eps), with a floor of 1e-3 of the coordinate's unit so
// that a coordinate at zero (a hub at rest, an undeformed link) is still perturbed.
void subtractFeedback(const Model& model, Controller& controller, double t,
                      NewtonJacobianWorkspace& scratch) {
  const int n = model.coordinateCount();
  const std::vector<int>& joints = model.jointIndices();
  const bool all = controller.readsDeflections();
  controller.jointTorques(t, scratch.q, scratch.v, scratch.base_torques);
  for (int k = 0; k < 2 * n; ++k) {
    if (!all && std::find(joints.begin(), joints.end(), k % n) == joints.end()) {
      continue;
    }
    double& component = k < n ? scratch.q(k) : scratch.v(k - n);
    const double saved = component;
    component =
        saved + std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(std::abs(saved), 1e-3);
    const double step = component - saved;  // the increment as represented
    controller.jointTorques(t, scratch.q, scratch.v, scratch.torques);
    component = saved;
    for (int i = 0; i < model.linkCount(); ++i) {
      scratch.forces(joints[static_cast<std::size_t>(i)], k) -=
          (scratch.torques(i) - scratch.base_torques(i)) / step;
    }
  }
}

}  // namespace

void newtonJacobian(const Model& model, Workspace& workspace, Controller& controller, double t,
                    const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v, bool torques_held,
                    NewtonJacobianWorkspace& scratch, Eigen::Ref<Eigen::MatrixXd> jacobian) {
  const int n = model.coordinateCount();
  scratch.q = q;
  scratch.v = v;
  // dr/dx into scratch.forces: the modal stiffness and damping, then the controller's feedback.
  Eigen::MatrixXd& forces = scratch.forces;
  forces.setZero();
  for (const LinkModel& link : model.links()) {
    const int first = link.coordinate_offset + 1;
    forces.block(first, first, link.modes, link.modes) = link.modal_stiffness;
    forces.block(first, n + first, link.modes, link.modes) = link.modal_damping;
  }
  if (!torques_held) {
    subtractFeedback(model, controller, t, scratch);
  }
  massMatrix(model, workspace, q);
  scratch.mass_factor.compute(workspace.mass_matrix);
  scratch.mass_factor.solveInPlace(forces);
  jacobian.topLeftCorner(n, n).setZero();
  jacobian.topRightCorner(n, n).setIdentity();
  jacobian.bottomRows(n) = -forces;
}

}  // namespace flexarm
