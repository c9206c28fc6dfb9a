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
      base_forces(Eigen::VectorXd::Zero(model.coordinateCount())),
      forces(Eigen::MatrixXd::Zero(model.coordinateCount(),
                                   Eigen::Index{2} * model.coordinateCount())) {
  const int n = model.coordinateCount();
  // Sized by factoring the identity: LLT(n) leaves its info field uninitialised, and moving it
  // in reads that (undefined behaviour, reported by UBSan).
  mass_factor.compute(Eigen::MatrixXd::Identity(n, n));
  const auto coordinates = static_cast<std::size_t>(n);
  is_joint.assign(2 * coordinates, 0);
  for (const int joint : model.jointIndices()) {
    is_joint[static_cast<std::size_t>(joint)] = 1;
    is_joint[coordinates + static_cast<std::size_t>(joint)] = 1;
  }
}

namespace {

// Evaluates `evaluate(k, step)` with state component k (q then v, in scratch.q, scratch.v) moved
// forward by `step`, and puts the component back. Increments of relative size sqrt(eps), with a
// floor of 1e-3 of the coordinate's unit so that a coordinate at zero (a hub at rest, an
// undeformed link) is still perturbed; `step` is the increment as represented.
template <class Evaluate>
void withIncrement(NewtonJacobianWorkspace& scratch, int k, Evaluate evaluate) {
  const auto n = static_cast<int>(scratch.q.size());
  double& component = k < n ? scratch.q(k) : scratch.v(k - n);
  const double saved = component;
  component =
      saved + std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(std::abs(saved), 1e-3);
  evaluate(component - saved);
  component = saved;
}

// forces(:, k) -= dtau/dx_k on the joint rows, by forward differences over the components the
// controller reads; scratch.q, scratch.v hold the state.
void subtractFeedback(const Model& model, JointController& controller, double t,
                      NewtonJacobianWorkspace& scratch) {
  const int n = model.coordinateCount();
  const std::vector<int>& joints = model.jointIndices();
  controller.jointTorques(t, scratch.q, scratch.v, scratch.base_torques);
  for (int k = 0; k < 2 * n; ++k) {
    if (scratch.is_joint[static_cast<std::size_t>(k)] == 0) {
      continue;
    }
    withIncrement(scratch, k, [&](double step) {
      controller.jointTorques(t, scratch.q, scratch.v, scratch.torques);
      for (int i = 0; i < model.linkCount(); ++i) {
        scratch.forces(joints[static_cast<std::size_t>(i)], k) -=
            (scratch.torques(i) - scratch.base_torques(i)) / step;
      }
    });
  }
}

// forces = dID/dx at fixed a, by forward differences, one column per state component.
void inverseDynamicsColumns(const Model& model, Workspace& workspace,
                            const Eigen::Ref<const Eigen::VectorXd>& a,
                            NewtonJacobianWorkspace& scratch) {
  const int n = model.coordinateCount();
  inverseDynamics(model, workspace, scratch.q, scratch.v, a);
  scratch.base_forces = workspace.generalized_forces;
  for (int k = 0; k < 2 * n; ++k) {
    withIncrement(scratch, k, [&](double step) {
      inverseDynamics(model, workspace, scratch.q, scratch.v, a);
      scratch.forces.col(k) = (workspace.generalized_forces - scratch.base_forces) / step;
    });
  }
}

}  // namespace

void newtonJacobian(const Model& model, Workspace& workspace, JointController& controller, double t,
                    const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v,
                    const Eigen::Ref<const Eigen::VectorXd>& a, bool torques_held,
                    NewtonJacobianKind kind, NewtonJacobianWorkspace& scratch,
                    Eigen::Ref<Eigen::MatrixXd> jacobian) {
  const int n = model.coordinateCount();
  scratch.q = q;
  scratch.v = v;
  // dr/dx into scratch.forces: the inverse dynamics' part, then the controller's.
  Eigen::MatrixXd& forces = scratch.forces;
  if (kind == NewtonJacobianKind::kFiniteDifference) {
    inverseDynamicsColumns(model, workspace, a, scratch);
  } else {
    forces.setZero();
    for (const LinkModel& link : model.links()) {
      const int first = link.coordinate_offset + 1;
      forces.block(first, first, link.modes, link.modes) = link.modal_stiffness;
      forces.block(first, n + first, link.modes, link.modes) = link.modal_damping;
    }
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
