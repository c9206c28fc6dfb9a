#pragma once
// The equations of motion written literally as the paper's matrix products (section 2.1, eqs.
// 1–10): the block matrices M = diag(M_i), N_l (block lower-triangular in the products of the
// A_{i,i-1}), N_d = diag(P_i) and their time derivatives are assembled in full, and
//
//   I = N_d^T N_l^T M N_l N_d,   h = N_d^T N_l^T (M (N_l N_d' + N_l' N_d) q' + gamma)   (eq. 6)
//
// are formed as dense products, with the payload's I_p = m_p J^T J and h_p (eq. 10). It is the
// reference that the recursive library algorithms are measured against (bench/) and checked
// against (tests/dynamics/literal_denoc_test.cpp); it allocates freely and is O(N^3).

#include <Eigen/Core>
#include <vector>

#include "flexarm/model/model.hpp"

namespace flexarm::literal {

class LiteralDenoc {
 public:
  explicit LiteralDenoc(const Model& model);

  /// I + I_p of eq. 6 and 10a.
  const Eigen::MatrixXd& massMatrix(const Eigen::VectorXd& q);
  /// h + h_p of eq. 6 and 10b.
  const Eigen::VectorXd& velocityProducts(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  /// The generalised gravity force g(q) (the paper's -tau^g), gravity along -y.
  const Eigen::VectorXd& gravityForces(const Eigen::VectorXd& q);
  /// q'' = I^-1 (Q - h - g - K q - D q').
  const Eigen::VectorXd& forwardDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                         const Eigen::VectorXd& applied);

 private:
  // Assembles every block matrix at (q, v).
  void assemble(const Eigen::VectorXd& q, const Eigen::VectorXd& v);

  const Model& model_;
  int n_ = 0;           // generalised coordinates
  int twist_size_ = 0;  // sum over the links of 3 + m_i
  std::vector<int> block_offset_;

  Eigen::MatrixXd body_mass_;        // M = diag(M_i), eq. 1
  Eigen::VectorXd convective_;       // gamma = [gamma_1; ...; gamma_N], eq. 2
  Eigen::MatrixXd n_l_, n_l_rate_;   // N_l and its time derivative
  Eigen::MatrixXd n_d_, n_d_rate_;   // N_d and its time derivative (zero: P_i is constant)
  Eigen::MatrixXd payload_point_;    // 2 x twist_size: the tip's velocity from the twists, B(L)
  Eigen::RowVectorXd payload_turn_;  // 1 x twist_size: the tip tangent's angular rate
  Eigen::VectorXd payload_bias_;     // c(L): velocity part of the tip's acceleration
  Eigen::VectorXd base_rate_;        // the base's upward acceleration g, as a twist rate of link 1

  Eigen::MatrixXd mass_matrix_;
  Eigen::VectorXd velocity_products_, gravity_forces_, accelerations_;
};

}  // namespace flexarm::literal
