#include "flexarm/control/lqr.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <complex>
#include <sstream>

#include "flexarm/common/error.hpp"
#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/modal/modal.hpp"

namespace flexarm {
namespace {

// X solving A^T X + X A = C (A real, C symmetric) by Bartels and Stewart's method on the complex
// Schur form A = U T U^H: T^H Y + Y T = U^H C U, column by column (T^H lower triangular), then
// X = U Y U^H.
Eigen::MatrixXd solveLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  const Eigen::Index m = A.rows();
  const Eigen::ComplexSchur<Eigen::MatrixXd> schur(A);
  const Eigen::MatrixXcd& U = schur.matrixU();
  const Eigen::MatrixXcd& T = schur.matrixT();
  const Eigen::MatrixXcd F = U.adjoint() * C * U;
  Eigen::MatrixXcd Y = Eigen::MatrixXcd::Zero(m, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    Eigen::VectorXcd right = F.col(j);
    for (Eigen::Index k = 0; k < j; ++k) {
      right -= T(k, j) * Y.col(k);
    }
    // (T^H + T_jj I) y = right: forward substitution (T^H(i, l) = conj(T(l, i)), lower).
    for (Eigen::Index i = 0; i < m; ++i) {
      std::complex<double> sum = right(i);
      for (Eigen::Index l = 0; l < i; ++l) {
        sum -= std::conj(T(l, i)) * Y(l, j);
      }
      Y(i, j) = sum / (std::conj(T(i, i)) + T(j, j));
    }
  }
  const Eigen::MatrixXd X = (U * Y * U.adjoint()).real();
  return 0.5 * (X + X.transpose());
}

double riccatiResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& P, const Eigen::MatrixXd& gain) {
  const Eigen::MatrixXd linear = A.transpose() * P + P * A;
  const Eigen::MatrixXd residual = linear - P * B * gain + Q;
  return residual.norm() / (Q.norm() + linear.norm());
}

}  // namespace

RiccatiSolution solveContinuousRiccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const Eigen::Index m = A.rows();
  const Eigen::LLT<Eigen::MatrixXd> r_factor(R);
  if (r_factor.info() != Eigen::Success) {
    throw InputError("lqr: the torque weights R must be positive definite");
  }
  const Eigen::MatrixXd r_inverse_bt = r_factor.solve(B.transpose());
  Eigen::MatrixXd hamiltonian(2 * m, 2 * m);
  hamiltonian << A, -B * r_inverse_bt, -Q, -A.transpose();
  const Eigen::ComplexEigenSolver<Eigen::MatrixXd> solver(hamiltonian, true);
  if (solver.info() != Eigen::Success) {
    throw InputError("lqr: the Hamiltonian's eigenvalues were not found");
  }
  // The eigenvalues come in pairs (lambda, -lambda); the stable half spans the solution. An
  // eigenvalue on the imaginary axis means the Riccati equation has no stabilising solution.
  const double scale = std::max(1.0, solver.eigenvalues().cwiseAbs().maxCoeff());
  Eigen::MatrixXcd stable(2 * m, m);
  Eigen::Index found = 0;
  for (Eigen::Index k = 0; k < 2 * m; ++k) {
    const std::complex<double> lambda = solver.eigenvalues()(k);
    if (std::abs(lambda.real()) <= 1e-10 * scale) {
      std::ostringstream message;
      message << "lqr: no stabilising solution: the Hamiltonian has the eigenvalue " << lambda
              << " on the imaginary axis (a motion the torques cannot reach, or that the weights "
                 "do not see)";
      throw InputError(message.str());
    }
    if (lambda.real() < 0.0 && found < m) {
      stable.col(found++) = solver.eigenvectors().col(k);
    }
  }
  if (found != m) {
    throw InputError("lqr: the Hamiltonian's stable eigenvalues are not half of them");
  }
  const Eigen::MatrixXcd top = stable.topRows(m);
  const Eigen::MatrixXcd bottom = stable.bottomRows(m);
  // P = X2 X1^-1, i.e. X1^T P^T = X2^T.
  const Eigen::MatrixXcd p_transposed = top.transpose().partialPivLu().solve(bottom.transpose());
  RiccatiSolution solution;
  const Eigen::MatrixXd p = p_transposed.transpose().real();
  solution.P = 0.5 * (p + p.transpose());
  solution.gain = r_inverse_bt * solution.P;
  solution.residual = riccatiResidual(A, B, Q, solution.P, solution.gain);
  // The eigenvectors lose digits when the arm's eigenvalues span orders of magnitude: refined by
  // Newton's method on the Riccati equation (Kleinman 1968), each step a Lyapunov equation
  // (A - B K)^T P + P (A - B K) = -(Q + K^T R K), converging quadratically from the stabilising
  // gain the eigenvectors give.
  for (int iteration = 0; iteration < 8 && solution.residual > 1e-13; ++iteration) {
    const Eigen::MatrixXd closed = A - B * solution.gain;
    const Eigen::MatrixXd refined =
        solveLyapunov(closed, -(Q + solution.gain.transpose() * R * solution.gain));
    const Eigen::MatrixXd gain = r_inverse_bt * refined;
    const double residual = riccatiResidual(A, B, Q, refined, gain);
    if (!(residual < solution.residual)) {
      break;
    }
    solution.P = refined;
    solution.gain = gain;
    solution.residual = residual;
  }
  if (!(solution.residual < 1e-8)) {
    std::ostringstream message;
    message << "lqr: the Riccati solution is inaccurate (relative residual " << solution.residual
            << "); the weights may be badly scaled";
    throw InputError(message.str());
  }
  return solution;
}

void lqrWeightMatrices(const Model& model, const LqrWeights& weights, Eigen::MatrixXd& Q,
                       Eigen::MatrixXd& R) {
  const int n = model.coordinateCount();
  const int joints = model.linkCount();
  Q = Eigen::MatrixXd::Zero(2 * Eigen::Index{n}, 2 * Eigen::Index{n});
  const auto weight = [](const Eigen::VectorXd& w, int i) { return w.size() > i ? w(i) : 0.0; };
  for (int i = 0; i < joints; ++i) {
    const LinkModel& link = model.link(i);
    const int o = link.coordinate_offset;
    Q(o, o) += weight(weights.theta, i);
    Q(n + o, n + o) += weight(weights.dtheta, i);
    // u_i(L) = phi(L)^T d_i: the weight on it is w phi(L) phi(L)^T on the modal block.
    const Eigen::MatrixXd tip = link.tip_shape * link.tip_shape.transpose();
    Q.block(o + 1, o + 1, link.modes, link.modes) += weight(weights.tip_deflection, i) * tip;
    Q.block(n + o + 1, n + o + 1, link.modes, link.modes) +=
        weight(weights.tip_deflection_rate, i) * tip;
    for (int j = 1; j <= link.modes; ++j) {
      Q(o + j, o + j) += weights.modal;
      Q(n + o + j, n + o + j) += weights.modal;
    }
  }
  R = Eigen::MatrixXd::Zero(joints, joints);
  for (int i = 0; i < joints; ++i) {
    R(i, i) = weight(weights.torque, i);
  }
}

LqrDesign designLqr(const Model& model, const Eigen::VectorXd& hub_angles,
                    const LqrWeights& weights) {
  Workspace workspace(model);
  const LinearizedArm arm = linearizeAtRest(model, workspace, hub_angles);
  LqrDesign design;
  design.A = arm.A;
  design.B = arm.B;
  design.equilibrium = arm.equilibrium;
  design.holding_torques = arm.holding_torques;
  lqrWeightMatrices(model, weights, design.Q, design.R);
  design.riccati = solveContinuousRiccati(design.A, design.B, design.Q, design.R);
  design.gain = design.riccati.gain;
  return design;
}

}  // namespace flexarm
