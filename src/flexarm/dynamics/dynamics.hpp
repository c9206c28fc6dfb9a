#pragma once
// Equations of motion of the flexible arm by the DeNOC formulation (paper eqs. 1–10), evaluated
// recursively over the links.
//
// The equations are  I(q) q'' + h(q, q') + g(q) + K q + D q' = Q,  where I is the generalised
// inertia (eq. 6, with the payload's eq. 10a), h the velocity-product vector (eq. 6 and 10b), g the
// generalised gravity force (dV_g/dq, the paper's -tau^g), K and D the modal stiffness (eq. 7) and
// damping, and Q the applied generalised forces (joint torques on the theta rows).
//
// The paper writes I = N_d^T N_l^T M N_l N_d with block matrices over all links. Here the same
// products are taken link by link: N_l's blocks A_{i,i-1} and N_d's blocks P_i are applied as
// recursions from the base to the tip (twists and their rates) and back (wrenches), so each
// evaluation is O(N) (the mass matrix O(N^2), as it has N^2 blocks). Every function writes its
// results into the workspace and allocates nothing.
//
// Conventions (docs/interface.md): q = [theta_1, d_11 .. d_1m, theta_2, ...]; theta_1 from the x
// axis, theta_i from the tangent of link i-1 at its tip; gravity along -y.

#include <Eigen/Core>

#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {

using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;

/// Positions: link frames, origins, tip deflections and slopes, the transfer matrices A_{i,i-1}.
void updateKinematics(const Model& model, Workspace& workspace, const ConstVectorRef& q);

/// Positions and velocities: link twists, link mass matrices M_i (eq. 1) and inertial bias
/// vectors gamma_i (eq. 2), with hub and payload terms.
void updateVelocities(const Model& model, Workspace& workspace, const ConstVectorRef& q,
                      const ConstVectorRef& v);

/// Generalised inertia I(q) + I_p(q) (eqs. 6, 10a) into workspace.mass_matrix (full, symmetric),
/// by composite link inertias.
void massMatrix(const Model& model, Workspace& workspace, const ConstVectorRef& q);

/// The velocity-product vector h(q, v) (eqs. 6, 10b) into workspace.generalized_forces.
void velocityProducts(const Model& model, Workspace& workspace, const ConstVectorRef& q,
                      const ConstVectorRef& v);

/// The generalised gravity force g(q) = dV_gravity/dq into workspace.generalized_forces.
void gravityForces(const Model& model, Workspace& workspace, const ConstVectorRef& q);

/// The elastic and modal-damping forces K q + D v (eq. 7) into `forces` (size n; zero on theta).
void elasticForces(const Model& model, const ConstVectorRef& q, const ConstVectorRef& v,
                   Eigen::Ref<Eigen::VectorXd> forces);

/// Inverse dynamics: the generalised forces Q = I a + h + g + K q + D v that produce the
/// acceleration a, into workspace.generalized_forces.
void inverseDynamics(const Model& model, Workspace& workspace, const ConstVectorRef& q,
                     const ConstVectorRef& v, const ConstVectorRef& a);

/// Forward dynamics: q'' from the applied generalised forces Q (size n; joint torques on the
/// theta rows), including gravity, elasticity and damping, into workspace.accelerations. O(N), by
/// the articulated-body recursion over the DeNOC structure.
void forwardDynamics(const Model& model, Workspace& workspace, const ConstVectorRef& q,
                     const ConstVectorRef& v, const ConstVectorRef& applied_forces);

/// Kinetic energy of links, hubs and payload.
double kineticEnergy(const Model& model, Workspace& workspace, const ConstVectorRef& q,
                     const ConstVectorRef& v);

/// Elastic strain energy (eq. 7).
double elasticEnergy(const Model& model, const ConstVectorRef& q);

/// Gravity potential of links and payload, zero at y = 0.
double gravityEnergy(const Model& model, Workspace& workspace, const ConstVectorRef& q);

/// Position of the last link's tip, deflection included (world frame).
Eigen::Vector2d tipPosition(const Model& model, Workspace& workspace, const ConstVectorRef& q);

/// Jacobian of the tip position with respect to q (2 x n) into workspace.tip_jacobian.
void tipJacobian(const Model& model, Workspace& workspace, const ConstVectorRef& q);

/// Tip deflection u_i(L_i) of every link into `deflections` (size N).
void tipDeflections(const Model& model, const ConstVectorRef& q,
                    Eigen::Ref<Eigen::VectorXd> deflections);

/// Acceleration of the last link's tip in the world frame (m/s^2) for the state (q, v) and the
/// generalised accelerations a (forwardDynamics' workspace.accelerations, or any): the kinematic
/// acceleration d^2 p / dt^2 of tipPosition(q(t)), gravity not included.
Eigen::Vector2d tipAcceleration(const Model& model, Workspace& workspace, const ConstVectorRef& q,
                                const ConstVectorRef& v, const ConstVectorRef& a);

/// The bending moment at every link's root, EI_i w_i''(0) = EI_i phi_i''(0)^T d_i (N m, zero for
/// a rigid link), into `moments` (size N). Positive w'' bends the link's tip toward its frame's
/// +y (counter-clockwise).
void rootMoments(const Model& model, const ConstVectorRef& q, Eigen::Ref<Eigen::VectorXd> moments);

}  // namespace flexarm
