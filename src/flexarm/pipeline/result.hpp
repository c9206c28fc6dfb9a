#pragma once
// What a run produces: its rows (the state at every output time and the quantities derived from
// it) and its figures of merit. The same Result is what `flexarm run` writes, what the Python
// package returns and what a sweep reduces to one row.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "flexarm/pipeline/tracking_metrics.hpp"
#include "flexarm/simulate/settings.hpp"

namespace flexarm {

/// What the shaper was designed for (summary.json's "shaper").
struct ShaperFigures {
  std::string type = "none";
  bool automatic = false;     // the frequency follows the closed-loop mode along the path
  double frequency_hz = 0.0;  // at the start
  double damping_ratio = 0.0;
  double lowest_hz = 0.0;  // along the path (equal to frequency_hz when fixed)
  double highest_hz = 0.0;
  std::size_t impulses = 0;  // of the sequence that shapes the start
  double length_s = 0.0;     // its last impulse's time
  double delay_s = 0.0;      // its centroid
  std::vector<int> modes;    // the closed-loop modes shaped (1 the lowest)
  std::string scheme = "overlapped";
  std::string space = "joint";  // what was shaped: the hub angles, or the path's timing laws
  /// How much later the shaped command comes to rest than the unshaped one, s (the paper's
  /// "time delay").
  double added_motion_time = 0.0;
  /// Per shaped part (a segment, or the whole command): the frequencies designed for, per mode.
  std::vector<std::vector<double>> part_frequencies_hz;
  [[nodiscard]] bool active() const { return type != "none"; }
};

/// The figures of a run (summary.json). Lengths in m, angles in rad, torques in N m, times in s.
struct Summary {
  bool complete = false;
  double time_reached = 0.0;
  std::string message;                     // why the run stopped early; empty when complete
  Eigen::VectorXd max_abs_tip_deflection;  // per link
  Eigen::VectorXd max_abs_torque;          // per joint
  /// The largest absolute turning rate of each link's base frame (the sum of the hub rates up to
  /// it), rad/s: what the centrifugal loading of the link scales with.
  Eigen::VectorXd max_abs_link_rate;
  Eigen::VectorXd final_theta;
  Eigen::Vector2d final_tip = Eigen::Vector2d::Zero();
  // With a trajectory:
  bool has_trajectory = false;
  double trajectory_duration = 0.0;
  double settle_time = 0.0;  // when the (shaped) command comes to rest
  std::vector<std::string> segment_types;
  std::vector<SegmentTracking> tracking;  // per segment
  ResidualVibration residual;
  ShaperFigures shaper;
  // The integration:
  long rows = 0;
  IntegrationMethod method = IntegrationMethod::kBdf;
  double rtol = 0.0;
  double atol = 0.0;
  long steps = 0;
  long rhs_evaluations = 0;
  long jacobian_evaluations = 0;
  double compute_seconds = 0.0;  // wall time of the run in memory (the files not included)
  /// Findings about a well-formed run that is probably not what was meant, one sentence each
  /// (summary.json "warnings"; `flexarm run` prints them as "flexarm: warning: ..." lines).
  std::vector<std::string> warnings;
};

/// A run's rows and figures. Matrices are row-major, one row per output time.
struct Result {
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::VectorXd t;    // (rows)
  Rows q, v;            // (rows, n): generalised coordinates and rates
  Rows torques;         // (rows, N): the joint torques in effect
  Rows tip;             // (rows, 2): the last link's tip, deflection included
  Rows tip_deflection;  // (rows, N): u_i(L_i)
  Rows theta_ref;       // (rows, N), with a trajectory: the hub-angle command (after shaping)
  Rows tip_ref;         // (rows, 2), with a trajectory: the desired tip path (unshaped)
  std::vector<int> joint_indices;             // index of theta_i in q
  std::vector<std::string> coordinate_names;  // theta_1, d_1_1, ..., per column of q
  Summary summary;
  std::string source;  // the scenario it came from, for messages

  [[nodiscard]] long rows() const { return static_cast<long>(t.size()); }
  [[nodiscard]] int linkCount() const { return static_cast<int>(joint_indices.size()); }
};

/// timeseries.csv's columns (docs/interface.md): t, theta_i, dtheta_i, tip_deflection_i, x, y,
/// torque_i, with a trajectory x_ref, y_ref, theta_ref_i, then the modal coordinates d_i_j.
struct Table {
  std::vector<std::string> header;
  Result::Rows values;  // (rows, header.size())
};
Table timeseriesTable(const Result& result);

/// summary.json's text (docs/interface.md, "Outputs").
std::string summaryJson(const Summary& summary);

}  // namespace flexarm
