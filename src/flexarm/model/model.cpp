#include "flexarm/model/model.hpp"

#include <cmath>
#include <sstream>

#include "flexarm/common/error.hpp"
#include "flexarm/common/quadrature.hpp"

namespace flexarm {
namespace {

std::string linkKey(std::size_t index, const char* key) {
  std::ostringstream out;
  out << "arm.links[" << index << "]." << key;
  return out.str();
}

[[noreturn]] void reject(const std::string& key, const std::string& expected, double got) {
  std::ostringstream out;
  out << key << ": expected " << expected << ", got " << got;
  throw InputError(out.str());
}

void requirePositive(const std::string& key, double value, const char* what) {
  if (!std::isfinite(value) || value <= 0.0) {
    reject(key, std::string("a positive ") + what, value);
  }
}

void requireNonNegative(const std::string& key, double value, const char* what) {
  if (!std::isfinite(value) || value < 0.0) {
    reject(key, std::string("a non-negative ") + what, value);
  }
}

void validate(const ArmParameters& parameters) {
  if (parameters.links.empty()) {
    throw InputError("arm.links: expected at least one link, got none");
  }
  if (parameters.links.size() > static_cast<std::size_t>(kMaxLinks)) {
    std::ostringstream out;
    out << "arm.links: expected at most " << kMaxLinks << " links, got " << parameters.links.size();
    throw InputError(out.str());
  }
  for (std::size_t i = 0; i < parameters.links.size(); ++i) {
    const LinkParameters& link = parameters.links[i];
    requirePositive(linkKey(i, "length"), link.length, "length in m");
    requirePositive(linkKey(i, "mass_per_length"), link.mass_per_length, "mass per length in kg/m");
    if (link.modes > 0) {
      requirePositive(linkKey(i, "flexural_rigidity"), link.flexural_rigidity,
                      "flexural rigidity in N m^2");
    }
    if (link.modes < 0 || link.modes > kMaxModesPerLink) {
      std::ostringstream out;
      out << linkKey(i, "modes") << ": expected an integer from 0 to " << kMaxModesPerLink
          << ", got " << link.modes;
      throw InputError(out.str());
    }
    requireNonNegative(linkKey(i, "hub_inertia"), link.hub_inertia, "inertia in kg m^2");
    if (!std::isfinite(link.modal_damping) || link.modal_damping < 0.0 ||
        link.modal_damping >= 1.0) {
      reject(linkKey(i, "modal_damping"), "a damping ratio in [0, 1)", link.modal_damping);
    }
  }
  requireNonNegative("arm.payload.mass", parameters.payload.mass, "mass in kg");
  requireNonNegative("arm.payload.inertia", parameters.payload.inertia, "inertia in kg m^2");
  if (!std::isfinite(parameters.gravity) || parameters.gravity < 0.0) {
    reject("arm.gravity", "a non-negative acceleration in m/s^2 (it acts along -y)",
           parameters.gravity);
  }
}

LinkModel buildLink(const LinkParameters& parameters, int offset) {
  LinkModel link;
  link.parameters = parameters;
  link.modes = parameters.modes;
  link.coordinate_offset = offset;
  const double rho = parameters.mass_per_length;
  const double length = parameters.length;
  link.mass = rho * length;
  link.first_moment = rho * length * length / 2.0;
  link.second_moment = rho * length * length * length / 3.0;

  const int m = parameters.modes;
  const std::vector<double> lambdas = clampedFreeEigenvalues(m);
  link.lambdas = Eigen::Map<const Eigen::VectorXd>(lambdas.data(), m);
  link.shapes.reserve(static_cast<std::size_t>(m));
  for (double lambda : lambdas) {
    link.shapes.emplace_back(length, lambda);
  }
  link.natural_frequencies.resize(m);
  for (int j = 0; j < m; ++j) {
    const double beta = link.shapes[static_cast<std::size_t>(j)].beta();
    link.natural_frequencies(j) = beta * beta * std::sqrt(parameters.flexural_rigidity / rho);
  }

  // The modal integrals by composite Gauss–Legendre quadrature: 20-point panels, two panels per
  // half-wave of the highest mode, which integrates these smooth integrands to rounding error.
  // Computing them numerically (rather than from the closed forms) keeps the code valid for any
  // assumed shape; the tests check them against the closed forms.
  const QuadratureRule rule = compositeRule(gaussLegendre(20), 0.0, length, std::max(4, 2 * m));
  link.shape_integral = Eigen::VectorXd::Zero(m);
  link.shape_moment = Eigen::VectorXd::Zero(m);
  link.modal_mass = Eigen::MatrixXd::Zero(m, m);
  link.modal_stiffness = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd phi(m);
  Eigen::VectorXd curvature(m);
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    const double x = rule.nodes[k];
    const double w = rule.weights[k];
    for (int j = 0; j < m; ++j) {
      const ModeShapeValue value = link.shapes[static_cast<std::size_t>(j)].evaluate(x);
      phi(j) = value.value;
      curvature(j) = value.curvature;
    }
    link.shape_integral += w * rho * phi;
    link.shape_moment += w * rho * x * phi;
    link.modal_mass += w * rho * phi * phi.transpose();
    link.modal_stiffness += w * parameters.flexural_rigidity * curvature * curvature.transpose();
  }
  // Symmetrise exactly: the sums are symmetric up to the order of the floating-point operations.
  link.modal_mass = 0.5 * (link.modal_mass + link.modal_mass.transpose()).eval();
  link.modal_stiffness = 0.5 * (link.modal_stiffness + link.modal_stiffness.transpose()).eval();

  // Modal damping: each mode of the clamped link gets the ratio zeta, D_jj = 2 zeta omega_j M_jj.
  link.modal_damping = Eigen::MatrixXd::Zero(m, m);
  for (int j = 0; j < m; ++j) {
    link.modal_damping(j, j) =
        2.0 * parameters.modal_damping * link.natural_frequencies(j) * link.modal_mass(j, j);
  }

  link.tip_shape.resize(m);
  link.tip_slope.resize(m);
  for (int j = 0; j < m; ++j) {
    const ModeShapeValue tip = link.shapes[static_cast<std::size_t>(j)].evaluate(length);
    link.tip_shape(j) = tip.value;
    link.tip_slope(j) = tip.slope;
  }
  return link;
}

}  // namespace

Model Model::build(const ArmParameters& parameters) {
  validate(parameters);
  Model model;
  model.parameters_ = parameters;
  int offset = 0;
  for (const LinkParameters& link : parameters.links) {
    model.links_.push_back(buildLink(link, offset));
    model.joint_indices_.push_back(offset);
    offset += 1 + link.modes;
  }
  model.coordinate_count_ = offset;
  return model;
}

std::vector<std::string> Model::coordinateNames() const {
  std::vector<std::string> names;
  for (int i = 0; i < linkCount(); ++i) {
    names.push_back("theta_" + std::to_string(i + 1));
    for (int j = 1; j <= link(i).modes; ++j) {
      names.push_back("d_" + std::to_string(i + 1) + "_" + std::to_string(j));
    }
  }
  return names;
}

double Model::totalMass() const {
  double total = parameters_.payload.mass;
  for (const LinkModel& link : links_) {
    total += link.mass;
  }
  return total;
}

double Model::reach() const {
  double total = 0.0;
  for (const LinkModel& link : links_) {
    total += link.parameters.length;
  }
  return total;
}

}  // namespace flexarm
