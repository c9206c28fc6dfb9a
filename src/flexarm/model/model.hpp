#pragma once
// The arm model: built and validated once from its parameters, immutable afterwards.
//
// A planar serial chain of links, base to tip. Link i is an Euler–Bernoulli beam of length L_i,
// mass per length rhoA_i and flexural rigidity EI_i, clamped to its joint; its transverse
// deflection in its own frame (x along the tangent at its root) is u_i(x) = sum_j phi_ij(x) d_ij
// with the clamped-free modes phi_ij (the paper's) or the clamped-mass modes of a cantilever
// carrying the link's distal load (beam_modes.hpp). A rotor of inertia J_i at joint i turns with
// the absolute angle of link i's root tangent. A tip mass (a motor's stator) may sit at any link's
// tip, and the payload is a point mass at the last link's tip, each with a rotary inertia turning
// with the tip tangent. With geometric stiffening each link's points also move along it by the
// foreshortening u_a(x) = -1/2 d^T H(x) d. Gravity acts along -y.
//
// Everything that depends only on the parameters (the modal integrals of eqs. 1, 2 and 7 of the
// paper) is computed here, once; algorithms read the model and write only their Workspace.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "flexarm/common/names.hpp"
#include "flexarm/model/beam_modes.hpp"

namespace flexarm {

/// Largest number of assumed modes per link (the workspace uses fixed-capacity storage of this
/// size, so nothing in the dynamics allocates). Euler–Bernoulli theory itself stops being
/// physical long before this many modes on a slender link.
inline constexpr int kMaxModesPerLink = 12;
/// Largest number of links a model may have.
inline constexpr int kMaxLinks = 100;
/// Size of a link's extended twist [omega, v_x, v_y, ddot_1 .. ddot_m].
inline constexpr int kMaxBodyDimension = 3 + kMaxModesPerLink;

/// Which assumed modes a link uses.
enum class ModeShapes {
  kClampedFree,  // the paper's: a cantilever with a free tip
  kClampedMass,  // a cantilever carrying the load beyond its tip (its mass and rotary inertia)
};
inline constexpr NameTable<ModeShapes, 2> kModeShapesNames{
    {{ModeShapes::kClampedFree, "clamped_free"}, {ModeShapes::kClampedMass, "clamped_mass"}}};

/// What a user specifies of one link.
struct LinkParameters {
  double length = 0.0;             // m
  double mass_per_length = 0.0;    // kg/m
  double flexural_rigidity = 0.0;  // EI, N m^2
  int modes = 0;                   // assumed modes; 0 makes the link rigid
  double hub_inertia = 0.0;        // kg m^2
  double modal_damping = 0.0;      // damping ratio of every mode of the link
  /// A point mass and rotary inertia fixed to the link's tip (a motor's stator at the next joint),
  /// the inertia turning with the tip tangent.
  double tip_mass = 0.0;     // kg
  double tip_inertia = 0.0;  // kg m^2
  ModeShapes mode_shapes = ModeShapes::kClampedFree;
  /// The section's depth across the bending plane (m): what turns the bending moment into the
  /// surface strain of a gauge, eps = (t / 2) w''. Zero when unknown (moments only).
  double thickness = 0.0;
  /// Points along the link (m from its root, in [0, L]) where the bending moment (and the
  /// strain, with a thickness) are output besides the root.
  std::vector<double> stations{};
  bool operator==(const LinkParameters&) const = default;
};

struct PayloadParameters {
  double mass = 0.0;     // kg
  double inertia = 0.0;  // kg m^2, about the tip, turning with the tip tangent
  bool operator==(const PayloadParameters&) const = default;
};

struct ArmParameters {
  std::vector<LinkParameters> links;
  PayloadParameters payload;
  double gravity = 0.0;  // m/s^2 along -y
  /// The axial shortening of the bent links, u_x = -1/2 int_0^x (w')^2, in the kinematics, and
  /// with it the centrifugal (and axial-load) stiffening (docs/model.md). Off: the paper's model.
  bool geometric_stiffening = false;
  /// The hub angles (rad, one per link) at which a clamped-mass link's distal load is lumped;
  /// empty: the straight arm. The loader gives the run's initial configuration.
  std::vector<double> load_configuration;
  bool operator==(const ArmParameters&) const = default;
};

/// The integrals of one link that the equations of motion need, all computed once.
/// rho = mass per length; phi = column vector of the link's mode shapes.
struct LinkModel {
  LinkParameters parameters;
  int modes = 0;
  int coordinate_offset = 0;  // index of theta_i in q; d_i1 .. d_im follow it

  double mass = 0.0;           // rho L
  double first_moment = 0.0;   // rho L^2 / 2  (int rho x dx)
  double second_moment = 0.0;  // rho L^3 / 3  (int rho x^2 dx)

  Eigen::VectorXd lambdas;  // beta_j L
  /// The link as a cantilever carrying everything outboard of it (lumped at its tip, at the
  /// arm's load configuration), as its modes represent it: omega_j, rad/s, ascending. For
  /// clamped-mass modes (and clamped-free ones without a load) the shapes' own frequencies.
  Eigen::VectorXd natural_frequencies;
  Eigen::VectorXd shape_integral;   // int rho phi dx
  Eigen::VectorXd shape_moment;     // int rho x phi dx
  Eigen::MatrixXd modal_mass;       // int rho phi phi^T dx
  Eigen::MatrixXd modal_stiffness;  // int EI phi'' phi''^T dx  (eq. 7)
  /// Gives each mode of the loaded cantilever (natural_frequencies) exactly the ratio zeta:
  /// diagonal 2 zeta omega_j M_jj (loaded modal mass) when the modes are its own, full otherwise.
  Eigen::MatrixXd modal_damping;
  Eigen::VectorXd tip_shape;  // phi(L)
  Eigen::VectorXd tip_slope;  // phi'(L)
  /// phi''(0): the link's curvature at its root per unit of each modal coordinate, so that the
  /// root's bending moment is EI phi''(0)^T d (what a strain gauge at the root reads).
  Eigen::VectorXd root_curvature;
  /// phi''(x_s) at the link's stations, one column per station (modes x stations).
  Eigen::MatrixXd station_curvature;
  std::vector<CantileverMode> shapes;

  /// The load fixed to the tip that the dynamics carry: the link's tip_mass and tip_inertia,
  /// plus the payload on the last link.
  double tip_load_mass = 0.0;     // kg
  double tip_load_inertia = 0.0;  // kg m^2
  /// Clamped-mass modes: the rigid load they were designed for (everything outboard, lumped at
  /// the tip, its inertia about the tip); zero for clamped-free modes.
  double mode_load_mass = 0.0;
  double mode_load_inertia = 0.0;

  /// Geometric stiffening (zero when off): with H(x) = int_0^x phi' phi'^T, the foreshortening
  /// of a point is -1/2 d^T H(x) d; H_L = H(L); the integrals the kinetic energy needs, the tip
  /// load included: H_t = int rho H dx + m_tip H_L and G_t = int rho x H dx + m_tip L H_L.
  Eigen::MatrixXd foreshortening_tip;     // H_L
  Eigen::MatrixXd foreshortening_mass;    // H_t
  Eigen::MatrixXd foreshortening_moment;  // G_t
  /// The higher-order integrals of the foreshortened kinetic energy (kept whole, so that the link
  /// mass matrix stays a Gram matrix, positive definite at any deflection), the tip load included:
  ///   P_abc = int rho phi_a H_bc dx + m phi_a(L) H_L,bc     at (a m + b) m + c,
  ///   Q_abce = int rho H_ab H_ce dx + m H_L,ab H_L,ce       at ((a m + b) m + c) m + e.
  Eigen::VectorXd foreshortening_coupling;  // P
  Eigen::VectorXd foreshortening_square;    // Q
};

class Model {
 public:
  /// Validates the parameters and computes every modal integral. Throws flexarm::InputError
  /// naming the offending key (e.g. "arm.links[1].length: expected a positive length in m, got 0").
  static Model build(const ArmParameters& parameters);

  [[nodiscard]] int linkCount() const { return static_cast<int>(links_.size()); }
  /// Number of generalised coordinates: links plus all modes.
  [[nodiscard]] int coordinateCount() const { return coordinate_count_; }
  [[nodiscard]] const LinkModel& link(int i) const { return links_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] const std::vector<LinkModel>& links() const { return links_; }
  [[nodiscard]] const PayloadParameters& payload() const { return parameters_.payload; }
  [[nodiscard]] double gravity() const { return parameters_.gravity; }
  [[nodiscard]] bool geometricStiffening() const { return parameters_.geometric_stiffening; }
  [[nodiscard]] const ArmParameters& parameters() const { return parameters_; }
  /// Index of theta_i in q for each link.
  [[nodiscard]] const std::vector<int>& jointIndices() const { return joint_indices_; }
  /// Index in q of every link's modal coordinates d_i_j, base to tip (q without its thetas).
  [[nodiscard]] const std::vector<int>& elasticIndices() const { return elastic_indices_; }
  /// The names of q's entries, as timeseries.csv's columns: theta_1, d_1_1, d_1_2, theta_2, ...
  [[nodiscard]] std::vector<std::string> coordinateNames() const;
  /// Total mass of links, tip masses and payload.
  [[nodiscard]] double totalMass() const;
  /// Sum of the link lengths: the reach of the straight arm.
  [[nodiscard]] double reach() const;

 private:
  Model() = default;
  ArmParameters parameters_;
  std::vector<LinkModel> links_;
  std::vector<int> joint_indices_;
  std::vector<int> elastic_indices_;
  int coordinate_count_ = 0;
};

}  // namespace flexarm
