#include "flexarm/trajectory/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace flexarm::trajectory {

namespace {

Eigen::Vector2d direction(double angle) {
  return {std::cos(angle), std::sin(angle)};
}

// The vector turned by +90°: the velocity of a point at `arm` from a joint turning at 1 rad/s.
Eigen::Vector2d perpendicular(const Eigen::Vector2d& arm) {
  return {-arm.y(), arm.x()};
}

// Solves the symmetric positive definite 2 × 2 system A y = b by Cramer's rule.
Eigen::Vector2d solve2x2(const Eigen::Matrix2d& a, const Eigen::Vector2d& b) {
  const double determinant = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
  return Eigen::Vector2d(a(1, 1) * b.x() - a(0, 1) * b.y(), a(0, 0) * b.y() - a(1, 0) * b.x()) /
         determinant;
}

// How far (m) a target may lie off the circle a single link's tip moves on.
constexpr double kSingleLinkTolerance = 1e-9;

}  // namespace

RigidArm::RigidArm(std::vector<double> link_lengths) : lengths_(std::move(link_lengths)) {
  if (lengths_.empty()) {
    throw std::invalid_argument("the arm needs at least one link");
  }
  for (const double length : lengths_) {
    if (!(std::isfinite(length) && length > 0.0)) {
      throw std::invalid_argument("every link length must be positive and finite");
    }
  }
  reach_ = 0.0;
  double longest = 0.0;
  for (const double length : lengths_) {
    reach_ += length;
    longest = std::max(longest, length);
  }
  inner_reach_ = std::max(0.0, 2.0 * longest - reach_);

  // |det[J_i, J_j]| = |r_i × r_j| = |(r_i − r_j) × r_j| ≤ (L_i + … + L_{j−1}) (L_j + … + L_N),
  // with r_k the vector from joint k to the tip; Cauchy–Binet sums the squares over the pairs.
  const std::size_t count = lengths_.size();
  double bound_squared = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    double between = 0.0;
    for (std::size_t j = i + 1; j < count; ++j) {
      between += lengths_[j - 1];
      double outboard = 0.0;
      for (std::size_t k = j; k < count; ++k) {
        outboard += lengths_[k];
      }
      bound_squared += between * between * outboard * outboard;
    }
  }
  singularity_normaliser_ = std::sqrt(bound_squared);
}

Eigen::Vector2d RigidArm::tipPosition(const Eigen::Ref<const Eigen::VectorXd>& theta) const {
  Eigen::Vector2d tip = Eigen::Vector2d::Zero();
  double angle = 0.0;
  for (std::size_t k = 0; k < lengths_.size(); ++k) {
    angle += theta(static_cast<Eigen::Index>(k));
    tip += lengths_[k] * direction(angle);
  }
  return tip;
}

void RigidArm::jointPositions(const Eigen::Ref<const Eigen::VectorXd>& theta,
                              Eigen::Ref<Eigen::Matrix2Xd> points) const {
  points.col(0).setZero();
  double angle = 0.0;
  for (std::size_t k = 0; k < lengths_.size(); ++k) {
    const auto column = static_cast<Eigen::Index>(k);
    angle += theta(column);
    points.col(column + 1) = points.col(column) + lengths_[k] * direction(angle);
  }
}

void RigidArm::jacobian(const Eigen::Ref<const Eigen::VectorXd>& theta,
                        Eigen::Ref<Eigen::Matrix2Xd> jacobian) const {
  const Eigen::Vector2d tip = tipPosition(theta);
  Eigen::Vector2d joint = Eigen::Vector2d::Zero();
  double angle = 0.0;
  for (std::size_t k = 0; k < lengths_.size(); ++k) {
    const auto column = static_cast<Eigen::Index>(k);
    jacobian.col(column) = perpendicular(tip - joint);
    angle += theta(column);
    joint += lengths_[k] * direction(angle);
  }
}

Eigen::Matrix2Xd RigidArm::jacobian(const Eigen::Ref<const Eigen::VectorXd>& theta) const {
  Eigen::Matrix2Xd result(2, static_cast<Eigen::Index>(lengths_.size()));
  jacobian(theta, result);
  return result;
}

Eigen::Vector2d RigidArm::tipVelocity(const Eigen::Ref<const Eigen::VectorXd>& theta,
                                      const Eigen::Ref<const Eigen::VectorXd>& theta_rate) const {
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double angle = 0.0;
  double angle_rate = 0.0;
  for (std::size_t k = 0; k < lengths_.size(); ++k) {
    angle += theta(static_cast<Eigen::Index>(k));
    angle_rate += theta_rate(static_cast<Eigen::Index>(k));
    velocity += lengths_[k] * angle_rate * perpendicular(direction(angle));
  }
  return velocity;
}

Eigen::Vector2d RigidArm::jacobianRateProduct(
    const Eigen::Ref<const Eigen::VectorXd>& theta,
    const Eigen::Ref<const Eigen::VectorXd>& theta_rate) const {
  // p̈ = Σ L_k (φ̈_k e⊥(φ_k) − φ̇_k² e(φ_k)); the first part is J θ̈, the rest J̇ θ̇.
  Eigen::Vector2d product = Eigen::Vector2d::Zero();
  double angle = 0.0;
  double angle_rate = 0.0;
  for (std::size_t k = 0; k < lengths_.size(); ++k) {
    angle += theta(static_cast<Eigen::Index>(k));
    angle_rate += theta_rate(static_cast<Eigen::Index>(k));
    product -= lengths_[k] * angle_rate * angle_rate * direction(angle);
  }
  return product;
}

Eigen::Matrix2d RigidArm::jacobianGram(const Eigen::Ref<const Eigen::VectorXd>& theta,
                                       const Eigen::Vector2d& tip) const {
  Eigen::Matrix2d gram = Eigen::Matrix2d::Zero();
  Eigen::Vector2d joint = Eigen::Vector2d::Zero();
  double angle = 0.0;
  for (std::size_t k = 0; k < lengths_.size(); ++k) {
    const Eigen::Vector2d column = perpendicular(tip - joint);
    gram += column * column.transpose();
    angle += theta(static_cast<Eigen::Index>(k));
    joint += lengths_[k] * direction(angle);
  }
  return gram;
}

double RigidArm::singularityMeasure(const Eigen::Ref<const Eigen::VectorXd>& theta) const {
  if (lengths_.size() == 1) {
    return 1.0;
  }
  if (lengths_.size() == 2) {
    // The sum below has the one term (l1 l2 sin θ2)², and the normaliser is l1 l2.
    return std::abs(std::sin(theta(1)));
  }
  // det J Jᵀ = Σ_{i<j} (r_i × r_j)² (Cauchy–Binet) with r_i × r_j = (joint_j − joint_i) ×
  // (tip − joint_j). Summing the squared cross products keeps the measure accurate to round-off
  // near a singularity, where a 2 × 2 determinant of J Jᵀ would cancel to about √ε. O(N²)
  // trigonometry without storage.
  const Eigen::Vector2d tip = tipPosition(theta);
  const std::size_t count = lengths_.size();
  double determinant = 0.0;
  Eigen::Vector2d joint_i = Eigen::Vector2d::Zero();
  double angle_i = 0.0;  // absolute angle of link i
  for (std::size_t i = 0; i + 1 < count; ++i) {
    angle_i += theta(static_cast<Eigen::Index>(i));
    Eigen::Vector2d joint_j = joint_i;
    double angle_j = angle_i;
    for (std::size_t j = i + 1; j < count; ++j) {
      joint_j += lengths_[j - 1] * direction(angle_j);
      angle_j += theta(static_cast<Eigen::Index>(j));
      const Eigen::Vector2d inboard = joint_j - joint_i;
      const Eigen::Vector2d outboard = tip - joint_j;
      const double cross = inboard.x() * outboard.y() - inboard.y() * outboard.x();
      determinant += cross * cross;
    }
    joint_i += lengths_[i] * direction(angle_i);
  }
  return std::sqrt(determinant) / singularity_normaliser_;
}

void RigidArm::applyPseudoInverse(const Eigen::Ref<const Eigen::VectorXd>& theta,
                                  const Eigen::Vector2d& v, Eigen::Ref<Eigen::VectorXd> out) const {
  const Eigen::Vector2d tip = tipPosition(theta);
  if (lengths_.size() == 1) {
    // J has full column rank: J⁺ = (Jᵀ J)⁻¹ Jᵀ.
    const Eigen::Vector2d column = perpendicular(tip);
    out(0) = column.dot(v) / column.squaredNorm();
    return;
  }
  // J⁺ = Jᵀ (J Jᵀ)⁻¹: solve the 2 × 2 system once, then one dot product per joint.
  const Eigen::Vector2d multiplier = solve2x2(jacobianGram(theta, tip), v);
  Eigen::Vector2d joint = Eigen::Vector2d::Zero();
  double angle = 0.0;
  for (std::size_t k = 0; k < lengths_.size(); ++k) {
    const auto index = static_cast<Eigen::Index>(k);
    out(index) = perpendicular(tip - joint).dot(multiplier);
    angle += theta(index);
    joint += lengths_[k] * direction(angle);
  }
}

void RigidArm::jointRates(const Eigen::Ref<const Eigen::VectorXd>& theta,
                          const Eigen::Vector2d& tip_velocity,
                          const Eigen::Ref<Eigen::VectorXd>& theta_rate) const {
  applyPseudoInverse(theta, tip_velocity, theta_rate);
}

void RigidArm::jointAccelerations(const Eigen::Ref<const Eigen::VectorXd>& theta,
                                  const Eigen::Ref<const Eigen::VectorXd>& theta_rate,
                                  const Eigen::Vector2d& tip_acceleration,
                                  const Eigen::Ref<Eigen::VectorXd>& theta_acceleration) const {
  applyPseudoInverse(theta, tip_acceleration - jacobianRateProduct(theta, theta_rate),
                     theta_acceleration);
}

void RigidArm::minimumNormMotion(const Eigen::Ref<const Eigen::VectorXd>& theta,
                                 const Eigen::Vector2d& tip_velocity,
                                 const Eigen::Vector2d& tip_acceleration,
                                 Eigen::Ref<Eigen::VectorXd> theta_rate,
                                 Eigen::Ref<Eigen::VectorXd> theta_acceleration) const {
  if (lengths_.size() == 2) {
    // Two links: J is square, so the closed form of twoLinkMotion, from the two link vectors.
    twoLinkMotion(lengths_[0] * direction(theta(0)), lengths_[1] * direction(theta(0) + theta(1)),
                  tip_velocity, tip_acceleration, theta_rate, theta_acceleration);
    return;
  }
  jointRates(theta, tip_velocity, theta_rate);
  if (lengths_.size() <= 2) {
    // J⁺ J = I: no nullspace, so the flow's acceleration is the unique one.
    jointAccelerations(theta, theta_rate, tip_acceleration, theta_acceleration);
    return;
  }
  // θ̇ = Jᵀ y with y = (J Jᵀ)⁻¹ ṗ. Differentiating, θ̈ = J̇ᵀ y + Jᵀ ẏ, and J θ̈ = p̈ − J̇ θ̇ fixes
  // ẏ: θ̈ = J⁺ (p̈ − J̇ θ̇ − J w) + w with w = J̇ᵀ y. Column k of J is r_k turned by 90°, r_k the
  // vector from joint k to the tip, so w_k = (ṙ_k turned by 90°) · y.
  const Eigen::Vector2d tip = tipPosition(theta);
  const Eigen::Vector2d multiplier = solve2x2(jacobianGram(theta, tip), tip_velocity);
  auto forEachW = [&](auto&& visit) {
    Eigen::Vector2d joint = Eigen::Vector2d::Zero();
    Eigen::Vector2d joint_velocity = Eigen::Vector2d::Zero();
    double angle = 0.0;
    double angle_rate = 0.0;
    for (std::size_t k = 0; k < lengths_.size(); ++k) {
      const auto index = static_cast<Eigen::Index>(k);
      const Eigen::Vector2d arm = tip - joint;
      const Eigen::Vector2d arm_rate = tip_velocity - joint_velocity;
      visit(index, perpendicular(arm), perpendicular(arm_rate).dot(multiplier));
      angle += theta(index);
      angle_rate += theta_rate(index);
      const Eigen::Vector2d link = lengths_[k] * direction(angle);
      joint += link;
      joint_velocity += angle_rate * perpendicular(link);
    }
  };
  Eigen::Vector2d jacobian_times_w = Eigen::Vector2d::Zero();
  forEachW([&](Eigen::Index, const Eigen::Vector2d& column, double w) {
    jacobian_times_w += w * column;
  });
  applyPseudoInverse(theta,
                     tip_acceleration - jacobianRateProduct(theta, theta_rate) - jacobian_times_w,
                     theta_acceleration);
  forEachW([&](Eigen::Index index, const Eigen::Vector2d&, double w) {
    theta_acceleration(index) += w;
  });
}

bool RigidArm::twoLinkInverse(const Eigen::Vector2d& tip, Elbow elbow,
                              Eigen::Ref<Eigen::VectorXd> theta) const {
  TwoLinkPose pose;
  if (!twoLinkPose(tip, elbow, pose)) {
    return false;
  }
  theta(0) = pose.theta1;
  theta(1) = pose.theta2;
  return true;
}

bool RigidArm::twoLinkPose(const Eigen::Vector2d& tip, Elbow elbow, TwoLinkPose& pose) const {
  const double l1 = lengths_.at(0);
  const double l2 = lengths_.at(1);
  double cosine = (tip.squaredNorm() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  // Round-off may push a point on the boundary of the workspace just outside it.
  constexpr double kRoundOff = 1e-12;
  if (!(std::abs(cosine) <= 1.0 + kRoundOff)) {
    return false;
  }
  cosine = std::clamp(cosine, -1.0, 1.0);
  // (1 − c)(1 + c) keeps the digits of 1 − c² when c is near ±1.
  const double sine_magnitude = std::sqrt((1.0 - cosine) * (1.0 + cosine));
  const double sine = elbow == Elbow::kUp ? -sine_magnitude : sine_magnitude;
  // tip = K (cos θ1, sin θ1) with K = [[k, −m], [m, k]], k = L1 + L2 cos θ2, m = L2 sin θ2: a
  // rotation scaled by |tip|, so the first link's direction is Kᵀ tip / (k² + m²), and θ1 =
  // atan2(y, x) − atan2(m, k) is the angle of Kᵀ tip.
  const double k = l1 + l2 * cosine;
  const double m = l2 * sine;
  const double scale = k * k + m * m;   // |tip|²
  Eigen::Vector2d direction(1.0, 0.0);  // the folded arm at the base: any direction
  if (scale > 0.0) {
    direction = Eigen::Vector2d(tip.x() * k + tip.y() * m, tip.y() * k - tip.x() * m) / scale;
  }
  pose.theta1 = std::atan2(direction.y(), direction.x());
  pose.theta2 = std::atan2(sine, cosine);
  pose.first_link = l1 * direction;
  pose.second_link = tip - pose.first_link;
  return true;
}

void RigidArm::twoLinkMotion(const Eigen::Vector2d& first_link, const Eigen::Vector2d& second_link,
                             const Eigen::Vector2d& tip_velocity,
                             const Eigen::Vector2d& tip_acceleration,
                             Eigen::Ref<Eigen::VectorXd> theta_rate,
                             const Eigen::Ref<Eigen::VectorXd>& theta_acceleration) {
  const Eigen::Vector2d& a = first_link;
  const Eigen::Vector2d& b = second_link;
  const double determinant = a.x() * b.y() - a.y() * b.x();
  // J⁻¹ v = (b · v, −(a + b) · v) / det J.
  const auto inverseTimes = [&](const Eigen::Vector2d& v, Eigen::Ref<Eigen::VectorXd> out) {
    out(0) = b.dot(v) / determinant;
    out(1) = -(a + b).dot(v) / determinant;
  };
  inverseTimes(tip_velocity, theta_rate);
  const double rate_1 = theta_rate(0);
  const double rate_12 = theta_rate(0) + theta_rate(1);
  inverseTimes(tip_acceleration + rate_1 * rate_1 * a + rate_12 * rate_12 * b, theta_acceleration);
}

DlsResult RigidArm::solveFromSeed(const Eigen::Vector2d& tip, Eigen::Ref<Eigen::VectorXd> theta,
                                  const DlsOptions& options) const {
  const double tolerance = options.tolerance * reach_;
  double residual = 0.0;
  for (int iteration = 0;; ++iteration) {
    const Eigen::Vector2d current_tip = tipPosition(theta);
    const Eigen::Vector2d error = tip - current_tip;
    residual = error.norm();
    if (residual <= tolerance) {
      return {true, iteration, residual};
    }
    if (iteration == options.max_iterations) {
      return {false, iteration, residual};
    }
    const double damping_squared = options.damping * residual * reach_;
    const Eigen::Matrix2d damped_gram =
        jacobianGram(theta, current_tip) + damping_squared * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d multiplier = solve2x2(damped_gram, error);

    // Δθ_k = J_kᵀ multiplier. A first pass finds the largest joint step to limit it; the second
    // applies it, keeping the link angles of the configuration the step was computed at.
    double largest_step = 0.0;
    Eigen::Vector2d joint = Eigen::Vector2d::Zero();
    double angle = 0.0;
    for (std::size_t k = 0; k < lengths_.size(); ++k) {
      const auto index = static_cast<Eigen::Index>(k);
      largest_step =
          std::max(largest_step, std::abs(perpendicular(current_tip - joint).dot(multiplier)));
      angle += theta(index);
      joint += lengths_[k] * direction(angle);
    }
    const double step_scale =
        largest_step > options.max_step ? options.max_step / largest_step : 1.0;
    joint.setZero();
    angle = 0.0;
    for (std::size_t k = 0; k < lengths_.size(); ++k) {
      const auto index = static_cast<Eigen::Index>(k);
      const double step = step_scale * perpendicular(current_tip - joint).dot(multiplier);
      angle += theta(index);
      joint += lengths_[k] * direction(angle);
      theta(index) += step;
    }
  }
}

bool RigidArm::initialConfiguration(const Eigen::Vector2d& tip, Elbow elbow,
                                    Eigen::Ref<Eigen::VectorXd> theta) const {
  const std::size_t count = lengths_.size();
  const double distance = tip.norm();
  if (count == 1) {
    theta(0) = std::atan2(tip.y(), tip.x());
    // A single link reaches only the circle of its length.
    return std::abs(distance - reach_) <= kSingleLinkTolerance;
  }
  if (count == 2) {
    return twoLinkInverse(tip, elbow, theta);
  }
  if (distance > reach_ * (1.0 + 1e-12)) {
    return false;
  }
  // The tip of the uniformly bent arm, θ2 = … = θN = β, with θ1 = 0.
  auto bentTip = [this](double bend) {
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
    for (std::size_t k = 0; k < lengths_.size(); ++k) {
      point += lengths_[k] * direction(static_cast<double>(k) * bend);
    }
    return point;
  };
  // The bent arm's reach falls from Σ L at β = 0; take the first β at which it is short enough,
  // by a scan and then bisection.
  constexpr int kScanSteps = 512;
  double bend = std::numbers::pi / 2.0;  // the seed if no uniform bend reaches the point
  double previous = 0.0;
  if (bentTip(0.0).norm() <= distance) {
    bend = 0.0;
  } else {
    for (int step = 1; step <= kScanSteps; ++step) {
      const double candidate = std::numbers::pi * step / kScanSteps;
      if (bentTip(candidate).norm() <= distance) {
        double lower = previous;
        double upper = candidate;
        for (int halving = 0; halving < 60; ++halving) {
          const double middle = 0.5 * (lower + upper);
          (bentTip(middle).norm() > distance ? lower : upper) = middle;
        }
        bend = 0.5 * (lower + upper);
        break;
      }
      previous = candidate;
    }
  }
  const double signed_bend = elbow == Elbow::kUp ? -bend : bend;
  const Eigen::Vector2d bent = bentTip(signed_bend);
  theta(0) = std::atan2(tip.y(), tip.x()) - std::atan2(bent.y(), bent.x());
  for (std::size_t k = 1; k < count; ++k) {
    theta(static_cast<Eigen::Index>(k)) = signed_bend;
  }
  return solveFromSeed(tip, theta).converged;
}

}  // namespace flexarm::trajectory
