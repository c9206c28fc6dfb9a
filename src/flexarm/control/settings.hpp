#pragma once
// The control law a scenario asks for (its `control:` block), as plain data. docs/control.md
// states each law.

#include <Eigen/Core>

#include "flexarm/common/names.hpp"

namespace flexarm {

/// What a law adds to its feedback: nothing, or the rigid arm's inverse dynamics of the command.
enum class Feedforward { kNone, kRigidInverseDynamics };
inline constexpr NameTable<Feedforward, 2> kFeedforwardNames{
    {{Feedforward::kNone, "none"}, {Feedforward::kRigidInverseDynamics, "rigid_inverse_dynamics"}}};

enum class ControlLaw {
  kPd,            // PD on the hub angles (paper eq. 16)
  kPdDeflection,  // PD plus feedback of each link's tip deflection and its rate
  kLqr,           // full-state feedback with the LQR gain of the arm linearised at its start
  kPrescribed,    // no law: the joints follow the command exactly (prescribed motion)
};
/// `control.type`'s words.
inline constexpr NameTable<ControlLaw, 4> kControlLawNames{
    {{ControlLaw::kPd, "pd"},
     {ControlLaw::kPdDeflection, "pd_deflection"},
     {ControlLaw::kLqr, "lqr"},
     {ControlLaw::kPrescribed, "prescribed"}}};

/// Weights of the LQR cost  int (y^T W y + tau^T R tau) dt  with the outputs y = [theta_i,
/// u_i(L_i), theta_i', u_i'(L_i)] per link (hub angle, tip deflection and their rates) and a
/// weight on every modal coordinate and rate (`modal`, which keeps modes with no tip deflection in
/// the cost). Empty vectors are zeros.
struct LqrWeights {
  Eigen::VectorXd theta;                // 1/rad^2, per joint
  Eigen::VectorXd tip_deflection;       // 1/m^2, per link
  Eigen::VectorXd dtheta;               // s^2/rad^2
  Eigen::VectorXd tip_deflection_rate;  // s^2/m^2
  double modal = 0.0;                   // on every d_ij and its rate
  Eigen::VectorXd torque;               // R's diagonal, 1/(N m)^2, per joint
};

struct ControllerSettings {
  ControlLaw law = ControlLaw::kPd;
  Eigen::VectorXd kp;  // N m/rad, one per joint
  Eigen::VectorXd kd;  // N m s/rad
  Feedforward feedforward = Feedforward::kNone;
  Eigen::VectorXd torque_limit;  // N m, one per joint; empty for none
  double sample_rate = 0.0;      // Hz; 0 for a continuous controller
  // kPdDeflection: gains on link i's tip deflection u_i(L_i) and its rate, for joint i.
  Eigen::VectorXd deflection_gain;       // N m/m
  Eigen::VectorXd deflection_rate_gain;  // N m s/m
  // kLqr:
  LqrWeights lqr;
};

}  // namespace flexarm
