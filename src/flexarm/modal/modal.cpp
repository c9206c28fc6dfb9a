#include "flexarm/modal/modal.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "flexarm/common/error.hpp"
#include "flexarm/dynamics/dynamics.hpp"

namespace flexarm {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// The modal analyses' hub angles: one per joint (a wrong size would be read past its end).
void requireHubAngles(const Model& model, Eigen::Index size, const char* entry) {
  if (size != model.linkCount()) {
    throw std::invalid_argument(std::string(entry) + ": hub_angles has " + std::to_string(size) +
                                " entries, the model " + std::to_string(model.linkCount()) +
                                " joints");
  }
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

// The generalised forces of the arm at rest: elastic and gravity. Their zero, with the feedback's
// torques, is the equilibrium; their gradient the physical part of the linearised stiffness.
VectorXd staticForces(const Model& model, Workspace& ws, const VectorXd& q) {
  VectorXd forces(model.coordinateCount());
  elasticForces(model, q, ws.zero_velocity, forces);
  gravityForces(model, ws, q);
  forces += ws.generalized_forces;
  return forces;
}

// Tangent stiffness of the elastic and gravity forces by central differences (symmetric, as they
// derive from a potential).
MatrixXd tangentStiffness(const Model& model, Workspace& ws, const VectorXd& q) {
  const int n = model.coordinateCount();
  MatrixXd stiffness(n, n);
  for (int k = 0; k < n; ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(q(k)));
    VectorXd plus = q, minus = q;
    plus(k) += h;
    minus(k) -= h;
    stiffness.col(k) = (staticForces(model, ws, plus) - staticForces(model, ws, minus)) / (2 * h);
  }
  return 0.5 * (stiffness + stiffness.transpose());
}

// The feedback's torques at rest at q on the hub-angle rows: S (position (q - q_ref) - tau_0),
// the generalised force the law adds to the static balance.
void addFeedbackForces(const Model& model, const JointFeedback& feedback, const VectorXd& q,
                       const VectorXd& reference, VectorXd& forces) {
  for (int i = 0; i < model.linkCount(); ++i) {
    double torque = feedback.position.row(i).dot(q - reference);
    if (feedback.reference_torques.size() > 0) {
      torque -= feedback.reference_torques(i);
    }
    forces(model.jointIndices()[static_cast<std::size_t>(i)]) += torque;
  }
}

// The static equilibrium of the arm under the feedback near the reference, by Newton's method:
// every coordinate, but a hub angle the feedback does not stiffen (a free joint) held where it is
// commanded. Without gravity and reference torques the reference itself.
VectorXd staticEquilibrium(const Model& model, Workspace& ws, const VectorXd& reference,
                           const JointFeedback& feedback) {
  VectorXd q = reference;
  std::vector<int> unknowns;
  for (int i = 0; i < model.linkCount(); ++i) {
    const LinkModel& link = model.link(i);
    const int o = link.coordinate_offset;
    for (int j = feedback.position(i, o) != 0.0 ? 0 : 1; j <= link.modes; ++j) {
      unknowns.push_back(o + j);
    }
  }
  const auto unknown_count = static_cast<Eigen::Index>(unknowns.size());
  const bool loaded = model.gravity() > 0.0 ||
                      (feedback.reference_torques.size() > 0 && feedback.reference_torques.any());
  if (loaded && unknown_count > 0) {
    for (int iteration = 0; iteration < 20; ++iteration) {
      VectorXd forces = staticForces(model, ws, q);
      addFeedbackForces(model, feedback, q, reference, forces);
      MatrixXd stiffness = tangentStiffness(model, ws, q);
      for (int i = 0; i < model.linkCount(); ++i) {
        stiffness.row(model.jointIndices()[static_cast<std::size_t>(i)]) +=
            feedback.position.row(i);
      }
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

// q_ref: the commanded hub angles with the feedback's reference deflections.
VectorXd referenceConfiguration(const Model& model, const VectorXd& hub_angles,
                                const JointFeedback& feedback) {
  VectorXd reference = feedback.reference_deflections.size() > 0
                           ? feedback.reference_deflections
                           : VectorXd::Zero(model.coordinateCount());
  for (int i = 0; i < model.linkCount(); ++i) {
    reference(model.jointIndices()[static_cast<std::size_t>(i)]) = hub_angles(i);
  }
  return reference;
}

ModalAnalysis modesOf(const Model& model, Workspace& ws, const VectorXd& q,
                      const MatrixXd& stiffness, const MatrixXd& damping, bool with_vectors);

// A per-link modal matrix (K_e of eq. 7, or the modal damping) as a full n x n matrix on q.
MatrixXd linkBlocks(const Model& model, const MatrixXd LinkModel::*matrix) {
  const int n = model.coordinateCount();
  MatrixXd full = MatrixXd::Zero(n, n);
  for (const LinkModel& link : model.links()) {
    const int o = link.coordinate_offset;
    full.block(o + 1, o + 1, link.modes, link.modes) = link.*matrix;
  }
  return full;
}

// The strain energy 1/2 q^T K_e q.
MatrixXd modalStiffness(const Model& model) {
  return linkBlocks(model, &LinkModel::modal_stiffness);
}

MatrixXd modalDamping(const Model& model) {
  return linkBlocks(model, &LinkModel::modal_damping);
}

}  // namespace

LinearizedArm linearizeAtRest(const Model& model, Workspace& ws,
                              const Eigen::Ref<const Eigen::VectorXd>& hub_angles) {
  requireHubAngles(model, hub_angles.size(), "linearizeAtRest");
  const int n = model.coordinateCount();
  const int joints = model.linkCount();
  const JointFeedback free = pdFeedback(model, {});
  LinearizedArm arm;
  arm.equilibrium =
      staticEquilibrium(model, ws, referenceConfiguration(model, hub_angles, free), free);
  arm.stiffness = tangentStiffness(model, ws, arm.equilibrium);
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

JointFeedback pdFeedback(const Model& model, const JointImpedance& impedance) {
  const int n = model.coordinateCount();
  const int joints = model.linkCount();
  JointFeedback feedback{
      Eigen::MatrixXd::Zero(joints, n), Eigen::MatrixXd::Zero(joints, n), {}, {}};
  if (impedance.stiffness.size() > 0) {
    for (int i = 0; i < joints; ++i) {
      const int o = model.jointIndices()[static_cast<std::size_t>(i)];
      feedback.position(i, o) = impedance.stiffness(i);
      feedback.rate(i, o) = impedance.damping(i);
    }
  }
  return feedback;
}

ModalAnalysis closedLoopModes(const Model& model, Workspace& ws,
                              const Eigen::Ref<const Eigen::VectorXd>& hub_angles,
                              const JointImpedance& impedance, bool with_vectors) {
  return feedbackModes(model, ws, hub_angles, pdFeedback(model, impedance), with_vectors);
}

ModalAnalysis feedbackModes(const Model& model, Workspace& ws,
                            const Eigen::Ref<const Eigen::VectorXd>& hub_angles,
                            const JointFeedback& feedback, bool with_vectors) {
  requireHubAngles(model, hub_angles.size(), "feedbackModes");
  const VectorXd reference = referenceConfiguration(model, hub_angles, feedback);
  const VectorXd q = staticEquilibrium(model, ws, reference, feedback);
  MatrixXd stiffness = tangentStiffness(model, ws, q);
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
// symmetric: about a steady rotation C carries gyroscopic terms), about `equilibrium`. Each mode's
// share of its energy in the links' bending: with the eigenvector [x; lambda x], the strain energy
// of its elastic part x_e^H K_e x_e (K_e the links' modal stiffness, `elastic_stiffness`) over
// the mode's total energy, taken as |lambda|^2 x^H M x (twice its kinetic energy at its peak,
// which equals its potential energy in an undamped mode).
ModalAnalysis eigenModes(const MatrixXd& mass, const MatrixXd& stiffness, const MatrixXd& damping,
                         const MatrixXd& elastic_stiffness, const VectorXd& equilibrium,
                         bool with_vectors) {
  const Eigen::Index n = mass.rows();
  const Eigen::LLT<MatrixXd> factor(mass);
  MatrixXd state(2 * n, 2 * n);
  state.setZero();
  state.topRightCorner(n, n).setIdentity();
  state.bottomLeftCorner(n, n) = -factor.solve(stiffness);
  state.bottomRightCorner(n, n) = -factor.solve(damping);
  const VectorXd& q = equilibrium;
  const Eigen::EigenSolver<MatrixXd> solver(state, true);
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
      Mode mode;
      mode.frequency_hz = magnitude / (2.0 * std::numbers::pi);
      mode.damping_ratio = -lambda.real() / magnitude;
      mode.eigenvalue = lambda;
      const Eigen::VectorXcd x = solver.eigenvectors().col(k).head(n);
      const double strain = (x.adjoint() * elastic_stiffness * x)(0).real();
      const double total = magnitude * magnitude * (x.adjoint() * mass * x)(0).real();
      mode.elastic_energy_fraction = total > 0.0 ? std::clamp(strain / total, 0.0, 1.0) : 0.0;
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
  return eigenModes(ws.mass_matrix, stiffness, damping, modalStiffness(model), q, with_vectors);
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
  requireHubAngles(model, hub_angles.size(), "rotatingModes");
  if (model.gravity() != 0.0 && hub_rate != 0.0) {
    // Gravity turns with respect to a rotating arm: there is no steady state to linearise about.
    throw InputError(
        "a steady rotation has no equilibrium under gravity (arm.gravity: expected 0)");
  }
  const std::vector<int>& elastic = model.elasticIndices();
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
  ModalAnalysis analysis =
      eigenModes(elasticBlock(ws.mass_matrix, elastic), derivative(d, 0), derivative(d, 1),
                 elasticBlock(modalStiffness(model), elastic), d, with_vectors);
  analysis.equilibrium = q;  // as a whole configuration, like the other analyses'
  return analysis;
}

Eigen::VectorXd clampedFrequencies(const Model& model, Workspace& ws,
                                   const Eigen::Ref<const Eigen::VectorXd>& hub_angles) {
  requireHubAngles(model, hub_angles.size(), "clampedFrequencies");
  const std::vector<int>& elastic = model.elasticIndices();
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
