#pragma once
// The buffers that the dynamics algorithms fill: one Workspace per thread, sized once from a Model.
// The parts of the link mass matrices that do not depend on the state are written once, by the
// constructor; everything else is written by an algorithm (or one it calls) before it is read, so
// a Workspace carries no state from one call to the next that a caller could depend on, except the
// documented outputs (mass_matrix, accelerations, generalized_forces, ...).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <vector>

#include "flexarm/model/model.hpp"

namespace flexarm {

/// Fixed-capacity storage for one link's extended quantities (size 3 + m); it lives on the stack
/// or inside the workspace, so that the algorithms never touch the heap.
using BodyVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxBodyDimension, 1>;
using BodyMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxBodyDimension, kMaxBodyDimension>;
/// The link's own coordinates [theta_i, d_i1 .. d_im] (size 1 + m).
using JointMatrix = BodyMatrix;
using JointVector = BodyVector;
/// Maps a link's extended twist to the rigid part [omega, v_x, v_y] of its child's twist.
using TransferMatrix = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxBodyDimension>;

/// What the algorithms compute for one link, in the link's own frame: origin at its joint, x axis
/// along the tangent at its root. The extended twist is t = [omega, v_x, v_y, ddot] (paper eq. 1
/// ordering, reduced to the plane).
struct LinkState {
  // Position level.
  double absolute_angle = 0.0;  // alpha_i: angle of the root tangent from the x axis
  double relative_angle = 0.0;  // psi_i = gamma_{i-1} + theta_i: frame i relative to frame i-1
  double cos_relative = 1.0, sin_relative = 0.0;
  double cos_absolute = 1.0, sin_absolute = 0.0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();        // joint position, world frame
  Eigen::Vector2d tip_position = Eigen::Vector2d::Zero();  // world frame
  double tip_deflection = 0.0;                             // u_i(L_i)
  double tip_slope = 0.0;                                  // gamma_i = u_i'(L_i)
  double deflection_integral = 0.0;                        // int rho u dx = c^T d
  /// Geometric stiffening: the tip's axial shortening u_a(L) = -1/2 d^T H_L d and its gradient
  /// H_L d (zero when off).
  double tip_shortening = 0.0;
  BodyVector tip_shortening_gradient;
  /// A_{i+1,i} of paper eq. 4 (its rigid rows; the elastic rows are zero): this link's extended
  /// twist mapped to its child's [omega, v_x, v_y], before adding theta_{i+1}'s rate. Zero on the
  /// last link.
  TransferMatrix transfer;

  // Velocity level.
  BodyVector twist;
  double tip_deflection_rate = 0.0;
  double tip_slope_rate = 0.0;
  Eigen::Vector2d tip_velocity = Eigen::Vector2d::Zero();       // in this link's frame
  Eigen::Vector3d bias_acceleration = Eigen::Vector3d::Zero();  // velocity part of t-dot (rigid)
  Eigen::Vector3d outboard_twist = Eigen::Vector3d::Zero();     // A_{i+1,i} t_i
  BodyMatrix mass;                        // M_i of eq. 1, with the hub inertia and the tip load
  double constant_angular_inertia = 0.0;  // the part of M_i(0, 0) that does not depend on d
  double constant_first_moment = 0.0;     // M_i(0, 2) of the undeformed link (with its tip load)
  /// Geometric stiffening: the constant part of M_i, and the contractions of the model's P and Q
  /// with d that the velocity products reuse (m x m each; docs/model.md): W_kc = sum Q_kb,ce d_b
  /// d_e, S_kb = sum P_a,kb d_a, U_kb = sum P_k,ab d_a.
  BodyMatrix constant_mass;
  BodyMatrix shortening_square_d, coupling_d, coupling_first_d;
  double foreshortened_angular = 0.0;  // -d^T G_t d + 1/4 d^T W d
  BodyVector inertial_bias;            // gamma_i of eq. 2, with the tip load's share

  // Acceleration and force level.
  BodyVector acceleration;                                  // d/dt of the twist's components
  Eigen::Vector3d outboard_rate = Eigen::Vector3d::Zero();  // A_{i+1,i} t-dot_i
  BodyVector wrench;  // inertial wrench of the subtree from this link outward

  // Composite (mass matrix) and articulated-body (forward dynamics) quantities.
  BodyMatrix composite_inertia;
  /// D_i^-1 U_i^T and D_i^-1 u_i of the articulated-body recursion (D_i = P^T I^A P, U_i = rows
  /// 0..2 of I^A P, u_i = Q_i - P^T p^A): what the pass to the tip needs of the pass to the base.
  Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxBodyDimension, 3> solved_coupling;
  JointVector solved_force;
  Eigen::Matrix3d child_inertia = Eigen::Matrix3d::Zero();  // rigid block passed to the parent
  Eigen::Vector3d child_bias = Eigen::Vector3d::Zero();
};

struct Workspace {
  explicit Workspace(const Model& model);

  std::vector<LinkState> links;
  Eigen::MatrixXd mass_matrix;         // massMatrix(): I + I_p of eq. 6
  Eigen::VectorXd generalized_forces;  // inverseDynamics(), velocityProducts(), gravityForces()
  Eigen::VectorXd accelerations;       // forwardDynamics(): q-double-dot
  Eigen::MatrixXd tip_jacobian;        // tipJacobian(): 2 x n
  Eigen::VectorXd zero_velocity;       // all zeros, size n
};

}  // namespace flexarm
