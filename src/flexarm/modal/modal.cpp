#include "flexarm/modal/modal.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "flexarm/common/error.hpp"
#include "flexarm/dynamics/dynamics.hpp"

namespace flexarm {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// The elastic coordinates d_i_j, in the order of q.
std::vector<int> elasticCoordinates(const Model& model) {
  std::vector<int> elastic;
  for (const LinkModel& link : model.links()) {
    for (int j = 1; j <= link.modes; ++j) {
      elastic.push_back(link.coordinate_offset + j);
    }
  }
  return elastic;
}

// The configuration with hub angles `hub_angles` and the elastic coordinates `elastic` at `d`
// (undeformed when d is empty).
VectorXd configurationAt(const Model& model, const VectorXd& hub_angles,
                         const std::vector<int>& elastic = {}, const VectorXd& d = VectorXd()) {
  VectorXd q = VectorXd::Zero(model.coordinateCount());
  for (int i = 0; i < model.linkCount(); ++i) {
    q(model.jointIndices()[static_cast<std::size_t>(i)]) = hub_angles(i);
  }
  for (Eigen::Index k = 0; k < d.size(); ++k) {
    q(elastic[static_cast<std::size_t>(k)]) = d(k);
  }
  return q;
}

// The rows and columns `elastic` of a full n x n matrix.
MatrixXd elasticBlock(const MatrixXd& full, const std::vector<int>& elastic) {
  const auto count = static_cast<Eigen::Index>(elastic.size());
  MatrixXd block(count, count);
  for (Eigen::Index r = 0; r < count; ++r) {
    for (Eigen::Index c = 0; c < count; ++c) {
      block(r, c) =
          full(elastic[static_cast<std::size_t>(r)], elastic[static_cast<std::size_t>(c)]);
    }
  }
  return block;
}

bool hasImpedance(const JointImpedance& impedance) {
  return impedance.stiffness.size() > 0;
}

// The static generalised forces: elastic, gravity, and the PD spring pulling each hub angle towards
// its command. Their zero is the equilibrium; their gradient the linearised stiffness.
VectorXd staticForces(const Model& model, Workspace& ws, const VectorXd& q,
                      const VectorXd& commanded, const JointImpedance& impedance) {
  VectorXd forces(model.coordinateCount());
  elasticForces(model, q, ws.zero_velocity, forces);
  gravityForces(model, ws, q);
  forces += ws.generalized_forces;
  if (hasImpedance(impedance)) {
    for (int i = 0; i < model.linkCount(); ++i) {
      const int o = model.jointIndices()[static_cast<std::size_t>(i)];
      forces(o) += impedance.stiffness(i) * (q(o) - commanded(i));
    }
  }
  return forces;
}

// Tangent stiffness by central differences of the analytic forces (symmetric, as the forces derive
// from a potential).
MatrixXd tangentStiffness(const Model& model, Workspace& ws, const VectorXd& q,
                          const VectorXd& commanded, const JointImpedance& impedance) {
  const int n = model.coordinateCount();
  MatrixXd stiffness(n, n);
  for (int k = 0; k < n; ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(q(k)));
    VectorXd plus = q, minus = q;
    plus(k) += h;
    minus(k) -= h;
    stiffness.col(k) = (staticForces(model, ws, plus, commanded, impedance) -
                        staticForces(model, ws, minus, commanded, impedance)) /
                       (2 * h);
  }
  return 0.5 * (stiffness + stiffness.transpose());
}

// The static equilibrium near `commanded` (hub angles) by Newton's method: all coordinates under
// PD control; only the deflections (hub angles held where they are put) for free joints.
VectorXd staticEquilibrium(const Model& model, Workspace& ws, const VectorXd& commanded,
                           const JointImpedance& impedance) {
  VectorXd q = configurationAt(model, commanded);
  std::vector<int> unknowns;
  for (const LinkModel& link : model.links()) {
    for (int j = hasImpedance(impedance) ? 0 : 1; j <= link.modes; ++j) {
      unknowns.push_back(link.coordinate_offset + j);
    }
  }
  const auto unknown_count = static_cast<Eigen::Index>(unknowns.size());
  if (model.gravity() > 0.0 && unknown_count > 0) {
    for (int iteration = 0; iteration < 20; ++iteration) {
      const VectorXd forces = staticForces(model, ws, q, commanded, impedance);
      const MatrixXd stiffness = tangentStiffness(model, ws, q, commanded, impedance);
      VectorXd residual(unknown_count);
      MatrixXd jacobian(unknown_count, unknown_count);
      for (Eigen::Index r = 0; r < unknown_count; ++r) {
        residual(r) = forces(unknowns[static_cast<std::size_t>(r)]);
        for (Eigen::Index c = 0; c < unknown_count; ++c) {
          jacobian(r, c) = stiffness(unknowns[static_cast<std::size_t>(r)],
                                     unknowns[static_cast<std::size_t>(c)]);
        }
      }
      const VectorXd step = jacobian.fullPivLu().solve(residual);
      for (Eigen::Index r = 0; r < unknown_count; ++r) {
        q(unknowns[static_cast<std::size_t>(r)]) -= step(r);
      }
      if (step.norm() < 1e-14) {
        break;
      }
    }
  }
  return q;
}

ModalAnalysis modesOf(const Model& model, Workspace& ws, const VectorXd& q,
                      const MatrixXd& stiffness, const MatrixXd& damping, bool with_vectors);

MatrixXd modalDamping(const Model& model) {
  const int n = model.coordinateCount();
  MatrixXd damping = MatrixXd::Zero(n, n);
  for (const LinkModel& link : model.links()) {
    const int o = link.coordinate_offset;
    damping.block(o + 1, o + 1, link.modes, link.modes) = link.modal_damping;
  }
  return damping;
}

}  // namespace

LinearizedArm linearizeAtRest(const Model& model, Workspace& ws,
                              const Eigen::Ref<const Eigen::VectorXd>& hub_angles) {
  const int n = model.coordinateCount();
  const int joints = model.linkCount();
  const JointImpedance free;
  LinearizedArm arm;
  arm.equilibrium = staticEquilibrium(model, ws, hub_angles, free);
  arm.stiffness = tangentStiffness(model, ws, arm.equilibrium, hub_angles, free);
  arm.damping = modalDamping(model);
  massMatrix(model, ws, arm.equilibrium);
  arm.mass = ws.mass_matrix;
  // The joint torques that hold the arm there: gravity's generalised force on the hub angles.
  gravityForces(model, ws, arm.equilibrium);
  arm.holding_torques.resize(joints);
  for (int i = 0; i < joints; ++i) {
    arm.holding_torques(i) =
        ws.generalized_forces(model.jointIndices()[static_cast<std::size_t>(i)]);
  }
  const Eigen::LLT<MatrixXd> factor(arm.mass);
  MatrixXd selection = MatrixXd::Zero(n, joints);
  for (int i = 0; i < joints; ++i) {
    selection(model.jointIndices()[static_cast<std::size_t>(i)], i) = 1.0;
  }
  arm.A = MatrixXd::Zero(2 * Eigen::Index{n}, 2 * Eigen::Index{n});
  arm.A.topRightCorner(n, n).setIdentity();
  arm.A.bottomLeftCorner(n, n) = -factor.solve(arm.stiffness);
  arm.A.bottomRightCorner(n, n) = -factor.solve(arm.damping);
  arm.B = MatrixXd::Zero(2 * Eigen::Index{n}, joints);
  arm.B.bottomRows(n) = factor.solve(selection);
  return arm;
}

ModalAnalysis closedLoopModes(const Model& model, Workspace& ws,
                              const Eigen::Ref<const Eigen::VectorXd>& hub_angles,
                              const JointImpedance& impedance, bool with_vectors) {
  const VectorXd commanded = hub_angles;
  const VectorXd q = staticEquilibrium(model, ws, commanded, impedance);

  const MatrixXd stiffness = tangentStiffness(model, ws, q, commanded, impedance);
  MatrixXd damping = modalDamping(model);
  if (hasImpedance(impedance)) {
    for (int i = 0; i < model.linkCount(); ++i) {
      const int o = model.jointIndices()[static_cast<std::size_t>(i)];
      damping(o, o) += impedance.damping(i);
    }
  }
  return modesOf(model, ws, q, stiffness, damping, with_vectors);
}

ModalAnalysis feedbackModes(const Model& model, Workspace& ws,
                            const Eigen::Ref<const Eigen::VectorXd>& hub_angles,
                            const JointFeedback& feedback, bool with_vectors) {
  const JointImpedance held;  // hub angles held by the reference torques
  const VectorXd commanded = hub_angles;
  const VectorXd q = staticEquilibrium(model, ws, commanded, held);
  MatrixXd stiffness = tangentStiffness(model, ws, q, commanded, held);
  MatrixXd damping = modalDamping(model);
  for (int i = 0; i < model.linkCount(); ++i) {
    const int o = model.jointIndices()[static_cast<std::size_t>(i)];
    stiffness.row(o) += feedback.position.row(i);
    damping.row(o) += feedback.rate.row(i);
  }
  return modesOf(model, ws, q, stiffness, damping, with_vectors);
}

namespace {

// The modes of M x'' + C x' + K x = 0 (M symmetric positive definite; K and C need not be
// symmetric: about a steady rotation C carries gyroscopic terms), about `equilibrium`.
ModalAnalysis eigenModes(const MatrixXd& mass, const MatrixXd& stiffness, const MatrixXd& damping,
                         const VectorXd& equilibrium, bool with_vectors) {
  const Eigen::Index n = mass.rows();
  const Eigen::LLT<MatrixXd> factor(mass);
  MatrixXd state(2 * n, 2 * n);
  state.setZero();
  state.topRightCorner(n, n).setIdentity();
  state.bottomLeftCorner(n, n) = -factor.solve(stiffness);
  state.bottomRightCorner(n, n) = -factor.solve(damping);
  const VectorXd& q = equilibrium;
  const Eigen::EigenSolver<MatrixXd> solver(state, with_vectors);
  ModalAnalysis analysis;
  analysis.equilibrium = q;
  const Eigen::VectorXcd& eigenvalues = solver.eigenvalues();
  const double scale = std::max(1.0, eigenvalues.cwiseAbs().maxCoeff());
  for (Eigen::Index k = 0; k < eigenvalues.size(); ++k) {
    const std::complex<double> lambda = eigenvalues(k);
    if (std::abs(lambda.imag()) <= 1e-9 * scale) {
      analysis.real_eigenvalues.push_back(lambda.real());
    } else if (lambda.imag() > 0.0) {
      const double magnitude = std::abs(lambda);
      Mode mode{magnitude / (2.0 * std::numbers::pi), -lambda.real() / magnitude, lambda, {}};
      if (with_vectors) {
        mode.vector = solver.eigenvectors().col(k);
      }
      analysis.modes.push_back(std::move(mode));
    }
  }
  std::sort(analysis.modes.begin(), analysis.modes.end(),
            [](const Mode& a, const Mode& b) { return a.frequency_hz < b.frequency_hz; });
  std::sort(analysis.real_eigenvalues.begin(), analysis.real_eigenvalues.end(),
            [](double a, double b) { return std::abs(a) < std::abs(b); });
  return analysis;
}

ModalAnalysis modesOf(const Model& model, Workspace& ws, const VectorXd& q,
                      const MatrixXd& stiffness, const MatrixXd& damping, bool with_vectors) {
  massMatrix(model, ws, q);
  return eigenModes(ws.mass_matrix, stiffness, damping, q, with_vectors);
}

// The elastic rows of the inverse dynamics with the joints prescribed: the first hub turning at
// `hub_rate` (theta_1'' = 0), the other joints held (their relative angles constant), deflections
// d, rates dd and accelerations ddd. Zero on a motion the links can follow.
VectorXd prescribedElasticResidual(const Model& model, Workspace& ws, const VectorXd& hub_angles,
                                   double hub_rate, const std::vector<int>& elastic,
                                   const VectorXd& d, const VectorXd& dd, const VectorXd& ddd) {
  const int n = model.coordinateCount();
  const VectorXd q = configurationAt(model, hub_angles, elastic, d);
  VectorXd v = VectorXd::Zero(n), a = VectorXd::Zero(n);
  v(model.jointIndices()[0]) = hub_rate;
  for (std::size_t k = 0; k < elastic.size(); ++k) {
    v(elastic[k]) = dd(static_cast<Eigen::Index>(k));
    a(elastic[k]) = ddd(static_cast<Eigen::Index>(k));
  }
  inverseDynamics(model, ws, q, v, a);
  VectorXd residual(static_cast<Eigen::Index>(elastic.size()));
  for (std::size_t k = 0; k < elastic.size(); ++k) {
    residual(static_cast<Eigen::Index>(k)) = ws.generalized_forces(elastic[k]);
  }
  return residual;
}

}  // namespace

ModalAnalysis rotatingModes(const Model& model, Workspace& ws,
                            const Eigen::Ref<const Eigen::VectorXd>& hub_angles, double hub_rate,
                            bool with_vectors) {
  if (model.gravity() != 0.0 && hub_rate != 0.0) {
    // Gravity turns with respect to a rotating arm: there is no steady state to linearise about.
    throw InputError(
        "a steady rotation has no equilibrium under gravity (arm.gravity: expected 0)");
  }
  const std::vector<int> elastic = elasticCoordinates(model);
  const auto count = static_cast<Eigen::Index>(elastic.size());
  const VectorXd angles = hub_angles;
  if (count == 0) {
    ModalAnalysis rigid;  // rigid links: no elastic motion about the rotation
    rigid.equilibrium = configurationAt(model, angles);
    return rigid;
  }
  const VectorXd zero = VectorXd::Zero(count);
  // The elastic rows with deflections, rates and accelerations (d, d', d'') = motion.
  const auto residual = [&](const std::array<VectorXd, 3>& motion) {
    return prescribedElasticResidual(model, ws, angles, hub_rate, elastic, motion[0], motion[1],
                                     motion[2]);
  };
  // Its derivative with respect to d (which = 0: the stiffness: elastic, centrifugal softening
  // and, with foreshortening, the centrifugal stiffening) or d' (which = 1: modal damping and
  // gyroscopic terms), by central differences about (d, 0, 0).
  const auto derivative = [&](const VectorXd& d, std::size_t which) {
    MatrixXd jacobian(count, count);
    for (Eigen::Index k = 0; k < count; ++k) {
      const double h = 1e-6 * (which == 0 ? std::max(1.0, std::abs(d(k))) : 1.0);
      std::array<VectorXd, 3> plus{d, zero, zero}, minus{d, zero, zero};
      plus[which](k) += h;
      minus[which](k) -= h;
      jacobian.col(k) = (residual(plus) - residual(minus)) / (2 * h);
    }
    return jacobian;
  };
  // The steady deflection under the centrifugal load (zero for a straight arm; a bent elbow
  // deflects the links), by Newton's method.
  VectorXd d = zero;
  bool converged = false;
  for (int iteration = 0; iteration < 30 && !converged; ++iteration) {
    const VectorXd step = derivative(d, 0).fullPivLu().solve(residual({d, zero, zero}));
    d -= step;
    if (!step.allFinite()) {
      break;
    }
    converged = step.norm() < 1e-12 * std::max(1.0, d.norm());
  }
  if (!converged) {
    throw InputError("no steady deflection found at " + std::to_string(hub_rate) +
                     " rad/s (the rotating links buckle, or deflect beyond the linear range)");
  }
  // The residual is linear in d'': its mass is the elastic block of M there.
  const VectorXd q = configurationAt(model, angles, elastic, d);
  massMatrix(model, ws, q);
  ModalAnalysis analysis = eigenModes(elasticBlock(ws.mass_matrix, elastic), derivative(d, 0),
                                      derivative(d, 1), d, with_vectors);
  analysis.equilibrium = q;  // as a whole configuration, like the other analyses'
  return analysis;
}

Eigen::VectorXd clampedFrequencies(const Model& model, Workspace& ws,
                                   const Eigen::Ref<const Eigen::VectorXd>& hub_angles) {
  const std::vector<int> elastic = elasticCoordinates(model);
  const auto count = static_cast<Eigen::Index>(elastic.size());
  if (count == 0) {
    return {};  // rigid links: nothing to vibrate
  }
  massMatrix(model, ws, configurationAt(model, hub_angles));
  const MatrixXd mass = elasticBlock(ws.mass_matrix, elastic);
  MatrixXd stiffness = MatrixXd::Zero(count, count);
  Eigen::Index row = 0;
  for (const LinkModel& link : model.links()) {
    stiffness.block(row, row, link.modes, link.modes) = link.modal_stiffness;
    row += link.modes;
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> solver(stiffness, mass);
  return solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
}

}  // namespace flexarm
