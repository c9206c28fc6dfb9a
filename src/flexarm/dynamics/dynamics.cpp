#include "flexarm/dynamics/dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace flexarm {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// Rotation of a planar vector by +angle (given its cosine and sine) and by -angle.
Vector2d rotate(double c, double s, const Vector2d& v) {
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}
Vector2d rotateBack(double c, double s, const Vector2d& v) {
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y()};
}

std::size_t index(int i) {
  return static_cast<std::size_t>(i);
}

// The public entries check what they are given: a vector of the wrong size would otherwise be
// read and written past its end in a Release build (Eigen's own checks are assertions).
void requireSize(Eigen::Index size, Eigen::Index expected, const char* what, const char* entry) {
  if (size != expected) {
    throw std::invalid_argument(std::string(entry) + ": " + what + " has " + std::to_string(size) +
                                " entries, the model " + std::to_string(expected));
  }
}
void requireCoordinates(const Model& model, const ConstVectorRef& x, const char* what,
                        const char* entry) {
  requireSize(x.size(), model.coordinateCount(), what, entry);
}
void requireWorkspace(const Model& model, const Workspace& workspace, const char* entry) {
  if (static_cast<int>(workspace.links.size()) != model.linkCount() ||
      workspace.accelerations.size() != model.coordinateCount()) {
    throw std::invalid_argument(std::string(entry) +
                                ": the workspace was made for another model (Workspace(model))");
  }
}

// The per-link work is written once, for a compile-time number of modes M (0 to 4, the sizes that
// matter in practice, where Eigen unrolls the 3 + M blocks), and for a run-time number
// (Eigen::Dynamic, up to kMaxModesPerLink, in the fixed-capacity storage). Sizes<M> names the
// block types; withModes(m, f) calls f with the matching M.
template <int M>
struct Sizes {
  static constexpr bool kFixed = M != Eigen::Dynamic;
  static constexpr int kBody = kFixed ? 3 + M : Eigen::Dynamic;
  static constexpr int kJoint = kFixed ? 1 + M : Eigen::Dynamic;
  static constexpr int kMaxModes = kFixed ? M : kMaxModesPerLink;
  static constexpr int kMaxBody = kFixed ? 3 + M : kMaxBodyDimension;
  static constexpr int kMaxJoint = kFixed ? 1 + M : 1 + kMaxModesPerLink;
  using ModeVector = Eigen::Matrix<double, M, 1, 0, kMaxModes, 1>;
  using BodyVec = Eigen::Matrix<double, kBody, 1, 0, kMaxBody, 1>;
  using BodyMat = Eigen::Matrix<double, kBody, kBody, 0, kMaxBody, kMaxBody>;
  using JointVec = Eigen::Matrix<double, kJoint, 1, 0, kMaxJoint, 1>;
  using JointMat = Eigen::Matrix<double, kJoint, kJoint, 0, kMaxJoint, kMaxJoint>;
  using Coupling = Eigen::Matrix<double, 3, kJoint, 0, 3, kMaxJoint>;
  using SolvedCoupling = Eigen::Matrix<double, kJoint, 3, 0, kMaxJoint, 3>;
  // Views of the model's and the workspace's contiguous storage with the compile-time sizes.
  using ModeMap = Eigen::Map<const Eigen::Matrix<double, M, 1>>;
  using ModeMatrixMap = Eigen::Map<const Eigen::Matrix<double, M, M>>;
  using BodyVecMap = Eigen::Map<Eigen::Matrix<double, kBody, 1>>;
  using BodyMatMap = Eigen::Map<Eigen::Matrix<double, kBody, kBody>>;
  using TransferMap = Eigen::Map<Eigen::Matrix<double, 3, kBody>>;
  using JointVecMap = Eigen::Map<Eigen::Matrix<double, kJoint, 1>>;
  using SolvedCouplingMap = Eigen::Map<Eigen::Matrix<double, kJoint, 3>>;
};

template <typename F>
void withModes(int m, F&& f) {
  switch (m) {
    case 0:
      f(std::integral_constant<int, 0>{});
      break;
    case 1:
      f(std::integral_constant<int, 1>{});
      break;
    case 2:
      f(std::integral_constant<int, 2>{});
      break;
    case 3:
      f(std::integral_constant<int, 3>{});
      break;
    case 4:
      f(std::integral_constant<int, 4>{});
      break;
    default:
      f(std::integral_constant<int, Eigen::Dynamic>{});
      break;
  }
}

// x^T A x for a model matrix A, in plain loops (no temporary of run-time size).
double quadraticForm(const Eigen::MatrixXd& a, const Eigen::Ref<const Eigen::VectorXd>& x) {
  double sum = 0.0;
  for (Eigen::Index r = 0; r < x.size(); ++r) {
    double row = 0.0;
    for (Eigen::Index k = 0; k < x.size(); ++k) {
      row += a(r, k) * x(k);
    }
    sum += row * x(r);
  }
  return sum;
}

// The twist rate of link 1 from the base: the base is given an upward acceleration g so that
// gravity acts on every link and the payload without a separate force term (equivalent, by
// d'Alembert, to gravity along -y).
Vector3d baseAcceleration(const Model& model, const LinkState& first) {
  const double g = model.gravity();
  return {0.0, g * first.sin_absolute, g * first.cos_absolute};
}

// The deflection-dependent entries of M_i (eq. 1): int rho (x^2 + u^2) dx + J_hub (+ the tip
// load) on omega, and -int rho u dx (+ the tip load) coupling omega with v_x. The rest is constant
// (Workspace), unless the links foreshorten (foreshortenedLinkMass).
template <int M>
void updateLinkMass(const Model& model, const LinkModel& link, LinkState& state,
                    const ConstVectorRef& q);

// With geometric stiffening a point of the link sits at [x + u_a(x), u(x)], u_a = -1/2 d^T H(x) d,
// and moves with B(x) = [[-u, 1, 0, -(H d)^T], [x + u_a, 0, 1, phi^T]]: M_i = int rho B^T B dx
// (and the tip load's m B(L)^T B(L)) gains, exactly (docs/model.md, "Geometric stiffening"):
//   M_ww     += -d^T G_t d + 1/4 d^T W d        M_w,vy  += -1/2 d^T H_t d
//   M_w,ddot += S d - 1/2 U d                   M_vx,ddot = -(H_t d)^T
//   M_ddot,ddot += W,
// with the contractions W, S, U of the model's P and Q with d, which the velocity products reuse.
template <int M>
void foreshortenedLinkMass(const LinkModel& link, LinkState& state,
                           const Eigen::Ref<const Eigen::Matrix<double, M, 1>>& d) {
  using S = Sizes<M>;
  const int m = link.modes;
  const double* p = link.foreshortening_coupling.data();
  const double* qt = link.foreshortening_square.data();
  BodyMatrix& w = state.shortening_square_d;
  BodyMatrix& s = state.coupling_d;
  BodyMatrix& u = state.coupling_first_d;
  for (int k = 0; k < m; ++k) {
    for (int b = 0; b < m; ++b) {
      double sum_s = 0.0;
      double sum_u = 0.0;
      for (int a = 0; a < m; ++a) {
        sum_s += p[(a * m + k) * m + b] * d(a);
        sum_u += p[(k * m + a) * m + b] * d(a);
      }
      s(k, b) = sum_s;
      u(k, b) = sum_u;
      double sum_w = 0.0;
      for (int c = 0; c < m; ++c) {
        for (int e = 0; e < m; ++e) {
          sum_w += qt[((k * m + c) * m + b) * m + e] * d(c) * d(e);
        }
      }
      w(k, b) = sum_w;
    }
  }
  const typename S::ModeMatrixMap moment(link.foreshortening_moment.data(), m, m);
  const typename S::ModeMatrixMap shortening(link.foreshortening_mass.data(), m, m);
  const typename S::ModeVector shortened = shortening * d;
  const typename S::ModeVector moment_d = moment * d;
  BodyMatrix& mass = state.mass;
  mass = state.constant_mass;
  double w_dd = 0.0;
  for (int a = 0; a < m; ++a) {
    for (int c = 0; c < m; ++c) {
      w_dd += d(a) * w(a, c) * d(c);
      mass(3 + a, 3 + c) += w(a, c);
    }
  }
  state.foreshortened_angular = -d.dot(moment_d) + 0.25 * w_dd;
  mass(0, 2) = state.constant_first_moment - 0.5 * d.dot(shortened);
  mass(2, 0) = mass(0, 2);
  for (int k = 0; k < m; ++k) {
    double coupling = 0.0;
    for (int b = 0; b < m; ++b) {
      coupling += (s(k, b) - 0.5 * u(k, b)) * d(b);
    }
    mass(0, 3 + k) += coupling;
    mass(3 + k, 0) = mass(0, 3 + k);
    mass(1, 3 + k) = -shortened(k);
    mass(3 + k, 1) = -shortened(k);
  }
}

template <int M>
void updateLinkMass(const Model& model, const LinkModel& link, LinkState& state,
                    const ConstVectorRef& q) {
  using S = Sizes<M>;
  const int m = link.modes;
  const auto d = q.template segment<M>(link.coordinate_offset + 1, m);
  const typename S::ModeMatrixMap modal_mass(link.modal_mass.data(), m, m);
  const typename S::ModeMap shape_integral(link.shape_integral.data(), m);
  const typename S::ModeVector modal_deflection = modal_mass * d;
  state.deflection_integral = shape_integral.dot(d);
  const double u = state.tip_deflection;
  const double load = link.tip_load_mass;
  double angular = state.constant_angular_inertia + d.dot(modal_deflection) + load * u * u;
  const double coupling = -state.deflection_integral - load * u;
  BodyMatrix& mass = state.mass;
  if (model.geometricStiffening() && m > 0) {
    foreshortenedLinkMass<M>(link, state, d);
    angular += state.foreshortened_angular;
  }
  mass(0, 0) = angular;
  mass(0, 1) = coupling;
  mass(1, 0) = coupling;
}

// Positions and the link mass matrices, for every link.
void updateInertias(const Model& model, Workspace& workspace, const ConstVectorRef& q) {
  updateKinematics(model, workspace, q);
  const int links = model.linkCount();
  for (int i = 0; i < links; ++i) {
    const LinkModel& link = model.link(i);
    withModes(link.modes, [&](auto modes) {
      updateLinkMass<decltype(modes)::value>(model, link, workspace.links[index(i)], q);
    });
  }
}

// Velocity level of link i: its twist, the velocity part of its twist rate, gamma_i of eq. 2 (with
// the payload's share), and its tip's velocity; then the rigid twist it hands to its child.
template <int M>
void updateLinkRates(const Model& model, Workspace& workspace, int i, const ConstVectorRef& q,
                     const ConstVectorRef& v) {
  using S = Sizes<M>;
  const LinkModel& link = model.link(i);
  LinkState& state = workspace.links[index(i)];
  const int links = model.linkCount();
  const int o = link.coordinate_offset;
  const int m = link.modes;
  const auto d = q.template segment<M>(o + 1, m);
  const auto d_rate = v.template segment<M>(o + 1, m);
  const typename S::ModeMatrixMap modal_mass(link.modal_mass.data(), m, m);
  const typename S::ModeMap shape_integral(link.shape_integral.data(), m);
  const typename S::ModeMap tip_shape(link.tip_shape.data(), m);
  const typename S::ModeMap tip_slope(link.tip_slope.data(), m);
  typename S::BodyVecMap t(state.twist.data(), 3 + m);
  if (i == 0) {
    t(0) = v(o);
    t(1) = 0.0;
    t(2) = 0.0;
    state.bias_acceleration.setZero();
  } else {
    const LinkState& parent = workspace.links[index(i - 1)];
    t(0) = parent.outboard_twist(0) + v(o);
    t(1) = parent.outboard_twist(1);
    t(2) = parent.outboard_twist(2);
    // Velocity part of the twist rate (the A-dot and R-dot terms of t-dot = N q'' + N-dot q'):
    // the tip's velocity changes direction with the parent's deflection rate, and the frame
    // turns relative to the parent at psi-dot = gamma-dot_{i-1} + theta-dot_i.
    const double psi_rate = parent.tip_slope_rate + v(o);
    // With geometric stiffening the tip's velocity in the parent's frame also has the terms
    // -d^T H_L d-dot (x) and omega u_a(L) (y), whose rates add -d-dot^T H_L d-dot and
    // -omega d^T H_L d-dot.
    const LinkModel& parent_link = model.link(i - 1);
    const double shortening_rate = parent_link.modes > 0
                                       ? -parent.tip_shortening_gradient.dot(v.segment(
                                             parent_link.coordinate_offset + 1, parent_link.modes))
                                       : 0.0;
    const double shortening_acceleration =
        model.geometricStiffening()
            ? -quadraticForm(parent_link.foreshortening_tip,
                             v.segment(parent_link.coordinate_offset + 1, parent_link.modes))
            : 0.0;
    const Vector2d tip_bias(-parent.twist(0) * parent.tip_deflection_rate + shortening_acceleration,
                            parent.twist(0) * shortening_rate);
    const Vector2d turning(parent.tip_velocity.y(), -parent.tip_velocity.x());
    const Vector2d bias =
        rotateBack(state.cos_relative, state.sin_relative, tip_bias + psi_rate * turning);
    state.bias_acceleration = Vector3d(0.0, bias.x(), bias.y());
  }
  t.template segment<M>(3, m) = d_rate;
  const double omega = t(0);
  const double vx = t(1);
  const double vy = t(2);
  const double length = link.parameters.length;
  state.tip_deflection_rate = tip_shape.dot(d_rate);
  state.tip_slope_rate = tip_slope.dot(d_rate);
  // The tip's velocity in this frame: [v_x - omega u - d^T H_L d-dot, v_y + omega (L + u_a(L)) +
  // u-dot] (the foreshortening terms zero without geometric stiffening).
  const double shortening_rate = m > 0 ? -state.tip_shortening_gradient.head(m).dot(d_rate) : 0.0;
  state.tip_velocity =
      Vector2d(vx - omega * state.tip_deflection + shortening_rate,
               vy + omega * (length + state.tip_shortening) + state.tip_deflection_rate);

  // gamma_i of eq. 2: int rho B^T c dx with the velocity part of the acceleration of a point,
  // c(x) = [-omega v_y - omega^2 x - 2 omega u-dot, omega v_x - omega^2 u] (centripetal and
  // Coriolis terms in the rotating frame).
  const typename S::ModeVector modal_deflection = modal_mass * d;
  const double deflection_rate_integral = shape_integral.dot(d_rate);  // int rho u-dot dx
  const double mixed = modal_deflection.dot(d_rate);                   // int rho u u-dot dx
  const double moment = state.deflection_integral;                     // int rho u dx
  typename S::BodyVecMap bias(state.inertial_bias.data(), 3 + m);
  bias(0) = omega * vy * moment + 2.0 * omega * mixed + omega * vx * link.first_moment;
  bias(1) = -omega * vy * link.mass - omega * omega * link.first_moment -
            2.0 * omega * deflection_rate_integral;
  bias(2) = omega * vx * link.mass - omega * omega * moment;
  bias.template segment<M>(3, m) =
      (omega * vx) * shape_integral - (omega * omega) * modal_deflection;
  // The tip load (the link's tip mass; the payload on the last link, eqs. 8–10): a point mass at
  // the tip, r = [L, u(L)] in this frame, with the same B and c evaluated at x = L: it adds
  // m (c_x b_x + c_y b_y), b_x = [-u, 1, 0, 0], b_y = [L, 0, 1, phi(L)^T]. Its rotary inertia has
  // no velocity-product term in this frame.
  const double load = link.tip_load_mass;
  if (load > 0.0) {
    const double c_x =
        -omega * vy - omega * omega * length - 2.0 * omega * state.tip_deflection_rate;
    const double c_y = omega * vx - omega * omega * state.tip_deflection;
    bias(0) += load * (-c_x * state.tip_deflection + c_y * length);
    bias(1) += load * c_x;
    bias(2) += load * c_y;
    bias.template segment<M>(3, m) += (load * c_y) * tip_shape;
  }
  if (model.geometricStiffening() && m > 0) {
    // The foreshortening's share of gamma_i = int rho B^T c dx, where the velocity part of a
    // point's acceleration gains c_x += -omega^2 u_a - d-dot^T H d-dot and
    // c_y += -2 omega d^T H d-dot (docs/model.md): exactly, through the model's P and Q and the
    // contractions foreshortenedLinkMass left (W, S, U), and two more with d-dot.
    const typename S::ModeMatrixMap moment(link.foreshortening_moment.data(), m, m);
    const typename S::ModeMatrixMap shortening(link.foreshortening_mass.data(), m, m);
    const typename S::ModeVector moment_d = moment * d;
    const typename S::ModeVector shortening_d = shortening * d;
    const typename S::ModeVector shortening_rate = shortening * d_rate;
    const double* p = link.foreshortening_coupling.data();
    const double* qt = link.foreshortening_square.data();
    const BodyMatrix& w = state.shortening_square_d;
    const BodyMatrix& coupling = state.coupling_d;
    const BodyMatrix& coupling_first = state.coupling_first_d;
    double rate_s_rate = 0.0;  // I1 = int rho u (d-dot^T H d-dot)
    double d_w_rate = 0.0;     // d^T W d-dot = -2 int rho u_a (d^T H d-dot)
    for (int a = 0; a < m; ++a) {
      for (int b = 0; b < m; ++b) {
        rate_s_rate += d_rate(a) * coupling(a, b) * d_rate(b);
        d_w_rate += d(a) * w(a, b) * d_rate(b);
      }
    }
    const double d_h_d = d.dot(shortening_d);
    bias(0) += rate_s_rate - 2.0 * omega * d_rate.dot(moment_d) - 0.5 * omega * vx * d_h_d +
               omega * d_w_rate;
    bias(1) += -d_rate.dot(shortening_rate) + 0.5 * omega * omega * d_h_d;
    bias(2) += -2.0 * omega * d_rate.dot(shortening_d);
    for (int k = 0; k < m; ++k) {
      // W1 = R d with R_kb = sum Q_kb,ce d-dot_c d-dot_e; V3 = S' d with S'_kb = sum P_a,kb
      // d-dot_a; V1 = U d-dot; W2 = -1/2 W d.
      double w1 = 0.0;
      double v3 = 0.0;
      double v1 = 0.0;
      double w2 = 0.0;
      for (int b = 0; b < m; ++b) {
        double r = 0.0;
        double s_rate = 0.0;
        for (int c = 0; c < m; ++c) {
          s_rate += p[(c * m + k) * m + b] * d_rate(c);
          for (int e = 0; e < m; ++e) {
            r += qt[((k * m + b) * m + c) * m + e] * d_rate(c) * d_rate(e);
          }
        }
        w1 += r * d(b);
        v3 += s_rate * d(b);
        v1 += coupling_first(k, b) * d_rate(b);
        w2 += -0.5 * w(k, b) * d(b);
      }
      bias(3 + k) += omega * vy * shortening_d(k) + omega * omega * (moment_d(k) + w2) +
                     2.0 * omega * (v3 - v1) + w1;
    }
  }
  if (i + 1 < links) {
    const typename S::TransferMap transfer(state.transfer.data(), 3, 3 + m);
    state.outboard_twist.noalias() = transfer * t;
  }
}

void updateRates(const Model& model, Workspace& workspace, const ConstVectorRef& q,
                 const ConstVectorRef& v) {
  for (int i = 0; i < model.linkCount(); ++i) {
    withModes(model.link(i).modes, [&](auto modes) {
      updateLinkRates<decltype(modes)::value>(model, workspace, i, q, v);
    });
  }
}

}  // namespace

void updateKinematics(const Model& model, Workspace& workspace, const ConstVectorRef& q) {
  requireWorkspace(model, workspace, "updateKinematics");
  requireCoordinates(model, q, "q", "updateKinematics");
  const int links = model.linkCount();
  for (int i = 0; i < links; ++i) {
    const LinkModel& link = model.link(i);
    LinkState& state = workspace.links[index(i)];
    const int o = link.coordinate_offset;
    const int m = link.modes;
    const double theta = q(o);
    const auto d = q.segment(o + 1, m);
    if (i == 0) {
      state.relative_angle = theta;
      state.absolute_angle = theta;
      state.cos_relative = std::cos(theta);
      state.sin_relative = std::sin(theta);
      state.cos_absolute = state.cos_relative;
      state.sin_absolute = state.sin_relative;
      state.origin.setZero();
    } else {
      LinkState& parent = workspace.links[index(i - 1)];
      const LinkModel& parent_link = model.link(i - 1);
      // The paper's rotation Q_gamma: link i starts along the tangent at link i-1's tip.
      state.relative_angle = parent.tip_slope + theta;
      state.absolute_angle = parent.absolute_angle + state.relative_angle;
      state.origin = parent.tip_position;
      const double c = std::cos(state.relative_angle);
      const double s = std::sin(state.relative_angle);
      state.cos_relative = c;
      state.sin_relative = s;
      state.cos_absolute = parent.cos_absolute * c - parent.sin_absolute * s;
      state.sin_absolute = parent.sin_absolute * c + parent.cos_absolute * s;
      // A_{i,i-1}, kept by the parent: omega_i = omega_{i-1} + phi'(L)^T ddot_{i-1} (+ theta_i
      // rate); v_i = R(-psi_i) [v_{i-1} + omega_{i-1} k x r_tip + phi(L)^T ddot_{i-1} e_y], the
      // tip velocity in the parent's frame being [v_x - omega u, v_y + omega L + phi^T ddot].
      // With geometric stiffening the tip is at [L + u_a(L), u] and moves by -(H_L d)^T d-dot
      // along the parent's x axis as well.
      const double length = parent_link.parameters.length + parent.tip_shortening;
      const double u = parent.tip_deflection;
      TransferMatrix& a = parent.transfer;
      a(0, 0) = 1.0;
      a(0, 1) = 0.0;
      a(0, 2) = 0.0;
      a(1, 0) = c * (-u) + s * length;
      a(1, 1) = c;
      a(1, 2) = s;
      a(2, 0) = -s * (-u) + c * length;
      a(2, 1) = -s;
      a(2, 2) = c;
      for (int j = 0; j < parent_link.modes; ++j) {
        const double along = -parent.tip_shortening_gradient(j);
        a(0, 3 + j) = parent_link.tip_slope(j);
        a(1, 3 + j) = c * along + s * parent_link.tip_shape(j);
        a(2, 3 + j) = -s * along + c * parent_link.tip_shape(j);
      }
    }
    state.tip_deflection = link.tip_shape.dot(d);
    state.tip_slope = link.tip_slope.dot(d);
    if (model.geometricStiffening() && m > 0) {
      // u_a(L) = -1/2 d^T H_L d, and its gradient H_L d (plain loops: no temporary).
      double shortening = 0.0;
      for (int r = 0; r < m; ++r) {
        double row = 0.0;
        for (int k = 0; k < m; ++k) {
          row += link.foreshortening_tip(r, k) * d(k);
        }
        state.tip_shortening_gradient(r) = row;
        shortening += row * d(r);
      }
      state.tip_shortening = -0.5 * shortening;
    }
    state.tip_position =
        state.origin +
        rotate(state.cos_absolute, state.sin_absolute,
               Vector2d(link.parameters.length + state.tip_shortening, state.tip_deflection));
  }
}

void updateVelocities(const Model& model, Workspace& workspace, const ConstVectorRef& q,
                      const ConstVectorRef& v) {
  requireWorkspace(model, workspace, "updateVelocities");
  requireCoordinates(model, q, "q", "updateVelocities");
  requireCoordinates(model, v, "v", "updateVelocities");
  updateInertias(model, workspace, q);
  updateRates(model, workspace, q, v);
}

namespace {

// The Newton–Euler recursion of eq. 5 for given twists (already in the workspace): twist rates
// from the base outward, then wrenches inward, projected onto each link's coordinates. With
// `with_gravity` the base accelerates upward at g.
template <int M>
void newtonEulerOutward(const Model& model, Workspace& workspace, int i, const ConstVectorRef& a,
                        bool with_gravity, bool with_velocity_terms) {
  using S = Sizes<M>;
  const LinkModel& link = model.link(i);
  LinkState& state = workspace.links[index(i)];
  const int o = link.coordinate_offset;
  const int m = link.modes;
  Vector3d rigid = Vector3d::Zero();
  if (i == 0) {
    if (with_gravity) {
      rigid = baseAcceleration(model, state);
    }
  } else {
    rigid = workspace.links[index(i - 1)].outboard_rate;
    if (with_velocity_terms) {
      rigid += state.bias_acceleration;
    }
  }
  typename S::BodyVecMap rate(state.acceleration.data(), 3 + m);
  rate(0) = rigid(0) + a(o);
  rate(1) = rigid(1);
  rate(2) = rigid(2);
  rate.template segment<M>(3, m) = a.template segment<M>(o + 1, m);
  const typename S::BodyMatMap mass(state.mass.data(), 3 + m, 3 + m);
  typename S::BodyVecMap wrench(state.wrench.data(), 3 + m);
  wrench.noalias() = mass * rate;
  if (with_velocity_terms) {
    wrench += typename S::BodyVecMap(state.inertial_bias.data(), 3 + m);
  }
  if (i + 1 < model.linkCount()) {
    const typename S::TransferMap transfer(state.transfer.data(), 3, 3 + m);
    state.outboard_rate.noalias() = transfer * rate;
  }
}

template <int M>
void newtonEulerInward(const Model& model, Workspace& workspace, int i) {
  using S = Sizes<M>;
  const LinkModel& link = model.link(i);
  LinkState& state = workspace.links[index(i)];
  const int m = link.modes;
  typename S::BodyVecMap wrench(state.wrench.data(), 3 + m);
  if (i + 1 < model.linkCount()) {
    // A_{i+1,i}^T w: the force and moment that the child applies at the tip, as generalised
    // forces of this link's extended coordinates (moment about the joint, force, work on modes).
    const typename S::TransferMap transfer(state.transfer.data(), 3, 3 + m);
    wrench.noalias() += transfer.transpose() * workspace.links[index(i + 1)].wrench.head<3>();
  }
  // P_i^T: theta_i takes the moment on omega, d_ij the elastic components.
  const int o = link.coordinate_offset;
  workspace.generalized_forces(o) = wrench(0);
  workspace.generalized_forces.template segment<M>(o + 1, m) = wrench.template segment<M>(3, m);
}

void recursiveNewtonEuler(const Model& model, Workspace& workspace, const ConstVectorRef& a,
                          bool with_gravity, bool with_velocity_terms) {
  const int links = model.linkCount();
  for (int i = 0; i < links; ++i) {
    withModes(model.link(i).modes, [&](auto modes) {
      newtonEulerOutward<decltype(modes)::value>(model, workspace, i, a, with_gravity,
                                                 with_velocity_terms);
    });
  }
  for (int i = links - 1; i >= 0; --i) {
    withModes(model.link(i).modes,
              [&](auto modes) { newtonEulerInward<decltype(modes)::value>(model, workspace, i); });
  }
}

// Composite inertia of link i and everything outboard with the outboard joints locked:
// I^c_i = M_i + A_{i+1,i}^T [I^c_{i+1}]_rigid A_{i+1,i} (with the child's own coordinates locked
// only its rigid twist follows the parent).
template <int M>
void compositeInertia(const Model& model, Workspace& workspace, int i) {
  using S = Sizes<M>;
  LinkState& state = workspace.links[index(i)];
  const int b = 3 + model.link(i).modes;
  typename S::BodyMatMap composite(state.composite_inertia.data(), b, b);
  composite = typename S::BodyMatMap(state.mass.data(), b, b);
  if (i + 1 < model.linkCount()) {
    const LinkState& child = workspace.links[index(i + 1)];
    const typename S::TransferMap transfer(state.transfer.data(), 3, b);
    const Eigen::Matrix3d child_rigid = child.composite_inertia.topLeftCorner<3, 3>();
    const Eigen::Matrix<double, 3, S::kBody, 0, 3, S::kMaxBody> weighted = child_rigid * transfer;
    composite.noalias() += transfer.transpose() * weighted;
  }
}

// The generalised forces that unit accelerations of one link's coordinates need, carried as the
// rigid wrench rows of the force F = I^c P (3 x columns).
using RigidForce = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 1 + kMaxModesPerLink>;

}  // namespace

void velocityProducts(const Model& model, Workspace& workspace, const ConstVectorRef& q,
                      const ConstVectorRef& v) {
  requireWorkspace(model, workspace, "velocityProducts");
  requireCoordinates(model, q, "q", "velocityProducts");
  requireCoordinates(model, v, "v", "velocityProducts");
  updateVelocities(model, workspace, q, v);
  recursiveNewtonEuler(model, workspace, workspace.zero_velocity, false, true);
}

void gravityForces(const Model& model, Workspace& workspace, const ConstVectorRef& q) {
  requireWorkspace(model, workspace, "gravityForces");
  requireCoordinates(model, q, "q", "gravityForces");
  updateInertias(model, workspace, q);
  recursiveNewtonEuler(model, workspace, workspace.zero_velocity, true, false);
}

namespace {

// forces(o + 1 ..) += K_i q_i + D_i q̇_i over link i's modes (eq. 7). Plain loops: Eigen's product
// of the model's dynamic m × m matrices goes through its general matrix-vector kernel, a call
// costlier than the few multiplications of two modes.
void addModalForces(const LinkModel& link, const ConstVectorRef& q, const ConstVectorRef& v,
                    Eigen::Ref<Eigen::VectorXd> forces) {
  const int o = link.coordinate_offset + 1;
  for (int r = 0; r < link.modes; ++r) {
    double sum = 0.0;
    for (int k = 0; k < link.modes; ++k) {
      sum += link.modal_stiffness(r, k) * q(o + k) + link.modal_damping(r, k) * v(o + k);
    }
    forces(o + r) += sum;
  }
}

}  // namespace

void elasticForces(const Model& model, const ConstVectorRef& q, const ConstVectorRef& v,
                   Eigen::Ref<Eigen::VectorXd> forces) {
  requireCoordinates(model, q, "q", "elasticForces");
  requireCoordinates(model, v, "v", "elasticForces");
  requireSize(forces.size(), model.coordinateCount(), "forces", "elasticForces");
  for (const LinkModel& link : model.links()) {
    forces.segment(link.coordinate_offset, 1 + link.modes).setZero();
    addModalForces(link, q, v, forces);
  }
}

void inverseDynamics(const Model& model, Workspace& workspace, const ConstVectorRef& q,
                     const ConstVectorRef& v, const ConstVectorRef& a) {
  requireWorkspace(model, workspace, "inverseDynamics");
  requireCoordinates(model, q, "q", "inverseDynamics");
  requireCoordinates(model, v, "v", "inverseDynamics");
  requireCoordinates(model, a, "a", "inverseDynamics");
  updateVelocities(model, workspace, q, v);
  recursiveNewtonEuler(model, workspace, a, true, true);
  for (const LinkModel& link : model.links()) {
    addModalForces(link, q, v, workspace.generalized_forces);
  }
}

void massMatrix(const Model& model, Workspace& workspace, const ConstVectorRef& q) {
  requireWorkspace(model, workspace, "massMatrix");
  requireCoordinates(model, q, "q", "massMatrix");
  updateInertias(model, workspace, q);
  const int links = model.linkCount();
  for (int i = links - 1; i >= 0; --i) {
    withModes(model.link(i).modes,
              [&](auto modes) { compositeInertia<decltype(modes)::value>(model, workspace, i); });
  }
  Eigen::MatrixXd& mass_matrix = workspace.mass_matrix;
  for (int i = 0; i < links; ++i) {
    const LinkModel& link = model.link(i);
    const LinkState& state = workspace.links[index(i)];
    const BodyMatrix& composite = state.composite_inertia;
    const int o = link.coordinate_offset;
    const int m = link.modes;
    const int nj = 1 + m;
    // Diagonal block P_i^T I^c_i P_i (upper triangle, mirrored: symmetric to the last bit).
    for (int c = 0; c < nj; ++c) {
      const int cc = c == 0 ? 0 : 2 + c;
      for (int r = 0; r <= c; ++r) {
        const double value = composite(r == 0 ? 0 : 2 + r, cc);
        mass_matrix(o + r, o + c) = value;
        mass_matrix(o + c, o + r) = value;
      }
    }
    // The force F = I^c_i P_i that the link's coordinates need, carried to each ancestor j - 1 by
    // A_{j,j-1}^T and projected on its coordinates. Only F's rigid rows travel; A's structure,
    // [[1, 0, 0, phi'^T], [a10, c, s, s phi^T + c a^T], [a20, -s, c, c phi^T - s a^T]] with
    // a = -H_L d (zero without geometric stiffening), is used as it is.
    RigidForce force(3, nj);
    for (int c = 0; c < nj; ++c) {
      force.col(c) = composite.col(c == 0 ? 0 : 2 + c).head<3>();
    }
    for (int j = i; j > 0; --j) {
      const LinkModel& parent_link = model.link(j - 1);
      const LinkState& parent = workspace.links[index(j - 1)];
      const TransferMatrix& a = parent.transfer;
      const double a10 = a(1, 0), a20 = a(2, 0), c = a(1, 1), s = a(1, 2);
      const int po = parent_link.coordinate_offset;
      for (int col = 0; col < nj; ++col) {
        const double f0 = force(0, col), f1 = force(1, col), f2 = force(2, col);
        const double moment = f0 + a10 * f1 + a20 * f2;
        const double along = c * f1 - s * f2;
        const double across = s * f1 + c * f2;
        mass_matrix(po, o + col) = moment;
        mass_matrix(o + col, po) = moment;
        for (int k = 0; k < parent_link.modes; ++k) {
          const double value = parent_link.tip_slope(k) * f0 + parent_link.tip_shape(k) * across -
                               parent.tip_shortening_gradient(k) * along;
          mass_matrix(po + 1 + k, o + col) = value;
          mass_matrix(o + col, po + 1 + k) = value;
        }
        force(0, col) = moment;
        force(1, col) = along;
        force(2, col) = across;
      }
    }
  }
}

namespace {

// The articulated-body recursion of forward dynamics, tip to base, for link i: the articulated
// inertia and bias I^A = M_i + A^T I^a_child A, p^A = gamma_i + A^T p^a_child; the link's own
// coordinates eliminated through D = P^T I^A P (Cholesky); what the parent sees of the rest.
// x := (L Lᵀ)⁻¹ x for the lower Cholesky factor L of a fixed N × N matrix: forward then back
// substitution, loops the compiler unrolls.
template <int N, class Vector>
void substituteCholesky(const Eigen::Matrix<double, N, N>& lower, Vector&& x) {
  for (int i = 0; i < N; ++i) {
    double sum = x(i);
    for (int k = 0; k < i; ++k) {
      sum -= lower(i, k) * x(k);
    }
    x(i) = sum / lower(i, i);
  }
  for (int i = N - 1; i >= 0; --i) {
    double sum = x(i);
    for (int k = i + 1; k < N; ++k) {
      sum -= lower(k, i) * x(k);
    }
    x(i) = sum / lower(i, i);
  }
}

template <int M>
void articulatedInward(const Model& model, Workspace& workspace, int i, const ConstVectorRef& q,
                       const ConstVectorRef& v, const ConstVectorRef& applied_forces) {
  using S = Sizes<M>;
  const LinkModel& link = model.link(i);
  LinkState& state = workspace.links[index(i)];
  const int o = link.coordinate_offset;
  const int m = link.modes;
  const int b = 3 + m;
  const int nj = 1 + m;
  typename S::BodyMat inertia = typename S::BodyMatMap(state.mass.data(), b, b);
  typename S::BodyVec bias = typename S::BodyVecMap(state.inertial_bias.data(), b);
  if (i + 1 < model.linkCount()) {
    const LinkState& child = workspace.links[index(i + 1)];
    const typename S::TransferMap transfer(state.transfer.data(), 3, b);
    const Eigen::Matrix<double, 3, S::kBody, 0, 3, S::kMaxBody> weighted =
        child.child_inertia * transfer;
    inertia.noalias() += transfer.transpose() * weighted;
    bias.noalias() += transfer.transpose() * child.child_bias;
  }
  // Generalised forces on the link's own coordinates: the joint torque, and the modal elastic
  // and damping forces (eq. 7) on the deflections.
  const typename S::ModeMatrixMap stiffness(link.modal_stiffness.data(), m, m);
  const typename S::ModeMatrixMap damping(link.modal_damping.data(), m, m);
  typename S::JointVec force(nj);
  force(0) = applied_forces(o) - bias(0);
  force.template segment<M>(1, m) =
      applied_forces.template segment<M>(o + 1, m) - bias.template segment<M>(3, m);
  force.template segment<M>(1, m).noalias() -= stiffness * q.template segment<M>(o + 1, m);
  force.template segment<M>(1, m).noalias() -= damping * v.template segment<M>(o + 1, m);
  // D = P^T I^A P and U = rows 0..2 of I^A P: P picks omega (index 0) and the elastic rates.
  typename S::JointMat joint(nj, nj);
  joint(0, 0) = inertia(0, 0);
  joint.template block<1, M>(0, 1, 1, m) = inertia.template block<1, M>(0, 3, 1, m);
  joint.template block<M, 1>(1, 0, m, 1) = inertia.template block<M, 1>(3, 0, m, 1);
  joint.template block<M, M>(1, 1, m, m) = inertia.template block<M, M>(3, 3, m, m);
  typename S::Coupling coupling(3, nj);
  coupling.col(0) = inertia.col(0).template head<3>();
  coupling.template block<3, M>(0, 1, 3, m) = inertia.template block<3, M>(0, 3, 3, m);
  typename S::SolvedCouplingMap solved_coupling(state.solved_coupling.data(), nj, 3);
  typename S::JointVecMap solved_force(state.solved_force.data(), nj);
  const Eigen::LLT<typename S::JointMat> factor(joint);
  if constexpr (S::kFixed) {
    // Fixed sizes: substitution through the Cholesky factor written out, column by column. Eigen
    // solves a triangular system with several right-hand sides through its general blocked
    // kernel whatever the size, which made these solves a fifth of the forward dynamics.
    const typename S::JointMat lower = factor.matrixL();
    solved_coupling = coupling.transpose();
    for (int column = 0; column < 3; ++column) {
      substituteCholesky<S::kJoint>(lower, solved_coupling.col(column));
    }
    solved_force = force;
    substituteCholesky<S::kJoint>(lower, solved_force);
  } else {
    solved_coupling = factor.solve(coupling.transpose());
    solved_force = factor.solve(force);
  }
  if (i > 0) {
    // The rigid block of the articulated inertia with the link's coordinates free, seen by the
    // parent: I^a = I^A - U D^-1 U^T and p^a = p^A + I^a c + U D^-1 u (only the rigid rows
    // reach the parent, since A_{i,i-1} has no elastic rows).
    state.child_inertia = inertia.template topLeftCorner<3, 3>();
    state.child_inertia.noalias() -= coupling * solved_coupling;
    state.child_bias = bias.template head<3>();
    state.child_bias.noalias() += state.child_inertia * state.bias_acceleration;
    state.child_bias.noalias() += coupling * solved_force;
  }
}

// Accelerations, base to tip: q''_i = D^-1 u - D^-1 U^T (A t-dot_{i-1} + bias).
template <int M>
void articulatedOutward(const Model& model, Workspace& workspace, int i) {
  using S = Sizes<M>;
  const LinkModel& link = model.link(i);
  LinkState& state = workspace.links[index(i)];
  const int o = link.coordinate_offset;
  const int m = link.modes;
  const int nj = 1 + m;
  Vector3d rigid;
  if (i == 0) {
    rigid = baseAcceleration(model, state);
  } else {
    rigid = workspace.links[index(i - 1)].outboard_rate + state.bias_acceleration;
  }
  const typename S::SolvedCouplingMap solved_coupling(state.solved_coupling.data(), nj, 3);
  typename S::JointVec joint_acceleration = typename S::JointVecMap(state.solved_force.data(), nj);
  joint_acceleration.noalias() -= solved_coupling * rigid;
  workspace.accelerations.template segment<S::kJoint>(o, nj) = joint_acceleration;
  if (i + 1 < model.linkCount()) {
    typename S::BodyVecMap rate(state.acceleration.data(), 3 + m);
    rate(0) = rigid(0) + joint_acceleration(0);
    rate(1) = rigid(1);
    rate(2) = rigid(2);
    rate.template segment<M>(3, m) = joint_acceleration.template segment<M>(1, m);
    const typename S::TransferMap transfer(state.transfer.data(), 3, 3 + m);
    state.outboard_rate.noalias() = transfer * rate;
  }
}

}  // namespace

void forwardDynamics(const Model& model, Workspace& workspace, const ConstVectorRef& q,
                     const ConstVectorRef& v, const ConstVectorRef& applied_forces) {
  requireWorkspace(model, workspace, "forwardDynamics");
  requireCoordinates(model, q, "q", "forwardDynamics");
  requireCoordinates(model, v, "v", "forwardDynamics");
  requireCoordinates(model, applied_forces, "applied_forces", "forwardDynamics");
  updateVelocities(model, workspace, q, v);
  const int links = model.linkCount();
  for (int i = links - 1; i >= 0; --i) {
    withModes(model.link(i).modes, [&](auto modes) {
      articulatedInward<decltype(modes)::value>(model, workspace, i, q, v, applied_forces);
    });
  }
  for (int i = 0; i < links; ++i) {
    withModes(model.link(i).modes,
              [&](auto modes) { articulatedOutward<decltype(modes)::value>(model, workspace, i); });
  }
}

double kineticEnergy(const Model& model, Workspace& workspace, const ConstVectorRef& q,
                     const ConstVectorRef& v) {
  requireWorkspace(model, workspace, "kineticEnergy");
  requireCoordinates(model, q, "q", "kineticEnergy");
  requireCoordinates(model, v, "v", "kineticEnergy");
  updateVelocities(model, workspace, q, v);
  double energy = 0.0;
  for (const LinkState& state : workspace.links) {
    energy += 0.5 * state.twist.dot(state.mass * state.twist);
  }
  return energy;
}

double elasticEnergy(const Model& model, const ConstVectorRef& q) {
  requireCoordinates(model, q, "q", "elasticEnergy");
  double energy = 0.0;
  for (const LinkModel& link : model.links()) {
    const auto d = q.segment(link.coordinate_offset + 1, link.modes);
    // d^T K d, summed in place (a matrix-vector product would need a temporary).
    for (int k = 0; k < link.modes; ++k) {
      energy += 0.5 * d(k) * link.modal_stiffness.col(k).dot(d);
    }
  }
  return energy;
}

double gravityEnergy(const Model& model, Workspace& workspace, const ConstVectorRef& q) {
  requireWorkspace(model, workspace, "gravityEnergy");
  requireCoordinates(model, q, "q", "gravityEnergy");
  updateKinematics(model, workspace, q);
  const double g = model.gravity();
  double energy = 0.0;
  for (int i = 0; i < model.linkCount(); ++i) {
    const LinkModel& link = model.link(i);
    const LinkState& state = workspace.links[index(i)];
    const auto d = q.segment(link.coordinate_offset + 1, link.modes);
    // int rho y dx with y(x) = y_O + sin(alpha) (x + u_a(x)) + cos(alpha) u(x), and the tip load
    // at the tip; int rho u_a dx = -1/2 d^T (H_t - m_tip H_L) d with geometric stiffening.
    energy += g * (link.mass * state.origin.y() + state.sin_absolute * link.first_moment +
                   state.cos_absolute * link.shape_integral.dot(d));
    if (model.geometricStiffening() && link.modes > 0) {
      energy -= 0.5 * g * state.sin_absolute *
                (quadraticForm(link.foreshortening_mass, d) -
                 link.tip_load_mass * quadraticForm(link.foreshortening_tip, d));
    }
    energy += g * link.tip_load_mass * state.tip_position.y();
  }
  return energy;
}

Eigen::Vector2d tipPosition(const Model& model, Workspace& workspace, const ConstVectorRef& q) {
  updateKinematics(model, workspace, q);
  return workspace.links.back().tip_position;
}

void tipJacobian(const Model& model, Workspace& workspace, const ConstVectorRef& q) {
  requireWorkspace(model, workspace, "tipJacobian");
  requireCoordinates(model, q, "q", "tipJacobian");
  updateKinematics(model, workspace, q);
  const Vector2d tip = workspace.links.back().tip_position;
  for (int i = 0; i < model.linkCount(); ++i) {
    const LinkModel& link = model.link(i);
    const LinkState& state = workspace.links[index(i)];
    const int o = link.coordinate_offset;
    // theta_i turns everything outboard of joint i about its origin.
    const Vector2d arm = tip - state.origin;
    workspace.tip_jacobian.col(o) = Vector2d(-arm.y(), arm.x());
    // d_ij moves link i's tip across the link by phi_j(L) and turns the outboard links about that
    // tip by phi_j'(L).
    const Vector2d normal(-state.sin_absolute, state.cos_absolute);
    const Vector2d tangent(state.cos_absolute, state.sin_absolute);
    const Vector2d outboard = tip - state.tip_position;
    for (int j = 0; j < link.modes; ++j) {
      // With geometric stiffening the tip also moves back along the link by (H_L d)_j.
      workspace.tip_jacobian.col(o + 1 + j) =
          link.tip_shape(j) * normal - state.tip_shortening_gradient(j) * tangent +
          link.tip_slope(j) * Vector2d(-outboard.y(), outboard.x());
    }
  }
}

void tipDeflections(const Model& model, const ConstVectorRef& q,
                    Eigen::Ref<Eigen::VectorXd> deflections) {
  requireCoordinates(model, q, "q", "tipDeflections");
  requireSize(deflections.size(), model.linkCount(), "deflections", "tipDeflections");
  for (int i = 0; i < model.linkCount(); ++i) {
    const LinkModel& link = model.link(i);
    deflections(i) = link.tip_shape.dot(q.segment(link.coordinate_offset + 1, link.modes));
  }
}

}  // namespace flexarm

namespace flexarm {

Eigen::Vector2d tipAcceleration(const Model& model, Workspace& workspace, const ConstVectorRef& q,
                                const ConstVectorRef& v, const ConstVectorRef& a) {
  requireWorkspace(model, workspace, "tipAcceleration");
  requireCoordinates(model, q, "q", "tipAcceleration");
  requireCoordinates(model, v, "v", "tipAcceleration");
  requireCoordinates(model, a, "a", "tipAcceleration");
  updateKinematics(model, workspace, q);
  // Point kinematics link by link in the world frame: a point at r = [x + u_a, u] of a frame
  // turning at omega (its root tangent's absolute rate) has p'' = o'' + omega' k x R r -
  // omega^2 R r + 2 omega k x R r' + R r''. The next link's frame starts at the tip and turns
  // with omega + gamma' + theta'_{i+1} (gamma = phi'(L)^T d, the paper's tip slope).
  const auto across = [](const Vector2d& x) { return Vector2d(-x.y(), x.x()); };  // k x x
  Vector2d origin_velocity = Vector2d::Zero();
  Vector2d origin_acceleration = Vector2d::Zero();
  double omega = 0.0;
  double omega_rate = 0.0;
  for (int i = 0; i < model.linkCount(); ++i) {
    const LinkModel& link = model.link(i);
    const LinkState& state = workspace.links[index(i)];
    const int o = link.coordinate_offset;
    const int m = link.modes;
    omega += v(o);
    omega_rate += a(o);
    const auto d_rate = v.segment(o + 1, m);
    const auto d_acceleration = a.segment(o + 1, m);
    const double u_rate = link.tip_shape.dot(d_rate);
    const double u_acceleration = link.tip_shape.dot(d_acceleration);
    double shortening_rate = 0.0;
    double shortening_acceleration = 0.0;
    if (model.geometricStiffening() && m > 0) {
      // u_a = -1/2 d^T H_L d: u_a' = -(H_L d)^T d', u_a'' = -d'^T H_L d' - (H_L d)^T d''.
      const auto gradient = state.tip_shortening_gradient.head(m);
      shortening_rate = -gradient.dot(d_rate);
      shortening_acceleration =
          -quadraticForm(link.foreshortening_tip, d_rate) - gradient.dot(d_acceleration);
    }
    const double c = state.cos_absolute;
    const double s = state.sin_absolute;
    const Vector2d r =
        rotate(c, s, Vector2d(link.parameters.length + state.tip_shortening, state.tip_deflection));
    const Vector2d r_rate = rotate(c, s, Vector2d(shortening_rate, u_rate));
    const Vector2d r_acceleration = rotate(c, s, Vector2d(shortening_acceleration, u_acceleration));
    const Vector2d tip_velocity = origin_velocity + omega * across(r) + r_rate;
    const Vector2d tip_acceleration = origin_acceleration + omega_rate * across(r) -
                                      omega * omega * r + 2.0 * omega * across(r_rate) +
                                      r_acceleration;
    origin_velocity = tip_velocity;
    origin_acceleration = tip_acceleration;
    omega += link.tip_slope.dot(d_rate);
    omega_rate += link.tip_slope.dot(d_acceleration);
  }
  return origin_acceleration;
}

void rootMoments(const Model& model, const ConstVectorRef& q, Eigen::Ref<Eigen::VectorXd> moments) {
  requireCoordinates(model, q, "q", "rootMoments");
  requireSize(moments.size(), model.linkCount(), "moments", "rootMoments");
  for (int i = 0; i < model.linkCount(); ++i) {
    const LinkModel& link = model.link(i);
    moments(i) = link.parameters.flexural_rigidity *
                 link.root_curvature.dot(q.segment(link.coordinate_offset + 1, link.modes));
  }
}

}  // namespace flexarm
