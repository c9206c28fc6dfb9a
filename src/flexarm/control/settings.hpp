#pragma once
// The control law a scenario asks for (its `control:` block), as plain data.

#include <Eigen/Core>

namespace flexarm {

enum class Feedforward { kNone, kRigidInverseDynamics };

struct ControllerSettings {
  Eigen::VectorXd kp;  // N m/rad, one per joint
  Eigen::VectorXd kd;  // N m s/rad
  Feedforward feedforward = Feedforward::kNone;
  Eigen::VectorXd torque_limit;  // N m, one per joint; empty for none
  double sample_rate = 0.0;      // Hz; 0 for a continuous controller
};

}  // namespace flexarm
