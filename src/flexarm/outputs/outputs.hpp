#pragma once
// What a run can report, declared once. Every output has a name (with its index placeholders,
// `{link}`, `{joint}`, `{mode}`, `{segment}`, `{station}`), a unit, a one-line meaning and the
// places it appears: timeseries.csv, summary.json, results.csv (docs/interface.md, "Outputs",
// is generated from these declarations; `flexarm outputs` prints them).
//
// This file declares the outputs of one output time, the rows of timeseries.csv, together with
// their computations: the run's recorder writes its rows through them, and a digital
// controller's sensors read the same quantities (control/digital_controller.hpp). The figures of
// a whole run (summary.json, results.csv) are declared beside the Summary they read
// (pipeline/figures.hpp).

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "flexarm/dynamics/workspace.hpp"
#include "flexarm/model/model.hpp"

namespace flexarm {

/// Where an output appears (flags).
enum OutputPlace : unsigned {
  kInTimeseries = 1U,  // a column of timeseries.csv
  kInSummary = 2U,     // a top-level key of summary.json
  kInSweep = 4U,       // a column of a sweep's results.csv (and a study table's figure)
};

/// What an output's name is indexed over (its placeholder).
enum class OutputIndex {
  kNone,
  kJoint,      // {joint}, 1 .. N
  kLink,       // {link}, 1 .. N
  kLinkMode,   // {link} and {mode}: one per assumed mode of each link
  kSegment,    // {segment}, 1 .. the trajectory's segments
  kStation,    // {link} and {station}: one per station listed for each link
  kParameter,  // a sweep's swept keys, each column named by its key path
};

/// One output as `flexarm outputs` lists it.
struct OutputDescription {
  std::string_view name;
  std::string_view unit;  // SI; "1" for a ratio, "" for text and flags
  std::string_view description;
  unsigned places = 0;
};

/// The quantities of one output time that the row outputs are computed from, each computed on
/// first use and kept until the next set(): the state, the torques in effect, what the command
/// asks, and what the dynamics derive from them. Allocates nothing after construction.
class RowContext {
 public:
  explicit RowContext(const Model& model);

  /// A new output time. The references must stay valid until the next set().
  void set(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
           const Eigen::VectorXd& torques);
  /// With a command: the hub angles it gives at this time (theta_ref) and the desired tip.
  void setCommand(const Eigen::VectorXd& commanded_angles, const Eigen::Vector2d& desired_tip);

  [[nodiscard]] const Model& model() const { return model_; }
  [[nodiscard]] double time() const { return t_; }
  [[nodiscard]] const Eigen::VectorXd& q() const { return *q_; }
  [[nodiscard]] const Eigen::VectorXd& v() const { return *v_; }
  [[nodiscard]] const Eigen::VectorXd& torques() const { return *torques_; }
  [[nodiscard]] const Eigen::VectorXd& commandedAngles() const { return *commanded_; }
  [[nodiscard]] const Eigen::Vector2d& desiredTip() const { return *desired_; }

  /// The last link's tip, deflection included (world frame).
  const Eigen::Vector2d& tip();
  /// u_i(L_i) per link.
  const Eigen::VectorXd& tipDeflections();
  /// EI_i w_i''(0) per link.
  const Eigen::VectorXd& rootMoments();
  /// q'' under the torques in effect (forward dynamics).
  const Eigen::VectorXd& accelerations();
  /// The tip's acceleration in the world frame.
  const Eigen::Vector2d& tipAcceleration();

 private:
  const Model& model_;
  Workspace workspace_;
  double t_ = 0.0;
  const Eigen::VectorXd* q_ = nullptr;
  const Eigen::VectorXd* v_ = nullptr;
  const Eigen::VectorXd* torques_ = nullptr;
  const Eigen::VectorXd* commanded_ = nullptr;
  const Eigen::Vector2d* desired_ = nullptr;
  Eigen::Vector2d tip_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d tip_acceleration_ = Eigen::Vector2d::Zero();
  Eigen::VectorXd deflections_, moments_, applied_, accelerations_;
  bool has_tip_ = false, has_deflections_ = false, has_moments_ = false, has_accelerations_ = false,
       has_tip_acceleration_ = false;
};

/// One declared row output: its description, what it is indexed over, whether a model (and a
/// run with or without a command) has it for a link, and its value.
struct RowOutput {
  OutputDescription text;
  OutputIndex index = OutputIndex::kNone;
  /// Whether the output exists for `link` (ignored for kNone) of a run with or without a command.
  bool (*exists)(const Model& model, int link, bool with_command) = nullptr;
  /// The value at the context's time for `link` and `item` (the joint/link index, the mode
  /// 1 .. m, or the station 0 .. s-1, by `index`).
  double (*value)(RowContext& context, int link, int item) = nullptr;
};

/// Every row output, in timeseries.csv's column order.
[[nodiscard]] std::span<const RowOutput> rowOutputs();

/// One column: a declared output at one index.
struct OutputColumn {
  const RowOutput* output = nullptr;
  int link = -1;
  int item = -1;
  std::string name;  // the placeholders filled in ("root_moment_2", "d_1_2")
};

/// The columns a model's rows have (timeseries.csv's header), or a chosen few of them.
class RowLayout {
 public:
  /// Every column of timeseries.csv for the model, with or without a command.
  RowLayout(const Model& model, bool with_command);
  /// The columns named (a digital controller's measurements): InputError "KEY: ..." for a name
  /// that is no output of this model without a command.
  RowLayout(const Model& model, const std::vector<std::string>& names, const std::string& key);

  [[nodiscard]] const std::vector<OutputColumn>& columns() const { return columns_; }
  [[nodiscard]] std::vector<std::string> header() const;
  [[nodiscard]] Eigen::Index size() const { return static_cast<Eigen::Index>(columns_.size()); }
  /// The position of a column by name, or -1.
  [[nodiscard]] Eigen::Index find(std::string_view name) const;
  /// The row's values at the context's time into `row` (size() of them).
  void evaluate(RowContext& context, double* row) const;

 private:
  std::vector<OutputColumn> columns_;
};

}  // namespace flexarm
