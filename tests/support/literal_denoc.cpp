#include "literal_denoc.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <vector>

namespace flexarm::literal {

using Eigen::MatrixXd;
using Eigen::VectorXd;

LiteralDenoc::LiteralDenoc(const Model& model) : model_(model), n_(model.coordinateCount()) {
  for (const LinkModel& link : model.links()) {
    block_offset_.push_back(twist_size_);
    twist_size_ += 3 + link.modes;
  }
}

void LiteralDenoc::assemble(const VectorXd& q, const VectorXd& v) {
  const int links = model_.linkCount();
  const int nb = twist_size_;
  auto offset = [&](int i) { return block_offset_[static_cast<std::size_t>(i)]; };
  auto size = [&](int i) { return 3 + model_.link(i).modes; };

  // N_d = diag(P_i): theta_i' drives the link's angular rate, d_i' its modal rates. It does not
  // depend on the configuration in the links' own frames, so its time derivative is zero.
  n_d_.setZero(nb, n_);
  n_d_rate_.setZero(nb, n_);
  for (int i = 0; i < links; ++i) {
    const LinkModel& link = model_.link(i);
    n_d_(offset(i), link.coordinate_offset) = 1.0;
    for (int j = 0; j < link.modes; ++j) {
      n_d_(offset(i) + 3 + j, link.coordinate_offset + 1 + j) = 1.0;
    }
  }

  // The twist propagation matrices A_{i,i-1} (eq. 4) and their analytic time derivatives. The
  // child's frame is the parent's tip frame turned by psi_i = gamma_{i-1} + theta_i; its origin is
  // the parent's tip at [L, u(L)] in the parent's frame.
  std::vector<MatrixXd> transfer(static_cast<std::size_t>(links));
  std::vector<MatrixXd> transfer_rate(static_cast<std::size_t>(links));
  for (int i = 1; i < links; ++i) {
    const LinkModel& parent = model_.link(i - 1);
    const LinkModel& link = model_.link(i);
    const VectorXd d = q.segment(parent.coordinate_offset + 1, parent.modes);
    const VectorXd d_rate = v.segment(parent.coordinate_offset + 1, parent.modes);
    const double u = parent.tip_shape.dot(d);
    const double u_rate = parent.tip_shape.dot(d_rate);
    const double psi = parent.tip_slope.dot(d) + q(link.coordinate_offset);
    const double psi_rate = parent.tip_slope.dot(d_rate) + v(link.coordinate_offset);
    const double length = parent.parameters.length;
    const double c = std::cos(psi);
    const double s = std::sin(psi);
    const double c_rate = -s * psi_rate;
    const double s_rate = c * psi_rate;
    MatrixXd a = MatrixXd::Zero(size(i), size(i - 1));
    MatrixXd a_rate = MatrixXd::Zero(size(i), size(i - 1));
    a(0, 0) = 1.0;
    a(1, 0) = -c * u + s * length;
    a(1, 1) = c;
    a(1, 2) = s;
    a(2, 0) = s * u + c * length;
    a(2, 1) = -s;
    a(2, 2) = c;
    a_rate(1, 0) = -c_rate * u - c * u_rate + s_rate * length;
    a_rate(1, 1) = c_rate;
    a_rate(1, 2) = s_rate;
    a_rate(2, 0) = s_rate * u + s * u_rate + c_rate * length;
    a_rate(2, 1) = -s_rate;
    a_rate(2, 2) = c_rate;
    for (int j = 0; j < parent.modes; ++j) {
      a(0, 3 + j) = parent.tip_slope(j);
      a(1, 3 + j) = s * parent.tip_shape(j);
      a(2, 3 + j) = c * parent.tip_shape(j);
      a_rate(1, 3 + j) = s_rate * parent.tip_shape(j);
      a_rate(2, 3 + j) = c_rate * parent.tip_shape(j);
    }
    transfer[static_cast<std::size_t>(i)] = a;
    transfer_rate[static_cast<std::size_t>(i)] = a_rate;
  }

  // N_l: identity blocks on the diagonal, block (i, j) = A_{i,i-1} A_{i-1,i-2} ... A_{j+1,j}
  // below it; its derivative by the product rule.
  n_l_ = MatrixXd::Identity(nb, nb);
  n_l_rate_.setZero(nb, nb);
  for (int i = 1; i < links; ++i) {
    const MatrixXd& a = transfer[static_cast<std::size_t>(i)];
    const MatrixXd& a_rate = transfer_rate[static_cast<std::size_t>(i)];
    for (int j = 0; j < i; ++j) {
      const MatrixXd above = n_l_.block(offset(i - 1), offset(j), size(i - 1), size(j));
      const MatrixXd above_rate = n_l_rate_.block(offset(i - 1), offset(j), size(i - 1), size(j));
      n_l_.block(offset(i), offset(j), size(i), size(j)) = a * above;
      n_l_rate_.block(offset(i), offset(j), size(i), size(j)) = a_rate * above + a * above_rate;
    }
  }

  // The twists t = N_l N_d q'.
  const VectorXd twist = n_l_ * (n_d_ * v);

  // M = diag(M_i) (eq. 1 in the plane) and gamma (eq. 2), link by link, from the modal integrals.
  body_mass_.setZero(nb, nb);
  convective_.setZero(nb);
  for (int i = 0; i < links; ++i) {
    const LinkModel& link = model_.link(i);
    const int b = offset(i);
    const int m = link.modes;
    const VectorXd d = q.segment(link.coordinate_offset + 1, m);
    const VectorXd d_rate = v.segment(link.coordinate_offset + 1, m);
    const double omega = twist(b);
    const double vx = twist(b + 1);
    const double vy = twist(b + 2);
    auto mass = body_mass_.block(b, b, 3 + m, 3 + m);
    mass(0, 0) = link.second_moment + d.dot(link.modal_mass * d) + link.parameters.hub_inertia;
    mass(0, 1) = -link.shape_integral.dot(d);
    mass(0, 2) = link.first_moment;
    mass.block(0, 3, 1, m) = link.shape_moment.transpose();
    mass(1, 1) = link.mass;
    mass(2, 2) = link.mass;
    mass.block(2, 3, 1, m) = link.shape_integral.transpose();
    mass.block(3, 3, m, m) = link.modal_mass;
    const MatrixXd upper = mass.triangularView<Eigen::StrictlyUpper>();
    mass += upper.transpose();

    auto gamma = convective_.segment(b, 3 + m);
    gamma(0) = omega * vy * link.shape_integral.dot(d) +
               2.0 * omega * d.dot(link.modal_mass * d_rate) + omega * vx * link.first_moment;
    gamma(1) = -omega * vy * link.mass - omega * omega * link.first_moment -
               2.0 * omega * link.shape_integral.dot(d_rate);
    gamma(2) = omega * vx * link.mass - omega * omega * link.shape_integral.dot(d);
    gamma.segment(3, m) = omega * vx * link.shape_integral - omega * omega * (link.modal_mass * d);
  }

  // The payload at the last link's tip, x = L: its velocity B(L) t_N, the velocity part of its
  // acceleration c(L), and the angular rate of the tip tangent.
  const int last = links - 1;
  const LinkModel& tip_link = model_.link(last);
  const int b = offset(last);
  const int m = tip_link.modes;
  const VectorXd d = q.segment(tip_link.coordinate_offset + 1, m);
  const VectorXd d_rate = v.segment(tip_link.coordinate_offset + 1, m);
  const double u = tip_link.tip_shape.dot(d);
  const double u_rate = tip_link.tip_shape.dot(d_rate);
  const double length = tip_link.parameters.length;
  const double omega = twist(b);
  payload_point_.setZero(2, nb);
  payload_point_(0, b) = -u;
  payload_point_(0, b + 1) = 1.0;
  payload_point_(1, b) = length;
  payload_point_(1, b + 2) = 1.0;
  payload_point_.block(1, b + 3, 1, m) = tip_link.tip_shape.transpose();
  payload_turn_.setZero(nb);
  payload_turn_(b) = 1.0;
  payload_turn_.segment(b + 3, m) = tip_link.tip_slope.transpose();
  payload_bias_.resize(2);
  payload_bias_(0) = -omega * twist(b + 2) - omega * omega * length - 2.0 * omega * u_rate;
  payload_bias_(1) = omega * twist(b + 1) - omega * omega * u;

  // Gravity as an upward acceleration g of the base, in link 1's frame (d'Alembert).
  base_rate_.setZero(nb);
  base_rate_(1) = model_.gravity() * std::sin(q(model_.link(0).coordinate_offset));
  base_rate_(2) = model_.gravity() * std::cos(q(model_.link(0).coordinate_offset));
}

namespace {

// The generalised forces of the payload for a twist rate `rate` of all links (velocity part
// included through `bias`): J^T m_p a_tip + J_r^T J_p alpha_tip.
VectorXd payloadForces(const PayloadParameters& payload, const MatrixXd& point,
                       const Eigen::RowVectorXd& turn, const MatrixXd& coupling,
                       const VectorXd& rate, const Eigen::Vector2d& bias) {
  const MatrixXd jacobian = point * coupling;
  const Eigen::RowVectorXd turn_jacobian = turn * coupling;
  VectorXd forces = payload.mass * jacobian.transpose() * (point * rate + bias);
  forces += payload.inertia * turn_jacobian.transpose() * turn.dot(rate);
  return forces;
}

}  // namespace

const MatrixXd& LiteralDenoc::massMatrix(const VectorXd& q) {
  assemble(q, VectorXd::Zero(n_));
  const MatrixXd coupling = n_l_ * n_d_;  // t = N_l N_d q'
  mass_matrix_ = coupling.transpose() * body_mass_ * coupling;
  // Eq. 10a: I_p = m_p J^T J, with the rotary inertia's J_r^T J_p J_r.
  const MatrixXd jacobian = payload_point_ * coupling;
  const Eigen::RowVectorXd turn_jacobian = payload_turn_ * coupling;
  const PayloadParameters& payload = model_.payload();
  mass_matrix_ += payload.mass * jacobian.transpose() * jacobian;
  mass_matrix_ += payload.inertia * turn_jacobian.transpose() * turn_jacobian;
  return mass_matrix_;
}

const VectorXd& LiteralDenoc::velocityProducts(const VectorXd& q, const VectorXd& v) {
  assemble(q, v);
  const MatrixXd coupling = n_l_ * n_d_;
  // Eq. 6: the velocity part of t' = N_l N_d q'' + (N_l N_d' + N_l' N_d) q'.
  const VectorXd rate = (n_l_ * n_d_rate_ + n_l_rate_ * n_d_) * v;
  velocity_products_ = coupling.transpose() * (body_mass_ * rate + convective_);
  // Eq. 10b, written as the payload's d'Alembert force on its tip acceleration.
  velocity_products_ +=
      payloadForces(model_.payload(), payload_point_, payload_turn_, coupling, rate, payload_bias_);
  return velocity_products_;
}

const VectorXd& LiteralDenoc::gravityForces(const VectorXd& q) {
  assemble(q, VectorXd::Zero(n_));
  const MatrixXd coupling = n_l_ * n_d_;
  // The twist rates that the base's upward acceleration alone produces.
  const VectorXd rate = n_l_ * base_rate_;
  gravity_forces_ = coupling.transpose() * (body_mass_ * rate);
  gravity_forces_ += payloadForces(model_.payload(), payload_point_, payload_turn_, coupling, rate,
                                   Eigen::Vector2d::Zero());
  return gravity_forces_;
}

const VectorXd& LiteralDenoc::forwardDynamics(const VectorXd& q, const VectorXd& v,
                                              const VectorXd& applied) {
  // All of I, h and g from one assembly at (q, v).
  assemble(q, v);
  const PayloadParameters& payload = model_.payload();
  const MatrixXd coupling = n_l_ * n_d_;
  const MatrixXd jacobian = payload_point_ * coupling;
  const Eigen::RowVectorXd turn_jacobian = payload_turn_ * coupling;
  mass_matrix_ = coupling.transpose() * body_mass_ * coupling;
  mass_matrix_ += payload.mass * jacobian.transpose() * jacobian;
  mass_matrix_ += payload.inertia * turn_jacobian.transpose() * turn_jacobian;

  const VectorXd rate = (n_l_ * n_d_rate_ + n_l_rate_ * n_d_) * v;
  velocity_products_ = coupling.transpose() * (body_mass_ * rate + convective_);
  velocity_products_ +=
      payloadForces(payload, payload_point_, payload_turn_, coupling, rate, payload_bias_);

  const VectorXd gravity_rate = n_l_ * base_rate_;
  gravity_forces_ = coupling.transpose() * (body_mass_ * gravity_rate);
  gravity_forces_ += payloadForces(payload, payload_point_, payload_turn_, coupling, gravity_rate,
                                   Eigen::Vector2d::Zero());

  // Eq. 7's strain forces and the modal damping.
  VectorXd rhs = applied - velocity_products_ - gravity_forces_;
  for (const LinkModel& link : model_.links()) {
    const int o = link.coordinate_offset + 1;
    rhs.segment(o, link.modes) -= link.modal_stiffness * q.segment(o, link.modes) +
                                  link.modal_damping * v.segment(o, link.modes);
  }
  accelerations_ = mass_matrix_.llt().solve(rhs);
  return accelerations_;
}

}  // namespace flexarm::literal
