#pragma once
// Modal analysis of the arm linearised at rest: the closed-loop modes with PD gains acting as joint
// stiffness and damping (what `flexarm modes` prints and what an `auto` shaper follows), and the
// modes with the joints held fixed (the clamped arm, for Rayleigh–Ritz convergence checks).

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {

/// One eigenvalue pair lambda, conj(lambda) of the linearised system: omega_n = |lambda|,
/// zeta = -Re(lambda) / |lambda| (the convention of MATLAB's damp()).
struct Mode {
  double frequency_hz = 0.0;        // omega_n / 2 pi
  double damping_ratio = 0.0;       // zeta
  std::complex<double> eigenvalue;  // lambda, Im > 0, 1/s
  /// The share of the mode's energy in the links' bending (0..1): the strain energy of its
  /// deflections over its whole energy. Near 1 a link mode, near 0 a joint (servo) mode, the arm
  /// swinging nearly rigidly against its controller or gravity.
  double elastic_energy_fraction = 0.0;
  /// The state-space eigenvector [dq; dv] of lambda (when asked for): the free response
  /// Re(c vector e^{lambda t}) about the equilibrium.
  Eigen::VectorXcd vector;
};

/// A mode counts as the links' when at least half its energy is in their bending: what an `auto`
/// shaper shapes (shaper.modes counts these).
inline constexpr double kLinkModeEnergyFraction = 0.5;
[[nodiscard]] inline bool isLinkMode(const Mode& mode) {
  return mode.elastic_energy_fraction >= kLinkModeEnergyFraction;
}

struct ModalAnalysis {
  /// Oscillatory modes (complex pairs, 0 <= zeta < 1, and undamped ones), lowest frequency first.
  std::vector<Mode> modes;
  /// Real eigenvalues (overdamped or unstable motions), in 1/s, ascending in magnitude. Free joints
  /// without gravity give zeros here.
  std::vector<double> real_eigenvalues;
  /// The configuration that was linearised: the commanded angles with the deflections (and, under
  /// gravity with PD, the hub angles) at their static equilibrium.
  Eigen::VectorXd equilibrium;

  /// The positions in `modes` of the link modes (isLinkMode), lowest first.
  [[nodiscard]] std::vector<std::size_t> linkModes() const {
    std::vector<std::size_t> found;
    for (std::size_t k = 0; k < modes.size(); ++k) {
      if (isLinkMode(modes[k])) {
        found.push_back(k);
      }
    }
    return found;
  }
};

/// Joint stiffness and damping from a PD controller (diagonal gains, one per joint); empty vectors
/// mean free joints.
struct JointImpedance {
  Eigen::VectorXd stiffness;  // Kp, N m/rad
  Eigen::VectorXd damping;    // Kd, N m s/rad
};

/// Linearises M q'' + C q' + K q = 0 about the static equilibrium near `hub_angles` (size N) with
/// the impedance as joint stiffness and damping, gravity's stiffness when gravity is on, and the
/// modal damping of the links; returns its modes.
ModalAnalysis closedLoopModes(const Model& model, Workspace& workspace,
                              const Eigen::Ref<const Eigen::VectorXd>& hub_angles,
                              const JointImpedance& impedance, bool with_vectors = false);

/// A linear feedback of the whole state on the joint torques about a reference,
///   tau = reference_torques - position (q - q_ref) - rate v   (position, rate: N x n),
/// q_ref the commanded hub angles with the reference deflections: a PD law is diagonal on the hub
/// angles (no reference torques: under gravity its hubs sag); a deflection or full-state feedback
/// has entries on the modal coordinates too (and need not be symmetric); an LQR law carries the
/// torques and deflections of the rest state it was designed about.
struct JointFeedback {
  Eigen::MatrixXd position;  // N m per unit of each coordinate
  Eigen::MatrixXd rate;
  Eigen::VectorXd reference_deflections;  // the modal entries of q_ref (size n; empty: zero)
  Eigen::VectorXd reference_torques;      // N m, per joint (empty: zero)
};

/// PD's feedback: Kp and Kd on each hub angle and rate (empty impedance: free joints).
JointFeedback pdFeedback(const Model& model, const JointImpedance& impedance);

/// The modes of the arm under a linear feedback, linearised about its static equilibrium near
/// `hub_angles` (the commanded angles): M q'' + (D + S rate) q' + (K_t + S position) q = 0, S
/// putting the torques on the hub-angle rows, K_t the tangent stiffness of the elastic and gravity
/// forces. The equilibrium balances gravity with the elastic forces and the feedback's torques over
/// every coordinate (a hub without position feedback is held where it is commanded). One mechanism
/// for every law: closedLoopModes is this with pdFeedback.
ModalAnalysis feedbackModes(const Model& model, Workspace& workspace,
                            const Eigen::Ref<const Eigen::VectorXd>& hub_angles,
                            const JointFeedback& feedback, bool with_vectors = false);

/// The arm linearised at rest at hub angles held fixed by joint torques (no controller), about the
/// static equilibrium of its deflections (under gravity; undeformed without): for x = [q, v] -
/// [equilibrium, 0] and tau - holding_torques, x' = A x + B tau, A = [[0, I], [-M^-1 K, -M^-1 D]],
/// B = [[0], [M^-1 S]] (S puts the joint torques on the hub-angle rows).
struct LinearizedArm {
  Eigen::MatrixXd A, B;                      // 2n x 2n, 2n x N
  Eigen::MatrixXd mass, stiffness, damping;  // M, K (gravity's included), D at the equilibrium
  Eigen::VectorXd equilibrium;               // q
  Eigen::VectorXd holding_torques;           // N m, per joint: gravity's torques there
};
LinearizedArm linearizeAtRest(const Model& model, Workspace& workspace,
                              const Eigen::Ref<const Eigen::VectorXd>& hub_angles);

/// The links' modes about a steady rotation: the first hub turning at `hub_rate` [rad/s], the other
/// joints held at their angles (hub_angles, size N), the deflections at their steady centrifugal
/// equilibrium. Linearises the elastic rows of the dynamics with the joints prescribed,
/// M_dd x'' + C x' + K x = 0 (K: elastic stiffness, the centrifugal softening of the transverse
/// motion and, with geometric stiffening on, the centrifugal stiffening; C: modal damping and
/// gyroscopic terms). The eigenvectors, when asked for, are over the elastic coordinates only.
/// Without geometric stiffening a link's lowest frequency falls as the rate rises and the link
/// buckles (real eigenvalues) once the rate passes it. Throws InputError (a message without the
/// caller's key, which the caller adds) under gravity with a nonzero rate (no steady state) and
/// when Newton's method finds no steady deflection.
ModalAnalysis rotatingModes(const Model& model, Workspace& workspace,
                            const Eigen::Ref<const Eigen::VectorXd>& hub_angles, double hub_rate,
                            bool with_vectors = false);

/// Natural frequencies (rad/s, ascending) of the undamped arm with every joint held fixed at
/// `hub_angles` and no gravity: the generalised eigenproblem of the elastic block of K and M.
Eigen::VectorXd clampedFrequencies(const Model& model, Workspace& workspace,
                                   const Eigen::Ref<const Eigen::VectorXd>& hub_angles);

}  // namespace flexarm
