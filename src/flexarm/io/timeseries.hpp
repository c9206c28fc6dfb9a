#pragma once
// The run's outputs: timeseries.csv rows as the simulator produces them, and the figures of the
// run for summary.json (shared/interface.md fixes the columns and keys).

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "flexarm/control/controller.hpp"
#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/simulate/simulator.hpp"

namespace flexarm::io {

/// The desired tip position at time t (the unshaped path), for the x_ref, y_ref columns.
using TipReference = std::function<Eigen::Vector2d(double)>;

/// Figures gathered while recording.
struct RunFigures {
  Eigen::VectorXd max_abs_tip_deflection;  // per link, m
  Eigen::VectorXd max_abs_torque;          // per joint, N m
  Eigen::VectorXd final_theta;             // rad
  Eigen::Vector2d final_tip = Eigen::Vector2d::Zero();
};

class BackgroundWriter;

/// Gathers the figures of each row as the simulator records it and writes the rows as CSV. With a
/// stream, the rows' derived columns (tip deflections, tip, desired tip), the figures and the
/// observer are computed, and the numbers formatted (shortest round-trip decimal, the text of
/// std::to_chars, by io::formatShortest),
/// on a thread of their own while the simulation goes on: formatting alone costs about half as
/// much as the integration (docs/performance.md). Rows reach the stream in order, in blocks;
/// finish() writes the last, and the figures are whole once it has returned. The model and the
/// tip reference are read from that thread too (both are immutable); the controller is asked for
/// its reference only on the recording thread.
class TimeseriesRecorder final : public SampleSink {
 public:
  /// Writes the header at once. With a tip reference, x_ref, y_ref and theta_ref_i are added.
  /// With no stream (nullptr) nothing is formatted: only the figures are gathered.
  TimeseriesRecorder(const Model& model, JointController& controller, std::ostream* out,
                     TipReference tip_reference = {});
  ~TimeseriesRecorder() override;
  TimeseriesRecorder(const TimeseriesRecorder&) = delete;
  TimeseriesRecorder& operator=(const TimeseriesRecorder&) = delete;
  void record(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
              const Eigen::VectorXd& torques) override;
  /// Writes every row recorded so far to the stream and waits for it; call before the stream is
  /// closed. Recording after finish() starts the writer again.
  void finish();
  [[nodiscard]] const RunFigures& figures() const { return figures_; }

  /// Optional observer of each row (figures of merit computed elsewhere): time, tip position,
  /// tip deflections per link, desired tip position (the tip itself without a reference). Called
  /// in row order, from the writer's thread when there is a stream: what it touches must be left
  /// alone until finish() has returned.
  std::function<void(double, const Eigen::Vector2d&, const Eigen::VectorXd&,
                     const Eigen::Vector2d&)>
      observer;

 private:
  void startWriter();
  // Fills in a row's derived columns from its state columns and gathers its figures.
  void completeRow(double* row);
  void gather(const double* row, const Eigen::Vector2d& tip, const Eigen::Vector2d& desired);
  const Model& model_;
  JointController& controller_;
  std::ostream* out_;
  TipReference tip_reference_;
  Workspace workspace_;              // completeRow()'s
  Eigen::VectorXd q_, deflections_;  // completeRow()'s
  Eigen::VectorXd reference_angles_, reference_rates_;
  RunFigures figures_;
  std::vector<double> block_;  // rows not yet handed to the writer, one value per column
  std::size_t columns_ = 0;
  // Where each group of columns starts in a row (the header's order).
  struct ColumnLayout {
    std::size_t theta = 0, rate = 0, deflection = 0, tip = 0, torque = 0;
    std::size_t desired = 0, reference = 0;  // with a tip reference only
    std::size_t modal = 0;
  } layout_;
  std::unique_ptr<BackgroundWriter> writer_;
};

}  // namespace flexarm::io
