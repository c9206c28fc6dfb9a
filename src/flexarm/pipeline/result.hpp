#pragma once
// What a run produces: its rows (the state at every output time and the quantities derived from
// it) and its figures of merit. The same Result is what `flexarm run` writes, what the Python
// package returns and what a sweep reduces to one row.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "flexarm/simulate/settings.hpp"

namespace flexarm {

/// Figures not measured (a segment the run never reached; the distance to the path of a joint
/// move, which has no geometric path) are NaN: null in summary.json, empty in CSV files.
struct SegmentTracking {
  double max_error_time_aligned = std::numeric_limits<double>::quiet_NaN();  // m
  double max_error_to_path = std::numeric_limits<double>::quiet_NaN();       // m
  /// The tip against the command it was given: the rigid arm's tip at the commanded hub angles
  /// (after shaping), at the same time. What the controller and the links leave.
  double max_error_to_command = std::numeric_limits<double>::quiet_NaN();  // m
  /// How far the command's own rigid tip strays from the path: what shaping the hub angles does
  /// to the geometry (zero, to round-off, for an unshaped or path-shaped command).
  double command_max_deviation_from_path = std::numeric_limits<double>::quiet_NaN();  // m
};

struct ResidualVibration {
  bool measured = false;   // false when the run ends before the command comes to rest
  double from_time = 0.0;  // s
  Eigen::VectorXd max_abs_tip_deflection;  // per link, m
  double max_tip_distance = 0.0;           // m, from the path's end point
  double tip_distance_at_rest = 0.0;       // m, from the end point, when the command comes to rest
};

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

/// The figures of a run (summary.json; each declared in pipeline/figures.cpp). Lengths in m,
/// angles in rad, torques in N m, times in s; NaN for a figure not measured.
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
  /// The largest |bending moment| at each link's root (N m), and |surface strain| there (NaN for a
  /// link whose thickness is not known).
  Eigen::VectorXd max_abs_root_moment;
  Eigen::VectorXd max_abs_root_strain;
  /// From when on the tip stays within `settling_tolerance` of the point where it ends (s); NaN
  /// when it does not come to rest, with the reason in `settling_note`.
  double settling_time = std::numeric_limits<double>::quiet_NaN();
  double settling_tolerance = 1e-3;  // m
  std::string settling_note;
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
  /// Whether the run completed without leaving the model's range (docs/model.md, "Validity"): no
  /// tip deflection beyond kMaxDeflectionFraction of its link, no tip slope beyond kMaxTipSlope, no
  /// torque at its limit for most of the run. A finding says which limit was passed.
  bool within_model = false;
  /// Findings about a well-formed run that is probably not what was meant, one sentence each
  /// (summary.json "warnings"; `flexarm run` prints them as "flexarm: warning: ..." lines).
  std::vector<std::string> warnings;
};

/// A run's rows and figures: the rows as timeseries.csv has them (one column per declared row
/// output, outputs/outputs.hpp), row-major, one row per output time.
struct Result {
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  std::vector<std::string> header;            // timeseries.csv's columns
  Rows values;                                // (rows, header.size())
  std::vector<int> joint_indices;             // index of theta_i in q
  std::vector<std::string> coordinate_names;  // theta_1, d_1_1, ..., per entry of q
  Summary summary;
  std::string source;  // the scenario it came from, for messages
  /// With sensitivities (calibration/sensitivities.hpp): the scenario keys differentiated and, per
  /// key, d values / d key in the shape of `values` (a row per output time, a column per column).
  std::vector<std::string> sensitivity_keys;
  std::vector<Rows> sensitivities;

  [[nodiscard]] long rows() const { return static_cast<long>(values.rows()); }
  [[nodiscard]] int linkCount() const { return static_cast<int>(joint_indices.size()); }
  /// The position of a column by name, or -1.
  [[nodiscard]] Eigen::Index column(std::string_view name) const;
  /// A column's values; throws std::out_of_range naming it when the run has no such column.
  [[nodiscard]] Eigen::VectorXd columnValues(std::string_view name) const;
  /// d column / d key at every row; throws std::out_of_range naming the key or the column the run
  /// does not have.
  [[nodiscard]] Eigen::VectorXd sensitivity(std::string_view key, std::string_view column) const;
  /// The generalised coordinates and rates (rows, n), gathered from the columns theta_i, d_i_j,
  /// dtheta_i and dd_i_j.
  [[nodiscard]] Rows q() const;
  [[nodiscard]] Rows v() const;
};

/// Whether a Result keeps its rows or only its figures (a sweep's runs).
enum class RowStorage { kKeep, kFiguresOnly };

/// summary.json's text (docs/interface.md, "Outputs").
std::string summaryJson(const Summary& summary);

}  // namespace flexarm
