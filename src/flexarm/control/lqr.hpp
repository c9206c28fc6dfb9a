#pragma once
// The linear-quadratic regulator of the arm linearised at rest: the gain K minimising
// int (x^T Q x + tau^T R tau) dt for x' = A x + B tau, from the stabilising solution P of the
// continuous algebraic Riccati equation A^T P + P A - P B R^-1 B^T P + Q = 0, K = R^-1 B^T P
// (docs/control.md).

#include <Eigen/Core>

#include "flexarm/control/settings.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {

struct RiccatiSolution {
  Eigen::MatrixXd P;     // symmetric, the cost-to-go x^T P x
  Eigen::MatrixXd gain;  // K = R^-1 B^T P
  double residual = 0.0;  // |A^T P + P A - P B R^-1 B^T P + Q| / (|Q| + |A^T P + P A|), Frobenius
};

/// The stabilising solution of the CARE, from the stable invariant subspace of the Hamiltonian
/// [[A, -B R^-1 B^T], [-Q, -A^T]]: P = X2 X1^-1 for its eigenvectors [X1; X2] of eigenvalues in
/// the left half-plane. Throws flexarm::InputError when there is none (the pair (A, B) not
/// stabilisable, or (A, Q) with a mode on the imaginary axis Q does not see).
RiccatiSolution solveContinuousRiccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

/// An LQR design for a model and weights.
struct LqrDesign {
  Eigen::MatrixXd A, B;          // the linearisation, x = [q, v] - equilibrium
  Eigen::MatrixXd Q, R;          // the weights as matrices
  RiccatiSolution riccati;
  Eigen::MatrixXd gain;          // K, N x 2n
  Eigen::VectorXd equilibrium;   // q of the rest state linearised about (deflections under gravity)
  Eigen::VectorXd holding_torques;  // the joint torques that hold it there
};

/// Q = C^T W C from the output weights (hub angles, tip deflections and their rates, every modal
/// coordinate), R = diag(weights.torque).
void lqrWeightMatrices(const Model& model, const LqrWeights& weights, Eigen::MatrixXd& Q,
                       Eigen::MatrixXd& R);

/// The LQR gain of the arm linearised at rest at `hub_angles` (modal/linearize.hpp).
LqrDesign designLqr(const Model& model, const Eigen::VectorXd& hub_angles,
                    const LqrWeights& weights);

}  // namespace flexarm
