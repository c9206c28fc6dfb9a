#include "flexarm/dynamics/workspace.hpp"

namespace flexarm {

Workspace::Workspace(const Model& model) {
  const int n = model.coordinateCount();
  const int count = model.linkCount();
  links.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const LinkModel& link = model.link(i);
    LinkState& state = links[static_cast<std::size_t>(i)];
    const int m = link.modes;
    const int body = 3 + m;
    state.transfer = TransferMatrix::Zero(3, body);
    state.twist = BodyVector::Zero(body);
    state.inertial_bias = BodyVector::Zero(body);
    state.acceleration = BodyVector::Zero(body);
    state.wrench = BodyVector::Zero(body);
    state.composite_inertia = BodyMatrix::Zero(body, body);
    state.solved_coupling.setZero(1 + m, 3);
    state.solved_force = JointVector::Zero(1 + m);

    // M_i of eq. 1 in the plane, int rho B(x)^T B(x) dx with B(x) = [[-u, 1, 0, 0],
    // [x, 0, 1, phi^T]]: everything but the entries (0, 0) and (0, 1), which depend on the
    // deflection and are written by the algorithms, is a constant of the model.
    BodyMatrix& mass = state.mass;
    mass = BodyMatrix::Zero(body, body);
    state.constant_angular_inertia = link.second_moment + link.parameters.hub_inertia;
    mass(0, 2) = link.first_moment;
    mass(1, 1) = link.mass;
    mass(2, 2) = link.mass;
    for (int j = 0; j < m; ++j) {
      mass(0, 3 + j) = link.shape_moment(j);
      mass(2, 3 + j) = link.shape_integral(j);
      for (int k = 0; k < m; ++k) {
        mass(3 + j, 3 + k) = link.modal_mass(j, k);
      }
    }
    {
      // The tip load (the link's tip mass, and the payload on the last link; eq. 10a): a point
      // mass at r = [L, u(L)] adds m (b_x b_x^T + b_y b_y^T) with b_x = [-u(L), 1, 0, 0],
      // b_y = [L, 0, 1, phi(L)^T]; its rotary inertia adds J b b^T with b = [1, 0, 0, phi'(L)^T].
      // Only the u(L) terms vary.
      const double load = link.tip_load_mass;
      const double load_inertia = link.tip_load_inertia;
      const double length = link.parameters.length;
      state.constant_angular_inertia += load * length * length + load_inertia;
      mass(1, 1) += load;
      mass(0, 2) += load * length;
      mass(2, 2) += load;
      for (int j = 0; j < m; ++j) {
        mass(0, 3 + j) += load * length * link.tip_shape(j) + load_inertia * link.tip_slope(j);
        mass(2, 3 + j) += load * link.tip_shape(j);
        for (int k = 0; k < m; ++k) {
          mass(3 + j, 3 + k) += load * link.tip_shape(j) * link.tip_shape(k) +
                                load_inertia * link.tip_slope(j) * link.tip_slope(k);
        }
      }
    }
    state.constant_first_moment = mass(0, 2);
    state.tip_shortening_gradient = BodyVector::Zero(m);
    mass.triangularView<Eigen::StrictlyLower>() = mass.transpose();
    state.constant_mass = mass;
    state.shortening_square_d = BodyMatrix::Zero(m, m);
    state.coupling_d = BodyMatrix::Zero(m, m);
    state.coupling_first_d = BodyMatrix::Zero(m, m);
  }
  mass_matrix = Eigen::MatrixXd::Zero(n, n);
  generalized_forces = Eigen::VectorXd::Zero(n);
  accelerations = Eigen::VectorXd::Zero(n);
  tip_jacobian = Eigen::MatrixXd::Zero(2, n);
  zero_velocity = Eigen::VectorXd::Zero(n);
}

}  // namespace flexarm
