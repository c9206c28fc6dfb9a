#pragma once
// An exact reference for the held arm: with every joint held, a planar arm is a frame of uniform
// Euler–Bernoulli members, clamped at the base, joined rigidly at the held angles, with rigid
// bodies (mass and rotary inertia) at the joints and the tip. The members are inextensible (axial
// stiffness infinite) but keep their axial inertia: each moves rigidly along its axis with the
// transverse motion of the member before it, as flexarm's kinematics have it (docs/model.md).
//
// The natural frequencies come from the exact dynamic stiffness of each member in its own frame
// (the closed-form solution of EI w'''' = rho A omega^2 w between the member's end motions; e.g.
// Banerjee, Computers & Structures 63(1), 1997; Williams and Wittrick, Int. J. Mech. Sci. 12,
// 1970), assembled
// on the frame's independent nodal motions, and the Wittrick–Williams algorithm (Wittrick and
// Williams, Q. J. Mech. Appl. Math. 24(3), 1971): the number of natural frequencies below omega is
//   N(omega) = J_0(omega) + s{K(omega)},
// J_0 the natural frequencies below omega of the members with their ends clamped, s{K} the number
// of negative eigenvalues of the assembled dynamic stiffness. Bisection on N brackets every
// frequency, multiple ones included, so that none can be missed. Nothing of flexarm's modes,
// quadrature or dynamics is used.

#include <Eigen/Core>
#include <vector>

#include "flexarm/model/model.hpp"

namespace flexarm::testing {

/// One member of the frame, from the previous node (the base for the first) to its own end
/// node, and the rigid body fixed at that end node.
struct FrameMember {
  double length = 0.0;             // m
  double mass_per_length = 0.0;    // kg/m
  double flexural_rigidity = 0.0;  // EI, N m^2
  double angle = 0.0;              // absolute angle of its axis from the x axis, rad
  double end_mass = 0.0;           // kg, at its end node
  double end_inertia = 0.0;        // kg m^2, turning with its end node's rotation
};

/// The exact 4 x 4 dynamic stiffness of a uniform Euler–Bernoulli member at circular frequency
/// omega, on its end motions [w(0), w'(0), w(L), w'(L)] in its own frame: the end forces and
/// moments [V_0, M_0, V_L, M_L] that hold the harmonic motion of amplitude d are K d (the sign
/// convention of the static stiffness, to which it tends as omega -> 0).
Eigen::Matrix4d memberDynamicStiffness(const FrameMember& member, double omega);

/// The member's natural frequencies below omega with both ends clamped (the roots of
/// cos(l) cosh(l) = 1), counted in closed form (Wittrick and Williams 1971, eq. for J_m).
int clampedClampedCountBelow(const FrameMember& member, double omega);

class ExactFrame {
 public:
  /// A chain of members, base to tip (at least one; positive lengths, densities and rigidities).
  explicit ExactFrame(std::vector<FrameMember> members);

  /// The frame of `arm` with every joint held at `hub_angles` (the undeformed arm, no gravity):
  /// member i along alpha_i = theta_1 + ... + theta_i; at the end of member i its tip mass and
  /// inertia, the rotor of joint i + 1 (its hub inertia turns with link i + 1's root tangent,
  /// which a held joint fixes to link i's tip), and on the last the payload. The rotor of joint 1
  /// is held still. Every link is a beam of its own EI, whatever its number of modes: throws
  /// std::invalid_argument for a rigid link (0 modes), which the exact frame does not model.
  static ExactFrame heldArm(const ArmParameters& arm, const Eigen::VectorXd& hub_angles);

  [[nodiscard]] const std::vector<FrameMember>& members() const { return members_; }
  /// Number of independent nodal motions: per member, its end's transverse motion relative to
  /// its root (across the member, which is inextensible) and its end's rotation.
  [[nodiscard]] int degreesOfFreedom() const { return 2 * static_cast<int>(members_.size()); }

  /// The assembled dynamic stiffness K(omega) on the independent nodal motions, made
  /// dimensionless by the first member's EI and the frame's total length.
  [[nodiscard]] Eigen::MatrixXd dynamicStiffness(double omega) const;
  /// N(omega): the number of natural frequencies strictly below omega (Wittrick–Williams).
  [[nodiscard]] int countBelow(double omega) const;
  /// The frequency determinant det K(omega) times the members' clamped-clamped denominators
  /// (1 - cos l cosh l) / cosh l, which cancel the poles of K: an analytic function of omega of
  /// order one, vanishing at the natural frequencies.
  [[nodiscard]] double frequencyDeterminant(double omega) const;
  /// The `count` lowest natural frequencies, rad/s, ascending (each bisected on N to a few
  /// parts in 1e15).
  [[nodiscard]] std::vector<double> frequencies(int count) const;

 private:
  std::vector<FrameMember> members_;
  double length_scale_ = 0.0;     // the total length
  double stiffness_scale_ = 0.0;  // the first member's EI
};

}  // namespace flexarm::testing
