#include "support/exact_frame.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace flexarm::testing {
namespace {

// The functions of l = beta L that the member's dynamic stiffness is made of, each divided by
// cosh l so that they stay of order one at any frequency (the dynamic stiffness is their ratio):
//   cross_sum = sin cosh + cos sinh,  sin_sinh = sin sinh,  sin_sum = sin + sinh,
//   cos_difference = cosh - cos,  cross_difference = sin cosh - cos sinh,
//   sin_difference = sinh - sin,  delta = 1 - cos cosh   (the clamped-clamped determinant).
struct MemberFunctions {
  double cross_sum, sin_sinh, sin_sum, cos_difference, cross_difference, sin_difference, delta;
};

MemberFunctions memberFunctions(double l) {
  const double s = std::sin(l), c = std::cos(l);
  if (l < 1.0) {
    // The differences cancel to O(l^2 .. l^4) at low frequency: their power series instead
    // (from sin z and cos z at z = l (1 + i) and the series of sinh and cosh),
    //   cosh - cos = 2 sum l^(4m+2)/(4m+2)!,   sinh - sin = 2 sum l^(4m+3)/(4m+3)!,
    //   sin cosh - cos sinh = sum (-1)^m 4^(m+1) l^(4m+3)/(4m+3)!,
    //   1 - cos cosh = -sum_{m>=1} (-4)^m l^(4m)/(4m)!,
    // eight terms of which are exact to round-off for l < 1.
    const double l4 = l * l * l * l;
    double even = l * l / 2.0;     // l^(4m+2)/(4m+2)!
    double odd = l * l * l / 6.0;  // l^(4m+3)/(4m+3)!
    double quartic = l4 / 24.0;    // l^(4m)/(4m)!, from m = 1
    double cos_difference = 0.0, sin_difference = 0.0, cross_difference = 0.0, delta = 0.0;
    double four_power = 4.0;  // 4^(m+1)
    double sign = 1.0;        // (-1)^m
    for (int m = 0; m < 8; ++m) {
      const double k = 4.0 * m;
      cos_difference += 2.0 * even;
      sin_difference += 2.0 * odd;
      cross_difference += sign * four_power * odd;
      delta += sign * four_power * quartic;  // -(-4)^(m+1) = (-1)^m 4^(m+1)
      even *= l4 / ((k + 3) * (k + 4) * (k + 5) * (k + 6));
      odd *= l4 / ((k + 4) * (k + 5) * (k + 6) * (k + 7));
      quartic *= l4 / ((k + 5) * (k + 6) * (k + 7) * (k + 8));
      four_power *= 4.0;
      sign = -sign;
    }
    const double ch = std::cosh(l), sh = std::sinh(l);
    return {.cross_sum = (s * ch + c * sh) / ch,
            .sin_sinh = s * sh / ch,
            .sin_sum = (s + sh) / ch,
            .cos_difference = cos_difference / ch,
            .cross_difference = cross_difference / ch,
            .sin_difference = sin_difference / ch,
            .delta = delta / ch};
  }
  // 1 / cosh l and tanh l never overflow; nothing cancels here beyond what the roots require.
  const double sech = 1.0 / std::cosh(l), tanh = std::tanh(l);
  return {.cross_sum = s + c * tanh,
          .sin_sinh = s * tanh,
          .sin_sum = s * sech + tanh,
          .cos_difference = 1.0 - c * sech,
          .cross_difference = s - c * tanh,
          .sin_difference = tanh - s * sech,
          .delta = sech - c};
}

double frequencyParameter(const FrameMember& member, double omega) {
  // l = beta L, beta^4 = rho A omega^2 / EI.
  return member.length *
         std::sqrt(std::abs(omega) * std::sqrt(member.mass_per_length / member.flexural_rigidity));
}

void checkMember(const FrameMember& member) {
  if (!(member.length > 0.0) || !(member.mass_per_length > 0.0) ||
      !(member.flexural_rigidity > 0.0) || !(member.end_mass >= 0.0) ||
      !(member.end_inertia >= 0.0)) {
    throw std::invalid_argument(
        "ExactFrame: a member needs a positive length, mass per length and EI, and its end "
        "body a mass and inertia >= 0");
  }
}

}  // namespace

Eigen::Matrix4d memberDynamicStiffness(const FrameMember& member, double omega) {
  const double length = member.length, ei = member.flexural_rigidity;
  Eigen::Matrix4d k;
  if (omega == 0.0) {
    // The static stiffness of the cubic (exact) static deflection.
    const double a = 12 * ei / (length * length * length), b = 6 * ei / (length * length);
    const double d = 4 * ei / length, e = 2 * ei / length;
    k << a, b, -a, b, b, d, -b, e, -a, -b, a, -b, b, e, -b, d;
    return k;
  }
  // The exact member stiffness (Banerjee 1997; Williams and Wittrick 1970): with
  // c, s, C, S the cosine, sine, cosh and sinh of l = beta L and Delta = 1 - c C,
  //   K = EI / Delta [[b^3 (sC + cS), b^2 sS, -b^3 (s + S), b^2 (C - c)],
  //                   [., b (sC - cS), -b^2 (C - c), b (S - s)],
  //                   [., ., b^3 (sC + cS), -b^2 sS], [., ., ., b (sC - cS)]],
  // here with every function divided by C.
  const double l = frequencyParameter(member, omega);
  const double beta = l / length;
  const MemberFunctions f = memberFunctions(l);
  const double scale = ei / f.delta;
  const double b1 = beta, b2 = beta * beta, b3 = beta * beta * beta;
  const double k11 = scale * b3 * f.cross_sum, k12 = scale * b2 * f.sin_sinh;
  const double k13 = -scale * b3 * f.sin_sum, k14 = scale * b2 * f.cos_difference;
  const double k22 = scale * b1 * f.cross_difference, k24 = scale * b1 * f.sin_difference;
  k << k11, k12, k13, k14,   //
      k12, k22, -k14, k24,   //
      k13, -k14, k11, -k12,  //
      k14, k24, -k12, k22;
  return k;
}

int clampedClampedCountBelow(const FrameMember& member, double omega) {
  // Wittrick and Williams (1971): with i the integer part of l / pi and s the sign of
  // 1 - cos l cosh l, J_m = i - (1 - (-1)^i s) / 2.
  const double l = frequencyParameter(member, omega);
  const int i = static_cast<int>(std::floor(l / std::numbers::pi));
  const double s = memberFunctions(l).delta >= 0.0 ? 1.0 : -1.0;
  const double parity = i % 2 == 0 ? 1.0 : -1.0;
  return i - static_cast<int>(std::lround((1.0 - parity * s) / 2.0));
}

ExactFrame::ExactFrame(std::vector<FrameMember> members) : members_(std::move(members)) {
  if (members_.empty()) {
    throw std::invalid_argument("ExactFrame: no member");
  }
  for (const FrameMember& member : members_) {
    checkMember(member);
    length_scale_ += member.length;
  }
  stiffness_scale_ = members_.front().flexural_rigidity;
}

ExactFrame ExactFrame::heldArm(const ArmParameters& arm, const Eigen::VectorXd& hub_angles) {
  const std::size_t n = arm.links.size();
  if (static_cast<std::size_t>(hub_angles.size()) != n) {
    throw std::invalid_argument("ExactFrame::heldArm: one hub angle per link");
  }
  std::vector<FrameMember> members;
  double angle = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const LinkParameters& link = arm.links[i];
    if (link.modes == 0) {
      throw std::invalid_argument("ExactFrame::heldArm: a rigid link (0 modes) is not a beam");
    }
    angle += hub_angles(static_cast<Eigen::Index>(i));
    FrameMember member{.length = link.length,
                       .mass_per_length = link.mass_per_length,
                       .flexural_rigidity = link.flexural_rigidity,
                       .angle = angle,
                       .end_mass = link.tip_mass,
                       .end_inertia = link.tip_inertia};
    if (i + 1 < n) {
      // The rotor of joint i + 1 turns with link i + 1's root tangent, alpha_i + gamma_i +
      // theta_(i+1) (docs/model.md, "Tip masses"): with the joint held, with link i's tip.
      member.end_inertia += arm.links[i + 1].hub_inertia;
    } else {
      member.end_mass += arm.payload.mass;
      member.end_inertia += arm.payload.inertia;
    }
    members.push_back(member);
  }
  return ExactFrame(std::move(members));
}

Eigen::MatrixXd ExactFrame::dynamicStiffness(double omega) const {
  // The independent motions: member j's end moves across the member by t_j relative to its root
  // (along n_j = [-sin a_j, cos a_j]; along the member it moves with the root, as the member is
  // inextensible) and turns by psi_j; node j's displacement is r_j = sum_{k <= j} t_k n_k. Member
  // j sees, in its own frame, w(0) = n_j . r_(j-1), w'(0) = psi_(j-1) (0 at the clamped base),
  // w(L) = w(0) + t_j, w'(L) = psi_j, and moves rigidly along its axis by e_j . r_(j-1), which
  // costs its axial inertia rho A L omega^2 and stores no energy.
  const int m = degreesOfFreedom();
  const auto count = static_cast<Eigen::Index>(members_.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(m, m);
  const double w2 = omega * omega;
  for (Eigen::Index j = 0; j < count; ++j) {
    const FrameMember& member = members_[static_cast<std::size_t>(j)];
    Eigen::MatrixXd ends = Eigen::MatrixXd::Zero(4, m);  // [w(0), w'(0), w(L), w'(L)] per motion
    Eigen::RowVectorXd axial = Eigen::RowVectorXd::Zero(m);
    for (Eigen::Index i = 0; i < j; ++i) {
      const double relative = member.angle - members_[static_cast<std::size_t>(i)].angle;
      ends(0, 2 * i) = std::cos(relative);  // n_j . n_i
      ends(2, 2 * i) = std::cos(relative);
      axial(2 * i) = std::sin(relative);  // e_j . n_i
    }
    if (j > 0) {
      ends(1, 2 * j - 1) = 1.0;
    }
    ends(2, 2 * j) = 1.0;
    ends(3, 2 * j + 1) = 1.0;
    k += ends.transpose() * memberDynamicStiffness(member, omega) * ends;
    k -= w2 * member.mass_per_length * member.length * axial.transpose() * axial;
    // The rigid body at the member's end: its mass moves with r_j, its inertia turns with psi_j.
    Eigen::MatrixXd node = Eigen::MatrixXd::Zero(2, m);
    for (Eigen::Index i = 0; i <= j; ++i) {
      const double a = members_[static_cast<std::size_t>(i)].angle;
      node(0, 2 * i) = -std::sin(a);
      node(1, 2 * i) = std::cos(a);
    }
    k -= w2 * member.end_mass * node.transpose() * node;
    k(2 * j + 1, 2 * j + 1) -= w2 * member.end_inertia;
  }
  // Dimensionless: lengths by the total length L, forces by EI / L^2, moments by EI / L.
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(m);
  for (Eigen::Index j = 0; j < count; ++j) {
    scale(2 * j) = length_scale_;
  }
  return scale.asDiagonal() * k * scale.asDiagonal() * (length_scale_ / stiffness_scale_);
}

int ExactFrame::countBelow(double omega) const {
  if (omega <= 0.0) {
    return 0;
  }
  int clamped = 0;
  for (const FrameMember& member : members_) {
    clamped += clampedClampedCountBelow(member, omega);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(dynamicStiffness(omega),
                                                              Eigen::EigenvaluesOnly);
  const auto negative = static_cast<int>((solver.eigenvalues().array() < 0.0).count());
  return clamped + negative;
}

double ExactFrame::frequencyDeterminant(double omega) const {
  double product = dynamicStiffness(omega).determinant();
  for (const FrameMember& member : members_) {
    product *= memberFunctions(frequencyParameter(member, omega)).delta;
  }
  return product;
}

std::vector<double> ExactFrame::frequencies(int count) const {
  // A frequency unit of the frame, sqrt(EI / rho A L^4) of its first member over the total
  // length: the doubling below starts there.
  const FrameMember& first = members_.front();
  const double unit =
      std::sqrt(first.flexural_rigidity / first.mass_per_length) / (length_scale_ * length_scale_);
  std::vector<double> roots;
  for (int k = 1; k <= count; ++k) {
    // The k-th frequency is the least omega with N(omega) >= k: bracket it, then bisect.
    double low = roots.empty() ? 0.0 : roots.back() * (1.0 - 1e-12);
    if (countBelow(low) >= k) {
      low = 0.0;  // a multiple root: start afresh below it
    }
    double high = std::max(unit, 2.0 * low);
    while (countBelow(high) < k) {
      low = high;
      high *= 2.0;
    }
    for (int iteration = 0; iteration < 200; ++iteration) {
      const double middle = 0.5 * (low + high);
      if (middle <= low || middle >= high || high - low <= 4e-16 * high) {
        break;
      }
      (countBelow(middle) >= k ? high : low) = middle;
    }
    roots.push_back(0.5 * (low + high));
  }
  return roots;
}

}  // namespace flexarm::testing
