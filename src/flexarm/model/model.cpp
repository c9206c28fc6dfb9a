#include "flexarm/model/model.hpp"

#include <Eigen/Eigenvalues>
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
    requireNonNegative(linkKey(i, "tip_mass.mass"), link.tip_mass, "mass in kg");
    requireNonNegative(linkKey(i, "tip_mass.inertia"), link.tip_inertia, "inertia in kg m^2");
    if (!std::isfinite(link.modal_damping) || link.modal_damping < 0.0 ||
        link.modal_damping >= 1.0) {
      reject(linkKey(i, "modal_damping"), "a damping ratio in [0, 1)", link.modal_damping);
    }
    requireNonNegative(linkKey(i, "thickness"), link.thickness, "thickness in m");
    for (std::size_t s = 0; s < link.stations.size(); ++s) {
      const double x = link.stations[s];
      if (!std::isfinite(x) || x < 0.0 || x > link.length) {
        std::ostringstream expected;
        expected << "a point along the link in m, from 0 to its length " << link.length;
        reject(linkKey(i, "stations") + "[" + std::to_string(s) + "]", expected.str(), x);
      }
    }
  }
  requireNonNegative("arm.payload.mass", parameters.payload.mass, "mass in kg");
  requireNonNegative("arm.payload.inertia", parameters.payload.inertia, "inertia in kg m^2");
  if (!parameters.load_configuration.empty() &&
      parameters.load_configuration.size() != parameters.links.size()) {
    throw InputError("arm: the clamped-mass modes' configuration needs one hub angle per link");
  }
  if (!std::isfinite(parameters.gravity) || parameters.gravity < 0.0) {
    reject("arm.gravity", "a non-negative acceleration in m/s^2 (it acts along -y)",
           parameters.gravity);
  }
}

// The load beyond link i's tip, lumped rigidly there (the links undeformed, at the hub angles
// of `configuration`): its mass and its rotary inertia about the tip. Everything outboard counts:
// the link's own tip mass, the next rotors, the distal links with their tip masses, the payload.
void distalLoad(const ArmParameters& arm, std::size_t i, double& mass, double& inertia) {
  const LinkParameters& own = arm.links[i];
  mass = own.tip_mass;
  inertia = own.tip_inertia;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // from link i's tip, in its tip frame
  double angle = 0.0;
  for (std::size_t k = i + 1; k < arm.links.size(); ++k) {
    const LinkParameters& link = arm.links[k];
    angle += arm.load_configuration.empty() ? 0.0 : arm.load_configuration[k];
    const Eigen::Vector2d along(std::cos(angle), std::sin(angle));
    const double rho = link.mass_per_length;
    const double length = link.length;
    // int rho |p + x e|^2 dx = rho L |p|^2 + rho L^2 p.e + rho L^3 / 3.
    inertia += link.hub_inertia + rho * length * point.squaredNorm() +
               rho * length * length * point.dot(along) + rho * length * length * length / 3.0;
    mass += rho * length;
    point += length * along;
    mass += link.tip_mass;
    inertia += link.tip_inertia + link.tip_mass * point.squaredNorm();
  }
  mass += arm.payload.mass;
  inertia += arm.payload.inertia + arm.payload.mass * point.squaredNorm();
}

// The link as a cantilever carrying everything outboard (distalLoad), as its own modes represent
// it: the frequencies natural_frequencies reports and the modal damping that gives each of these
// modes exactly the ratio asked for (docs/model.md, "Modal damping"). With M_c the modal mass plus
// the load's, M_c = int rho phi phi^T + M phi(L) phi(L)^T + J phi'(L) phi'(L)^T, and K the modal
// stiffness, the loaded modes solve K x = omega^2 M_c x; with X mass-normalised (X^T M_c X = I),
// D = M_c X diag(2 zeta omega) X^T M_c makes X^T D X = diag(2 zeta omega). Clamped-mass modes are
// those modes already (M_c and K diagonal, omega the frequency equation's), and so are clamped-free
// modes without a load: D is then diagonal, 2 zeta omega_j (M_c)_jj, and the frequencies are the
// shapes' own beta_j^2 sqrt(EI / rho A). Clamped-free modes under a load are not, and get the full
// D of the loaded Rayleigh–Ritz modes (the paper's diagonal 2 zeta omega_j M_jj gives them less
// than zeta: 0.00725 for zeta = 0.015 on a 0.8 m, 40 x 3 mm aluminium link carrying 0.2 kg).
void loadedCantilever(const ArmParameters& arm, std::size_t index, LinkModel& link) {
  const int m = link.modes;
  const double zeta = link.parameters.modal_damping;
  link.modal_damping = Eigen::MatrixXd::Zero(m, m);
  if (m == 0) {
    return;
  }
  double load_mass = 0.0;
  double load_inertia = 0.0;
  distalLoad(arm, index, load_mass, load_inertia);
  const Eigen::MatrixXd loaded_mass = link.modal_mass +
                                      load_mass * link.tip_shape * link.tip_shape.transpose() +
                                      load_inertia * link.tip_slope * link.tip_slope.transpose();
  const bool own_modes = link.parameters.mode_shapes == ModeShapes::kClampedMass ||
                         (load_mass == 0.0 && load_inertia == 0.0);
  if (own_modes) {
    for (int j = 0; j < m; ++j) {
      link.modal_damping(j, j) = 2.0 * zeta * link.natural_frequencies(j) * loaded_mass(j, j);
    }
    return;
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> loaded(link.modal_stiffness,
                                                                         loaded_mass);
  link.natural_frequencies = loaded.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  if (zeta > 0.0) {
    const Eigen::MatrixXd mx = loaded_mass * loaded.eigenvectors();
    link.modal_damping = mx * (2.0 * zeta * link.natural_frequencies).asDiagonal() * mx.transpose();
    link.modal_damping = 0.5 * (link.modal_damping + link.modal_damping.transpose()).eval();
  }
}

LinkModel buildLink(const ArmParameters& arm, std::size_t index, int offset) {
  const LinkParameters& parameters = arm.links[index];
  LinkModel link;
  link.parameters = parameters;
  link.modes = parameters.modes;
  link.coordinate_offset = offset;
  const double rho = parameters.mass_per_length;
  const double length = parameters.length;
  link.mass = rho * length;
  link.first_moment = rho * length * length / 2.0;
  link.second_moment = rho * length * length * length / 3.0;
  const bool last = index + 1 == arm.links.size();
  link.tip_load_mass = parameters.tip_mass + (last ? arm.payload.mass : 0.0);
  link.tip_load_inertia = parameters.tip_inertia + (last ? arm.payload.inertia : 0.0);

  const int m = parameters.modes;
  std::vector<double> lambdas;
  double mass_ratio = 0.0;
  double inertia_ratio = 0.0;
  if (parameters.mode_shapes == ModeShapes::kClampedMass) {
    distalLoad(arm, index, link.mode_load_mass, link.mode_load_inertia);
    mass_ratio = link.mode_load_mass / (rho * length);
    inertia_ratio = link.mode_load_inertia / (rho * length * length * length);
    lambdas = clampedMassEigenvalues(m, mass_ratio, inertia_ratio);
  } else {
    lambdas = clampedFreeEigenvalues(m);
  }
  link.lambdas = Eigen::Map<const Eigen::VectorXd>(lambdas.data(), m);
  link.shapes.reserve(static_cast<std::size_t>(m));
  for (double lambda : lambdas) {
    link.shapes.push_back(
        parameters.mode_shapes == ModeShapes::kClampedMass
            ? CantileverMode::withTipLoad(length, lambda, mass_ratio, inertia_ratio)
            : CantileverMode(length, lambda));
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
  link.foreshortening_tip = Eigen::MatrixXd::Zero(m, m);
  link.foreshortening_mass = Eigen::MatrixXd::Zero(m, m);
  link.foreshortening_moment = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd phi(m);
  Eigen::VectorXd slope(m);
  Eigen::VectorXd curvature(m);
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    const double x = rule.nodes[k];
    const double w = rule.weights[k];
    for (int j = 0; j < m; ++j) {
      const ModeShapeValue value = link.shapes[static_cast<std::size_t>(j)].evaluate(x);
      phi(j) = value.value;
      slope(j) = value.slope;
      curvature(j) = value.curvature;
    }
    link.shape_integral += w * rho * phi;
    link.shape_moment += w * rho * x * phi;
    link.modal_mass += w * rho * phi * phi.transpose();
    link.modal_stiffness += w * parameters.flexural_rigidity * curvature * curvature.transpose();
    if (arm.geometric_stiffening) {
      // With H(x) = int_0^x phi' phi'^T: H(L), int_0^L rho H dx = int rho (L - x) phi' phi'^T dx
      // and int_0^L rho x H dx = int rho (L^2 - x^2) / 2 phi' phi'^T dx (the order of
      // integration exchanged).
      const Eigen::MatrixXd outer = slope * slope.transpose();
      link.foreshortening_tip += w * outer;
      link.foreshortening_mass += w * rho * (length - x) * outer;
      link.foreshortening_moment += w * rho * 0.5 * (length * length - x * x) * outer;
    }
  }
  // The tip load rides at the foreshortened tip: m_tip H(L) and m_tip L H(L).
  link.foreshortening_mass += link.tip_load_mass * link.foreshortening_tip;
  link.foreshortening_moment += link.tip_load_mass * length * link.foreshortening_tip;
  if (arm.geometric_stiffening && m > 0) {
    // P and Q need H(x) itself at each node: int_0^x phi' phi'^T by its own composite rule.
    const auto m2 = static_cast<Eigen::Index>(m) * m;
    link.foreshortening_coupling = Eigen::VectorXd::Zero(m2 * m);
    link.foreshortening_square = Eigen::VectorXd::Zero(m2 * m2);
    const auto accumulate = [&](double weight, const Eigen::VectorXd& shape,
                                const Eigen::MatrixXd& h) {
      for (int a = 0; a < m; ++a) {
        for (int b = 0; b < m; ++b) {
          for (int c = 0; c < m; ++c) {
            link.foreshortening_coupling((a * m + b) * m + c) += weight * shape(a) * h(b, c);
            for (int e = 0; e < m; ++e) {
              link.foreshortening_square(((a * m + b) * m + c) * m + e) +=
                  weight * h(a, b) * h(c, e);
            }
          }
        }
      }
    };
    for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
      const double x = rule.nodes[k];
      const QuadratureRule inner = compositeRule(gaussLegendre(20), 0.0, x, std::max(4, 2 * m));
      Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m, m);
      for (std::size_t r = 0; r < inner.nodes.size(); ++r) {
        for (int j = 0; j < m; ++j) {
          slope(j) = link.shapes[static_cast<std::size_t>(j)].evaluate(inner.nodes[r]).slope;
        }
        h += inner.weights[r] * slope * slope.transpose();
      }
      for (int j = 0; j < m; ++j) {
        phi(j) = link.shapes[static_cast<std::size_t>(j)].evaluate(x).value;
      }
      accumulate(rule.weights[k] * rho, phi, h);
    }
    Eigen::VectorXd tip_phi(m);
    for (int j = 0; j < m; ++j) {
      tip_phi(j) = link.shapes[static_cast<std::size_t>(j)].evaluate(length).value;
    }
    accumulate(link.tip_load_mass, tip_phi, link.foreshortening_tip);
  }
  // Symmetrise exactly: the sums are symmetric up to the order of the floating-point operations.
  link.modal_mass = 0.5 * (link.modal_mass + link.modal_mass.transpose()).eval();
  link.modal_stiffness = 0.5 * (link.modal_stiffness + link.modal_stiffness.transpose()).eval();
  for (Eigen::MatrixXd* integral :
       {&link.foreshortening_tip, &link.foreshortening_mass, &link.foreshortening_moment}) {
    *integral = 0.5 * (*integral + integral->transpose()).eval();
  }

  link.tip_shape.resize(m);
  link.tip_slope.resize(m);
  link.root_curvature.resize(m);
  link.station_curvature.resize(m, static_cast<Eigen::Index>(parameters.stations.size()));
  for (int j = 0; j < m; ++j) {
    const CantileverMode& shape = link.shapes[static_cast<std::size_t>(j)];
    const ModeShapeValue tip = shape.evaluate(length);
    link.tip_shape(j) = tip.value;
    link.tip_slope(j) = tip.slope;
    link.root_curvature(j) = shape.evaluate(0.0).curvature;
    for (std::size_t s = 0; s < parameters.stations.size(); ++s) {
      link.station_curvature(j, static_cast<Eigen::Index>(s)) =
          shape.evaluate(parameters.stations[s]).curvature;
    }
  }

  loadedCantilever(arm, index, link);
  return link;
}

}  // namespace

Model Model::build(const ArmParameters& parameters) {
  validate(parameters);
  Model model;
  model.parameters_ = parameters;
  int offset = 0;
  for (std::size_t i = 0; i < parameters.links.size(); ++i) {
    model.links_.push_back(buildLink(parameters, i, offset));
    model.joint_indices_.push_back(offset);
    for (int j = 1; j <= parameters.links[i].modes; ++j) {
      model.elastic_indices_.push_back(offset + j);
    }
    offset += 1 + parameters.links[i].modes;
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
    total += link.mass + link.parameters.tip_mass;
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
