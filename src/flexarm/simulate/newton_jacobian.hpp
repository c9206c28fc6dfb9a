#pragma once
// The Jacobian that BDF's Newton iterations use for the closed loop y' = [v; a(t, q, v)].

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

#include "flexarm/control/controller.hpp"
#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {

/// Which Jacobian newtonJacobian() forms.
enum class NewtonJacobianKind {
  kStiff,             ///< the stiff part only: cheap, and all BDF needs as a rule
  kFiniteDifference,  ///< the whole Jacobian by forward differences of the inverse dynamics
};

/// Scratch of newtonJacobian(), sized once for a model (nothing is allocated per evaluation).
struct NewtonJacobianWorkspace {
  explicit NewtonJacobianWorkspace(const Model& model);
  Eigen::VectorXd q, v, torques, base_torques, base_forces;
  Eigen::MatrixXd forces;  // n x 2n: the force derivatives, then the acceleration ones
  Eigen::LLT<Eigen::MatrixXd> mass_factor;
  // is_joint[k]: state component k (q then v) is a hub angle or rate, the only ones a
  // JointController reads (PD on the hub angles and rates, eq. 16; a feed-forward from the
  // reference alone).
  std::vector<char> is_joint;
};

/// J = [[0, I], [A_q, A_v]] (2n x 2n, column-major into `jacobian`) for the state (q, v) whose
/// accelerations are `a`, with the equations of motion written r(q, v, a) = ID(q, v, a) - tau(t,
/// q, v) = 0 (eq. 12; ID the inverse dynamics with the elastic, damping and gravity forces, tau
/// the controller's torques), so that [A_q, A_v] = -M(q)^-1 [dr/dq, dr/dv] at fixed a.
///
/// kStiff: dr/dx replaced by its stiff part, [K - dtau/dq, D - dtau/dv]: the modal stiffness and
/// damping of every link (eq. 7) and the controller's feedback. Left out are the derivatives of
/// the inertial, velocity-product and gravity terms, which are not stiff for the deflections of a
/// working arm, so that with BDF's step sizes they change I - gamma J by a few parts in a hundred
/// at most, which the Newton iterations absorb. Exact at rest without gravity; costs a mass matrix
/// and a few controller evaluations.
/// kFiniteDifference: dr/dx by forward differences of the O(N) inverse dynamics, one column per
/// state component (2n + 1 inverse dynamics).
/// Either way dtau/dx comes from forward differences of JointController::jointTorques over the hub
/// angles and rates (the only components it reads), so that its gains, limits and references are
/// included whatever they are; it is zero when `torques_held` (a sampled controller, whose torques
/// are constant between samples). tests/simulate/newton_jacobian_test.cpp checks both against
/// central differences of the forward dynamics.
void newtonJacobian(const Model& model, Workspace& workspace, JointController& controller, double t,
                    const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v,
                    const Eigen::Ref<const Eigen::VectorXd>& a, bool torques_held,
                    NewtonJacobianKind kind, NewtonJacobianWorkspace& scratch,
                    Eigen::Ref<Eigen::MatrixXd> jacobian);

}  // namespace flexarm
