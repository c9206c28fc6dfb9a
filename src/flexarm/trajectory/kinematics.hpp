#pragma once
// Kinematics of the RIGID planar serial arm (straight links of lengths L_1 … L_N, base joint at
// the origin): forward kinematics, the Jacobian and J̇θ̇, inverse kinematics (closed form for two
// links, damped least squares otherwise) and the joint rates and accelerations that realise a
// tip velocity and acceleration.
//
// Conventions (docs/trajectory.md): θ1 is measured from the x axis, θi (i > 1) from link i − 1,
// so link k points along the absolute angle φ_k = θ1 + … + θk and the tip is
// p = Σ L_k (cos φ_k, sin φ_k).
//
// Nothing here allocates except the functions documented to return new matrices; outputs go to
// caller-sized vectors, so the evaluation functions may run inside the simulator's right-hand
// side.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "flexarm/trajectory/spec.hpp"

namespace flexarm::trajectory {

/// Settings of the damped-least-squares (Levenberg–Marquardt) inverse kinematics.
struct DlsOptions {
  int max_iterations = 100;
  /// Converged when the tip misses the target by at most this fraction of the arm's reach.
  double tolerance = 1e-13;
  /// The damping λ² = damping · |error| · reach (m²): it fades as the error does, so the last
  /// iterations are Gauss–Newton steps and converge quadratically.
  double damping = 0.1;
  /// No joint moves by more than this in one iteration, rad.
  double max_step = 0.5;
};

struct DlsResult {
  bool converged;
  int iterations;
  double residual;  ///< |p(θ) − target|, m
};

class RigidArm {
 public:
  /// `link_lengths`: base to tip, m, at least one, each positive and finite; otherwise throws
  /// std::invalid_argument.
  explicit RigidArm(std::vector<double> link_lengths);

  [[nodiscard]] std::size_t linkCount() const { return lengths_.size(); }
  [[nodiscard]] const std::vector<double>& linkLengths() const { return lengths_; }
  /// The farthest the tip gets from the base, Σ L_k, m.
  [[nodiscard]] double reach() const { return reach_; }
  /// The radius of the disc about the base that the tip cannot enter, max(0, 2 max L_k − Σ L_k),
  /// m.
  [[nodiscard]] double innerReach() const { return inner_reach_; }

  // In every function below `theta` (rad) and the joint-space outputs have linkCount() entries.

  /// p(θ), m.
  [[nodiscard]] Eigen::Vector2d tipPosition(const Eigen::Ref<const Eigen::VectorXd>& theta) const;
  /// The base and every joint and the tip: column k is the root of link k + 1, the last column
  /// the tip. `points` must be 2 × (linkCount() + 1).
  void jointPositions(const Eigen::Ref<const Eigen::VectorXd>& theta,
                      Eigen::Ref<Eigen::Matrix2Xd> points) const;
  /// J = ∂p/∂θ into `jacobian` (2 × linkCount()): column k is the vector from joint k to the tip
  /// turned by +90°.
  void jacobian(const Eigen::Ref<const Eigen::VectorXd>& theta,
                Eigen::Ref<Eigen::Matrix2Xd> jacobian) const;
  /// J as a new matrix (allocates).
  [[nodiscard]] Eigen::Matrix2Xd jacobian(const Eigen::Ref<const Eigen::VectorXd>& theta) const;
  /// ṗ = J θ̇, m/s.
  [[nodiscard]] Eigen::Vector2d tipVelocity(
      const Eigen::Ref<const Eigen::VectorXd>& theta,
      const Eigen::Ref<const Eigen::VectorXd>& theta_rate) const;
  /// J̇ θ̇ = −Σ L_k φ̇_k² (cos φ_k, sin φ_k), m/s², so that p̈ = J θ̈ + J̇ θ̇.
  [[nodiscard]] Eigen::Vector2d jacobianRateProduct(
      const Eigen::Ref<const Eigen::VectorXd>& theta,
      const Eigen::Ref<const Eigen::VectorXd>& theta_rate) const;

  /// How far θ is from a singular configuration, in [0, 1]: sqrt(det J Jᵀ) divided by its upper
  /// bound sqrt(Σ_{i<j} (L_i + … + L_{j−1})² (L_j + … + L_N)²). For two links it is |sin θ2|.
  /// 0 when the arm is fully stretched or folded. A single link has no singular configuration
  /// (its tip moves on a circle) and gets 1.
  [[nodiscard]] double singularityMeasure(const Eigen::Ref<const Eigen::VectorXd>& theta) const;

  /// θ̇ = J⁺ ṗ (rad/s), the minimum-norm rates; for two links J⁺ = J⁻¹. Precondition: θ is not
  /// singular (singularityMeasure(θ) > 0). One link: θ̇ = Jᵀ ṗ / (Jᵀ J), the tangential part.
  void jointRates(const Eigen::Ref<const Eigen::VectorXd>& theta,
                  const Eigen::Vector2d& tip_velocity,
                  const Eigen::Ref<Eigen::VectorXd>& theta_rate) const;
  /// θ̈ = J⁺ (p̈ − J̇ θ̇) (rad/s²): the minimum-norm solution of J θ̈ + J̇ θ̇ = p̈, for any θ̇.
  /// Same precondition as jointRates.
  void jointAccelerations(const Eigen::Ref<const Eigen::VectorXd>& theta,
                          const Eigen::Ref<const Eigen::VectorXd>& theta_rate,
                          const Eigen::Vector2d& tip_acceleration,
                          const Eigen::Ref<Eigen::VectorXd>& theta_acceleration) const;

  /// The motion of the minimum-norm rate flow θ̇ = J⁺(θ) ṗ: the rates and their time derivative
  /// θ̈ = d/dt (J⁺ ṗ) = J⁺ (p̈ − J̇ θ̇ − J w) + w with w = J̇ᵀ (J Jᵀ)⁻¹ ṗ. The w terms are the
  /// motion of J⁺ itself in the nullspace; they vanish for two links (J⁺ = J⁻¹), where this is
  /// jointRates followed by jointAccelerations. Same precondition as jointRates.
  void minimumNormMotion(const Eigen::Ref<const Eigen::VectorXd>& theta,
                         const Eigen::Vector2d& tip_velocity,
                         const Eigen::Vector2d& tip_acceleration,
                         Eigen::Ref<Eigen::VectorXd> theta_rate,
                         Eigen::Ref<Eigen::VectorXd> theta_acceleration) const;

  /// Closed-form inverse kinematics of a two-link arm (precondition linkCount() == 2): θ2 =
  /// atan2(∓√(1 − c²), c) with c = (|p|² − L1² − L2²) / (2 L1 L2), the minus sign for Elbow::kUp,
  /// and θ1 = atan2(y, x) − atan2(L2 sin θ2, L1 + L2 cos θ2), evaluated as one atan2, in (−π, π].
  /// Returns false, leaving `theta` unchanged, if the point is out of reach (|c| > 1 beyond
  /// round-off); a point on the boundary gets the stretched or folded arm.
  [[nodiscard]] bool twoLinkInverse(const Eigen::Vector2d& tip, Elbow elbow,
                                    Eigen::Ref<Eigen::VectorXd> theta) const;

  /// twoLinkInverse's configuration with the two link vectors it implies: a = L1 (cos θ1, sin θ1)
  /// and b = tip − a, found without trigonometry (θ1 from a single atan2, in (−π, π]).
  struct TwoLinkPose {
    double theta1 = 0.0;
    double theta2 = 0.0;
    Eigen::Vector2d first_link = Eigen::Vector2d::Zero();   ///< a, m
    Eigen::Vector2d second_link = Eigen::Vector2d::Zero();  ///< b, m
  };
  bool twoLinkPose(const Eigen::Vector2d& tip, Elbow elbow, TwoLinkPose& pose) const;

  /// A two-link arm's θ̇ = J⁻¹ ṗ and θ̈ = J⁻¹ (p̈ − J̇ θ̇) from its link vectors a and b (J = [a⊥ +
  /// b⊥, b⊥], det J = a × b = L1 L2 sin θ2, J̇ θ̇ = −θ̇1² a − (θ̇1 + θ̇2)² b). Not at a singularity.
  static void twoLinkMotion(const Eigen::Vector2d& first_link, const Eigen::Vector2d& second_link,
                            const Eigen::Vector2d& tip_velocity,
                            const Eigen::Vector2d& tip_acceleration,
                            Eigen::Ref<Eigen::VectorXd> theta_rate,
                            const Eigen::Ref<Eigen::VectorXd>& theta_acceleration);

  /// Damped least squares from the configuration in `theta` (the seed) to one whose tip is at
  /// `tip`, updating `theta` in place. Each step is Δθ = Jᵀ (J Jᵀ + λ² I)⁻¹ e: the smallest joint
  /// motion that reduces the error e, so the solution found is the one the seed leads to
  /// continuously. Does not allocate.
  [[nodiscard]] DlsResult solveFromSeed(const Eigen::Vector2d& tip,
                                        Eigen::Ref<Eigen::VectorXd> theta,
                                        const DlsOptions& options = {}) const;

  /// A configuration with the tip at `tip` on the requested branch, for any number of links.
  /// One link: θ1 = atan2(y, x) (the tip must lie on the circle of radius L1). Two links:
  /// twoLinkInverse. N > 2: the arm bent uniformly, θ2 = … = θN = ∓β (minus for Elbow::kUp,
  /// which puts the joints on the counter-clockwise side of the line from the base to the tip,
  /// as for two links), with the smallest β ∈ [0, π] that reaches |tip|, polished by
  /// solveFromSeed. Returns false if no configuration was found (out of reach).
  [[nodiscard]] bool initialConfiguration(const Eigen::Vector2d& tip, Elbow elbow,
                                          Eigen::Ref<Eigen::VectorXd> theta) const;

 private:
  std::vector<double> lengths_;
  double reach_;
  double inner_reach_;
  double singularity_normaliser_;  // the upper bound of sqrt(det J Jᵀ)

  // J Jᵀ and the tip at θ, without storing J.
  [[nodiscard]] Eigen::Matrix2d jacobianGram(const Eigen::Ref<const Eigen::VectorXd>& theta,
                                             const Eigen::Vector2d& tip) const;
  // θ_out = J⁺ v for a non-singular θ (the solve behind jointRates and jointAccelerations).
  void applyPseudoInverse(const Eigen::Ref<const Eigen::VectorXd>& theta, const Eigen::Vector2d& v,
                          Eigen::Ref<Eigen::VectorXd> out) const;
};

}  // namespace flexarm::trajectory
