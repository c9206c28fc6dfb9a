#pragma once
// The Jacobian that BDF's Newton iterations use for the closed loop y' = [v; a(t, q, v)].

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "flexarm/control/controller.hpp"
#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {

/// Scratch of newtonJacobian(), sized once for a model (nothing is allocated per evaluation).
struct NewtonJacobianWorkspace {
  explicit NewtonJacobianWorkspace(const Model& model);
  Eigen::VectorXd q, v, torques, base_torques;
  Eigen::MatrixXd forces;  // n x 2n: the force derivatives, then the acceleration ones
  Eigen::LLT<Eigen::MatrixXd> mass_factor;
};

/// J = [[0, I], [A_q, A_v]] (2n x 2n, column-major into `jacobian`) for the state (q, v), with
/// the equations of motion written r(q, v, a) = ID(q, v, a) - tau(t, q, v) = 0 (eq. 12; ID the
/// inverse dynamics with the elastic, damping and gravity forces, tau the controller's torques),
/// so that [A_q, A_v] = -M(q)^-1 [dr/dq, dr/dv] at fixed a.
///
/// dr/dx is its stiff part, [K - dtau/dq, D - dtau/dv]: the modal stiffness and damping of every
/// link (eq. 7) and the controller's feedback. Left out are the derivatives of the inertial,
/// velocity-product and gravity terms, which are not stiff for the deflections of a working arm:
/// with BDF's step sizes they change I - gamma J by a few parts in a hundred at most, which the
/// Newton iterations absorb (tests/simulate/newton_jacobian_test.cpp). Exact at rest without
/// gravity. dtau/dx is taken by forward differences of Controller::jointTorques over every state
/// component the law reads (Controller::readsDeflections), so that any law is included; it is
/// zero when `torques_held` (a sampled controller, whose torques are constant between samples).
void newtonJacobian(const Model& model, Workspace& workspace, Controller& controller, double t,
                    const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v, bool torques_held,
                    NewtonJacobianWorkspace& scratch, Eigen::Ref<Eigen::MatrixXd> jacobian);

}  // namespace flexarm
