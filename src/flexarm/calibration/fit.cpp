#include "flexarm/calibration/fit.hpp"
#include "flexarm/calibration/sensitivity_runs.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <set>
#include <sstream>

#include "flexarm/common/error.hpp"
#include "flexarm/common/format.hpp"
#include "flexarm/common/read_file.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/modal/modal.hpp"
#include "flexarm/pipeline/derive.hpp"
#include "flexarm/pipeline/json_number.hpp"
#include "flexarm/pipeline/plan.hpp"
#include "flexarm/pipeline/run.hpp"
#include "flexarm/trajectory/kinematics.hpp"

namespace flexarm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- CSV ----------------------------------------------------------------------------------------

std::string trimmed(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) {
    return "";
  }
  const std::size_t last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    out.push_back(trimmed(cell));
  }
  if (!line.empty() && line.back() == ',') {
    out.emplace_back();
  }
  return out;
}

// A CSV of a header and rows of cells, comments and blank lines dropped; each row with its line.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;
};

Table readTable(const std::string& text, const std::string& source) {
  Table table;
  std::stringstream stream(text);
  std::string line;
  int number = 0;
  while (std::getline(stream, line)) {
    ++number;
    const std::string content = trimmed(line);
    if (content.empty() || content.front() == '#') {
      continue;
    }
    std::vector<std::string> row = cells(content);
    if (table.header.empty()) {
      table.header = row;
      std::set<std::string> seen;
      for (const std::string& name : table.header) {
        if (name.empty()) {
          throw InputError(source + ": line " + std::to_string(number) +
                           ": expected a header of column names, got an empty name");
        }
        if (!seen.insert(name).second) {
          throw InputError(source + ": " + name + ": a column named twice in the header");
        }
      }
      continue;
    }
    if (row.size() != table.header.size()) {
      throw InputError(source + ": line " + std::to_string(number) + ": expected " +
                       std::to_string(table.header.size()) + " cells as in the header, got " +
                       std::to_string(row.size()));
    }
    table.rows.push_back(std::move(row));
    table.lines.push_back(number);
  }
  if (table.header.empty()) {
    throw InputError(source + ": expected a header line of column names, got an empty file");
  }
  return table;
}

// A finite number, or an error naming the line and column.
double numberCell(const std::string& cell, const std::string& source, int line,
                  const std::string& column) {
  const auto fail = [&](const std::string& what) -> double {
    throw InputError(source + ": line " + std::to_string(line) + ": " + column + ": expected " +
                     what + ", got " +
                     (cell.empty() ? std::string("an empty cell") : "'" + cell + "'"));
  };
  const std::optional<double> value = parseNumber(cell);
  if (!value) {
    return fail("a number");
  }
  if (!std::isfinite(*value)) {
    return fail("a finite number");
  }
  return *value;
}

}  // namespace

MeasuredSeries parseMeasuredSeries(const std::string& text, const std::string& source) {
  const Table table = readTable(text, source);
  MeasuredSeries series;
  series.source = source;
  const auto time = std::find(table.header.begin(), table.header.end(), "t");
  if (time == table.header.end()) {
    throw InputError(source + ": t: expected a column of times t (s), got the columns " + [&] {
      std::string list;
      for (const std::string& name : table.header) {
        list += (list.empty() ? "" : ", ") + name;
      }
      return list;
    }());
  }
  if (table.rows.empty()) {
    throw InputError(source + ": expected rows of measurements after the header, got none");
  }
  const auto time_column = static_cast<std::size_t>(time - table.header.begin());
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    if (c != time_column) {
      series.columns.push_back(table.header[c]);
    }
  }
  const auto rows = static_cast<Eigen::Index>(table.rows.size());
  series.t.resize(rows);
  series.values.resize(rows, static_cast<Eigen::Index>(series.columns.size()));
  for (Eigen::Index r = 0; r < rows; ++r) {
    const auto& row = table.rows[static_cast<std::size_t>(r)];
    const int line = table.lines[static_cast<std::size_t>(r)];
    series.t(r) = numberCell(row[time_column], source, line, "t");
    if (r > 0 && !(series.t(r) > series.t(r - 1))) {
      throw InputError(source + ": line " + std::to_string(line) +
                       ": t: expected times that increase strictly, got " +
                       formatShortest(series.t(r)) + " after " + formatShortest(series.t(r - 1)));
    }
    if (series.t(r) < 0.0) {
      throw InputError(source + ": line " + std::to_string(line) +
                       ": t: expected a time from 0 s on, got " + formatShortest(series.t(r)));
    }
    Eigen::Index c_out = 0;
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c != time_column) {
        series.values(r, c_out++) = numberCell(row[c], source, line, table.header[c]);
      }
    }
  }
  return series;
}

MeasuredSeries readMeasuredSeries(const std::string& path) {
  return parseMeasuredSeries(
      readFileCapped(path, "measured data", "measured-data file", kMaxDataFileBytes), path);
}

std::vector<MeasuredFrequency> parseMeasuredFrequencies(const std::string& text,
                                                        const std::string& source,
                                                        const Scenario& scenario) {
  const Table table = readTable(text, source);
  const auto column = [&](const std::string& name) -> int {
    const auto found = std::find(table.header.begin(), table.header.end(), name);
    return found == table.header.end() ? -1 : static_cast<int>(found - table.header.begin());
  };
  const std::size_t links = scenario.arm.links.size();
  std::set<std::string> known = {"joints",   "payload", "mode",  "frequency_hz",
                                 "sigma_hz", "tip_x",   "tip_y", "label"};
  for (std::size_t i = 1; i <= links; ++i) {
    known.insert("theta_" + std::to_string(i));
    known.insert("theta_deg_" + std::to_string(i));
  }
  for (const std::string& name : table.header) {
    if (known.count(name) == 0) {
      throw InputError(
          source + ": " + name +
          ": expected the columns joints, payload, mode, frequency_hz, sigma_hz, label and "
          "the configuration as theta_1.." +
          std::to_string(links) + " (rad), theta_deg_1.. or tip_x, tip_y");
    }
  }
  for (const char* required : {"frequency_hz", "mode"}) {
    if (column(required) < 0) {
      throw InputError(source + ": " + required + ": expected a column " + required);
    }
  }
  const bool radians = column("theta_1") >= 0;
  const bool degrees = column("theta_deg_1") >= 0;
  const bool tip = column("tip_x") >= 0 || column("tip_y") >= 0;
  if (static_cast<int>(radians) + static_cast<int>(degrees) + static_cast<int>(tip) != 1) {
    throw InputError(source +
                     ": expected the configuration as exactly one of theta_1.. (rad), "
                     "theta_deg_1.. (degrees) or tip_x, tip_y (m)");
  }
  if (table.rows.empty()) {
    throw InputError(source + ": expected rows of measured frequencies after the header, got none");
  }
  const trajectory::RigidArm arm([&] {
    std::vector<double> lengths;
    for (const LinkParameters& link : scenario.arm.links) {
      lengths.push_back(link.length);
    }
    return lengths;
  }());
  const trajectory::Elbow elbow =
      scenario.trajectory ? scenario.trajectory->elbow : trajectory::Elbow::kUp;
  std::vector<MeasuredFrequency> measured;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const int line = table.lines[r];
    const auto cell = [&](const std::string& name) {
      return row[static_cast<std::size_t>(column(name))];
    };
    MeasuredFrequency frequency;
    frequency.line = line;
    if (column("label") >= 0) {
      frequency.label = cell("label");
    }
    if (column("joints") >= 0) {
      const std::string joints = cell("joints");
      if (joints != "held" && joints != "closed_loop") {
        throw InputError(source + ": line " + std::to_string(line) +
                         ": joints: expected held or closed_loop, got '" + joints + "'");
      }
      frequency.closed_loop = joints == "closed_loop";
    }
    if (frequency.closed_loop && !scenario.control) {
      throw InputError(source + ": line " + std::to_string(line) +
                       ": joints: closed_loop needs the scenario's control block (or give held)");
    }
    frequency.theta = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(links));
    if (tip) {
      if (column("tip_x") < 0 || column("tip_y") < 0) {
        throw InputError(source + ": expected both tip_x and tip_y");
      }
      const Eigen::Vector2d point(numberCell(cell("tip_x"), source, line, "tip_x"),
                                  numberCell(cell("tip_y"), source, line, "tip_y"));
      if (!arm.initialConfiguration(point, elbow, frequency.theta)) {
        throw InputError(source + ": line " + std::to_string(line) +
                         ": tip_x, tip_y: expected a point the arm reaches, got (" +
                         formatShortest(point.x()) + ", " + formatShortest(point.y()) + ")");
      }
    } else {
      for (std::size_t i = 1; i <= links; ++i) {
        const std::string name = (radians ? "theta_" : "theta_deg_") + std::to_string(i);
        if (column(name) < 0) {
          throw InputError(source + ": " + name + ": expected a column for every joint");
        }
        const double angle = numberCell(cell(name), source, line, name);
        frequency.theta(static_cast<Eigen::Index>(i - 1)) =
            radians ? angle : angle * std::numbers::pi / 180.0;
      }
    }
    if (column("payload") >= 0 && !cell("payload").empty()) {
      frequency.payload = numberCell(cell("payload"), source, line, "payload");
      if (*frequency.payload < 0.0) {
        throw InputError(source + ": line " + std::to_string(line) +
                         ": payload: expected a mass >= 0 kg, got " + cell("payload"));
      }
    }
    const double mode = numberCell(cell("mode"), source, line, "mode");
    if (mode < 1.0 || mode != std::floor(mode) || mode > 1000.0) {
      throw InputError(source + ": line " + std::to_string(line) +
                       ": mode: expected 1 (the lowest), 2, ..., got " + cell("mode"));
    }
    frequency.mode = static_cast<int>(mode);
    frequency.frequency_hz = numberCell(cell("frequency_hz"), source, line, "frequency_hz");
    if (!(frequency.frequency_hz > 0.0)) {
      throw InputError(source + ": line " + std::to_string(line) +
                       ": frequency_hz: expected a frequency > 0, got " + cell("frequency_hz"));
    }
    if (column("sigma_hz") >= 0 && !cell("sigma_hz").empty()) {
      frequency.sigma_hz = numberCell(cell("sigma_hz"), source, line, "sigma_hz");
      if (!(*frequency.sigma_hz > 0.0)) {
        throw InputError(source + ": line " + std::to_string(line) +
                         ": sigma_hz: expected a standard deviation > 0, got " + cell("sigma_hz"));
      }
    }
    measured.push_back(frequency);
  }
  return measured;
}

std::vector<MeasuredFrequency> readMeasuredFrequencies(const std::string& path,
                                                       const Scenario& scenario) {
  return parseMeasuredFrequencies(
      readFileCapped(path, "frequencies file", "frequencies file", kMaxDataFileBytes), path,
      scenario);
}

double naturalFrequency(const Scenario& scenario, const MeasuredFrequency& measured) {
  ArmParameters arm = scenario.arm;
  if (measured.payload) {
    arm.payload.mass = *measured.payload;
  }
  const Model model = Model::build(arm);
  Workspace workspace(model);
  const auto index = static_cast<std::size_t>(measured.mode - 1);
  if (!measured.closed_loop) {
    const Eigen::VectorXd held = clampedFrequencies(model, workspace, measured.theta);
    return static_cast<Eigen::Index>(index) < held.size()
               ? held(static_cast<Eigen::Index>(index)) / (2.0 * std::numbers::pi)
               : kNaN;
  }
  const JointFeedback feedback = linearFeedback(model, *scenario.control, measured.theta);
  const ModalAnalysis modes = feedbackModes(model, workspace, measured.theta, feedback);
  return index < modes.modes.size() ? modes.modes[index].frequency_hz : kNaN;
}

namespace {

// Where each measured time falls among the run's rows: the row below and the weight of the next
// (linear interpolation; weight 0 on a row's own time).
struct TimeIndex {
  std::vector<Eigen::Index> row;
  std::vector<double> weight;
};

TimeIndex indexTimes(const Eigen::VectorXd& measured, const Eigen::VectorXd& rows) {
  TimeIndex index;
  Eigen::Index r = 0;
  const double step = rows.size() > 1 ? rows(1) - rows(0) : 1.0;
  for (Eigen::Index k = 0; k < measured.size(); ++k) {
    const double t = measured(k);
    while (r + 1 < rows.size() && rows(r + 1) <= t + 1e-9 * step) {
      ++r;
    }
    double weight = 0.0;
    if (std::abs(t - rows(r)) > 1e-9 * step && r + 1 < rows.size()) {
      weight = (t - rows(r)) / (rows(r + 1) - rows(r));
    }
    index.row.push_back(r);
    index.weight.push_back(weight);
  }
  return index;
}

double interpolate(const Result::Rows& values, Eigen::Index column, const TimeIndex& index,
                   std::size_t k) {
  const Eigen::Index r = index.row[k];
  const double w = index.weight[k];
  return w == 0.0 ? values(r, column) : (1.0 - w) * values(r, column) + w * values(r + 1, column);
}

// One group of residuals sharing a noise level: a measured column, or the frequencies.
struct Group {
  std::string name;
  std::vector<Eigen::Index> entries;  // positions in the residual vector
  double sigma = 1.0;
  bool estimated = true;
  double floor = 0.0;  // the least an estimated sigma may fall to (set at the first estimate)
};

// The problem: residuals (model - measured), unweighted, and their Jacobian in the parameters'
// own units, at a vector of parameter values.
class Problem {
 public:
  Problem(const ScenarioText& text, std::vector<ScenarioOverride> overrides,
          const MeasuredSeries* series, const std::vector<MeasuredFrequency>* frequencies,
          std::vector<DifferentiableKey> keys, const RunPlan* experiment)
      : text_(text),
        overrides_(std::move(overrides)),
        series_(series),
        frequencies_(frequencies),
        keys_(std::move(keys)),
        experiment_(experiment) {}

  [[nodiscard]] std::vector<ScenarioOverride> overridesAt(const Eigen::VectorXd& x) const {
    std::vector<ScenarioOverride> all = overrides_;
    for (std::size_t k = 0; k < keys_.size(); ++k) {
      all.push_back({keys_[k].key, formatShortest(x(static_cast<Eigen::Index>(k)))});
    }
    return all;
  }

  // The layout of the residuals, from a first run at x (checks the columns and times).
  void prepare(const Eigen::VectorXd& x, std::vector<Group>& groups) {
    Eigen::Index next = 0;
    if (series_ != nullptr) {
      const Result run = runScenario(text_.load(overridesAt(x)));
      const Eigen::VectorXd times = run.columnValues("t");
      if (series_->t(series_->t.size() - 1) > times(times.size() - 1) + 1e-9) {
        throw InputError(series_->source + ": t: the data reach " +
                         formatShortest(series_->t(series_->t.size() - 1)) +
                         " s, past the end of the scenario's run at " +
                         formatShortest(times(times.size() - 1)) +
                         " s (give a longer simulation.duration)");
      }
      if (!run.summary.complete) {
        throw InputError(text_.source() + ": the run at the initial values does not complete (" +
                         run.summary.message + "): no fit starts from there");
      }
      times_ = indexTimes(series_->t, times);
      duration_ = times(times.size() - 1);
      output_step_ = times.size() > 1 ? times(1) - times(0) : duration_;
      for (const std::string& name : series_->columns) {
        const Eigen::Index c = run.column(name);
        if (c < 0 || name == "t") {
          std::string list;
          for (const std::string& header : run.header) {
            list += (list.empty() ? "" : ", ") + header;
          }
          throw InputError(series_->source + ": " + name +
                           ": expected a column of the run's timeseries.csv (" + list + ")");
        }
        if (!run.values.col(c).allFinite()) {
          throw InputError(series_->source + ": " + name +
                           ": the run does not measure it (a strain needs the link's thickness)");
        }
        columns_.push_back(c);
        Group group;
        group.name = name;
        for (Eigen::Index k = 0; k < series_->t.size(); ++k) {
          group.entries.push_back(next++);
        }
        groups.push_back(group);
      }
    }
    if (frequencies_ != nullptr && !frequencies_->empty()) {
      Group estimated{"frequency_hz", {}, 1.0, true};
      for (const MeasuredFrequency& frequency : *frequencies_) {
        if (frequency.sigma_hz) {
          Group given{"frequency_hz, line " + std::to_string(frequency.line),
                      {next++},
                      *frequency.sigma_hz,
                      false};
          groups.push_back(given);
        } else {
          estimated.entries.push_back(next++);
        }
      }
      if (!estimated.entries.empty()) {
        groups.push_back(estimated);
      }
    }
    size_ = next;
  }

  [[nodiscard]] Eigen::Index size() const { return size_; }

  // Residuals and Jacobian at x; false when the model cannot be evaluated there (a run that does
  // not complete, a mode that is gone), with the reason.
  bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& residual, Eigen::MatrixXd& jacobian,
                std::string& why, std::optional<Result>* run_out = nullptr) {
    const auto p = static_cast<Eigen::Index>(keys_.size());
    residual.resize(size_);
    jacobian.resize(size_, p);
    Eigen::Index next = 0;
    const std::vector<ScenarioOverride> at = overridesAt(x);
    if (series_ != nullptr) {
      std::vector<std::string> names;
      for (const DifferentiableKey& key : keys_) {
        names.push_back(key.key);
      }
      std::vector<ScenarioOverride> run_at = at;
      if (horizon_ < duration_) {
        // A stage of the horizon continuation: simulate only as far as its data (and two rows).
        run_at.push_back({"simulation.duration", formatShortest(horizon_ + 2.0 * output_step_)});
      }
      Result run = runWithSensitivities(text_, run_at, names, experiment_);
      ++runs_;
      if (!run.summary.complete) {
        why = run.summary.message;
        return false;
      }
      for (std::size_t c = 0; c < columns_.size(); ++c) {
        for (std::size_t k = 0; k < times_.row.size(); ++k) {
          if (series_->t(static_cast<Eigen::Index>(k)) > horizon_) {
            residual(next) = 0.0;
            jacobian.row(next).setZero();
            ++next;
            continue;
          }
          residual(next) =
              interpolate(run.values, columns_[c], times_, k) -
              series_->values(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c));
          for (Eigen::Index j = 0; j < p; ++j) {
            jacobian(next, j) =
                interpolate(run.sensitivities[static_cast<std::size_t>(j)], columns_[c], times_, k);
          }
          ++next;
        }
      }
      if (run_out != nullptr) {
        *run_out = std::move(run);
      }
    }
    if (frequencies_ != nullptr && !frequencies_->empty()) {
      const Scenario scenario = text_.load(at);
      std::vector<Scenario> moved[2];
      std::vector<std::array<double, 2>> offsets;
      std::vector<double> steps;
      for (Eigen::Index j = 0; j < p; ++j) {
        const DifferentiableKey& key = keys_[static_cast<std::size_t>(j)];
        const DifferenceStep difference = differenceStep(key, x(j));
        const double h = difference.step;
        const std::array<double, 2> c = difference.offsets;
        offsets.push_back(c);
        steps.push_back(h);
        for (std::size_t s = 0; s < 2; ++s) {
          std::vector<ScenarioOverride> shifted = at;
          shifted.push_back({key.key, formatShortest(x(j) + c[s] * h)});
          moved[s].push_back(text_.load(shifted));
        }
      }
      for (const MeasuredFrequency& measured : *frequencies_) {
        const double value = naturalFrequency(scenario, measured);
        ++runs_;
        if (!std::isfinite(value)) {
          why = "the model has no mode " + std::to_string(measured.mode) + " for line " +
                std::to_string(measured.line);
          return false;
        }
        residual(next) = value - measured.frequency_hz;
        for (Eigen::Index j = 0; j < p; ++j) {
          const auto js = static_cast<std::size_t>(j);
          const std::array<double, 2> w = differenceWeights(offsets[js], steps[js]);
          const double a = naturalFrequency(moved[0][js], measured);
          const double b = naturalFrequency(moved[1][js], measured);
          jacobian(next, j) = w[0] * (a - value) + w[1] * (b - value);
        }
        ++next;
      }
    }
    return residual.allFinite() && jacobian.allFinite();
  }

  [[nodiscard]] int runs() const { return runs_; }

  /// Counts only the time series' measurements up to `horizon` (s; infinity: all of them).
  void setHorizon(double horizon) { horizon_ = horizon; }
  /// 1 for each residual the current horizon counts, 0 for the others.
  [[nodiscard]] Eigen::VectorXd mask() const {
    Eigen::VectorXd out = Eigen::VectorXd::Ones(size_);
    if (series_ == nullptr) {
      return out;
    }
    Eigen::Index next = 0;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      for (Eigen::Index k = 0; k < series_->t.size(); ++k) {
        out(next++) = series_->t(k) > horizon_ ? 0.0 : 1.0;
      }
    }
    return out;
  }
  /// The measured times (empty without a time series).
  [[nodiscard]] Eigen::VectorXd times() const {
    return series_ != nullptr ? series_->t : Eigen::VectorXd();
  }

 private:
  const ScenarioText& text_;
  std::vector<ScenarioOverride> overrides_;
  const MeasuredSeries* series_;
  const std::vector<MeasuredFrequency>* frequencies_;
  std::vector<DifferentiableKey> keys_;
  // The experiment as the user's scenario describes it: the command and law the measured arm
  // received (needed with a time series).
  const RunPlan* experiment_;
  TimeIndex times_;
  std::vector<Eigen::Index> columns_;
  Eigen::Index size_ = 0;
  int runs_ = 0;
  double horizon_ = std::numeric_limits<double>::infinity();
  double duration_ = 0.0;     // of the scenario's run
  double output_step_ = 0.0;  // s between its rows
};

Eigen::VectorXd weights(const std::vector<Group>& groups, const Eigen::VectorXd& mask) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(mask.size());
  for (const Group& group : groups) {
    for (Eigen::Index e : group.entries) {
      w(e) = mask(e) / group.sigma;
    }
  }
  return w;
}

// The root mean square of a group's residuals that the mask counts, and how many it counts.
std::pair<double, double> groupSpread(const Group& group, const Eigen::VectorXd& residual,
                                      const Eigen::VectorXd& mask) {
  double sum = 0.0;
  double count = 0.0;
  for (Eigen::Index e : group.entries) {
    sum += mask(e) * residual(e) * residual(e);
    count += mask(e);
  }
  return {count > 0.0 ? std::sqrt(sum / count) : 0.0, count};
}

// The lowest oscillatory frequency of the arm at its start (Hz): the closed loop's under its law,
// else the held arm's; 0 for an arm without one.
double lowestFrequency(const RunPlan& plan) {
  if (plan.start().analysed() && !plan.start().modes.modes.empty()) {
    return plan.start().modes.modes.front().frequency_hz;
  }
  const Model& model = plan.model();
  Workspace workspace(model);
  Eigen::VectorXd hub_angles(model.linkCount());
  for (int i = 0; i < model.linkCount(); ++i) {
    hub_angles(i) = plan.q0()(model.jointIndices()[static_cast<std::size_t>(i)]);
  }
  const Eigen::VectorXd held = clampedFrequencies(model, workspace, hub_angles);
  return held.size() > 0 ? held(0) / (2.0 * std::numbers::pi) : 0.0;
}

// Keeps a trial point inside the physical range: a parameter that would cross its bound stops a
// tenth of the way short of it (and is then held there if the fit keeps pushing it).
Eigen::VectorXd project(const Eigen::VectorXd& x, const Eigen::VectorXd& trial,
                        const std::vector<DifferentiableKey>& keys) {
  Eigen::VectorXd out = trial;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const auto j = static_cast<Eigen::Index>(k);
    const DifferentiableKey& key = keys[k];
    if (out(j) < key.lower || (key.lower_open && out(j) <= key.lower)) {
      out(j) = key.lower_open ? key.lower + 0.1 * (x(j) - key.lower) : key.lower;
    }
    if (out(j) >= key.upper) {
      out(j) = key.upper - 0.1 * (key.upper - x(j));
    }
  }
  return out;
}

}  // namespace

FitReport fitScenario(const ScenarioText& text, const std::vector<ScenarioOverride>& overrides,
                      const MeasuredSeries* series,
                      const std::vector<MeasuredFrequency>* frequencies,
                      const FitOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  if (series == nullptr && (frequencies == nullptr || frequencies->empty())) {
    throw InputError(text.source() +
                     ": fit: expected measured data (--data) or frequencies "
                     "(--frequencies), got neither");
  }
  if (options.parameters.empty()) {
    throw InputError(text.source() + ": fit: expected parameters to fit (--parameters KEY,KEY)");
  }
  const Scenario nominal = text.load(overrides);
  std::vector<DifferentiableKey> keys;
  for (std::size_t k = 0; k < options.parameters.size(); ++k) {
    const std::string& key = options.parameters[k];
    if (std::find(options.parameters.begin(),
                  options.parameters.begin() + static_cast<std::ptrdiff_t>(k),
                  key) != options.parameters.begin() + static_cast<std::ptrdiff_t>(k)) {
      throw InputError(text.source() + ": fit: " + key + ": a parameter given twice");
    }
    keys.push_back(differentiableKey(text, overrides, nominal, key));
  }
  const auto p = static_cast<Eigen::Index>(keys.size());
  Eigen::VectorXd x(p), scale(p);
  for (Eigen::Index j = 0; j < p; ++j) {
    x(j) = keys[static_cast<std::size_t>(j)].value;
    scale(j) = keys[static_cast<std::size_t>(j)].typical;
  }
  const Eigen::VectorXd initial = x;
  FitReport report;

  // A time series is fitted at an integration tolerance of at most kFitMaxRtol: a looser one (the
  // paper's studies run at 3e-5) leaves an integration error in the model comparable to a lab's
  // noise, and biases what the fit finds (the damping first).
  std::vector<ScenarioOverride> fit_overrides = overrides;
  report.rtol = nominal.simulation.rtol;
  if (series != nullptr && nominal.simulation.rtol > kFitMaxRtol) {
    report.rtol = kFitMaxRtol;
    fit_overrides.push_back({"simulation.rtol", formatShortest(kFitMaxRtol)});
    fit_overrides.push_back(
        {"simulation.atol",
         formatShortest(nominal.simulation.atol * kFitMaxRtol / nominal.simulation.rtol)});
  }
  // The experiment's plan, once: its command and law are what every trial arm of a time series
  // receives, its start's modes set the first horizon and the frequencies reported.
  std::optional<RunPlan> experiment;
  if (series != nullptr || (nominal.control && nominal.control->law != ControlLaw::kPrescribed)) {
    experiment.emplace(text.load(fit_overrides));
  }
  Problem problem(text, fit_overrides, series, frequencies, keys,
                  series != nullptr ? &*experiment : nullptr);
  std::vector<Group> groups;
  problem.prepare(x, groups);
  if (problem.size() < p) {
    throw InputError(text.source() + ": fit: " + std::to_string(problem.size()) +
                     " measurements for " + std::to_string(p) +
                     " parameters: expected at least as many measurements as parameters");
  }
  for (const auto& [column, sigma] : options.sigma) {
    const auto found = std::find_if(groups.begin(), groups.end(),
                                    [&](const Group& group) { return group.name == column; });
    if (found == groups.end()) {
      throw InputError(text.source() + ": fit: --sigma " + column +
                       ": expected a measured column (or frequency_hz)");
    }
    if (!(sigma > 0.0)) {
      throw InputError(text.source() + ": fit: --sigma " + column +
                       ": expected a standard deviation > 0, got " + formatShortest(sigma));
    }
    found->sigma = sigma;
    found->estimated = false;
  }

  Eigen::VectorXd residual;
  Eigen::MatrixXd jacobian;
  std::string why;
  if (!problem.evaluate(x, residual, jacobian, why)) {
    throw InputError(text.source() +
                     ": fit: the model cannot be evaluated at the initial values: " + why);
  }
  // Levenberg–Marquardt in the scaled parameters z = x / scale (Nielsen's damping update) over a
  // growing horizon of the time series: an oscillation's residual is far from quadratic in a
  // frequency once its phase has drifted by a fraction of a cycle, so the fit starts on the first
  // period or so of the arm's lowest mode and doubles the span of data it counts until it counts
  // all (docs/calibration.md, "Method"). At each span, in rounds, the estimated noise levels are
  // re-estimated from the residuals (with the degrees of freedom the parameters take) until they
  // settle.
  std::vector<double> horizons;
  const Eigen::VectorXd times = problem.times();
  if (times.size() > 0) {
    const double span = times(times.size() - 1);
    const double lowest = lowestFrequency(*experiment);
    // Enough data for the parameters from the first span on.
    const double least = times(std::min<Eigen::Index>(times.size() - 1, 4 * p));
    double horizon = lowest > 0.0 ? std::max(1.0 / lowest, least) : span;
    while (horizon < span) {
      horizons.push_back(horizon);
      horizon *= 2.0;
    }
  }
  horizons.push_back(std::numeric_limits<double>::infinity());

  double lambda = 1e-3;
  double nu = 2.0;
  bool converged = false;
  std::vector<bool> held(static_cast<std::size_t>(p), false);
  int iterations = 0;
  Eigen::VectorXd mask;
  for (double horizon : horizons) {
    problem.setHorizon(horizon);
    mask = problem.mask();
    if (horizon != horizons.front() && !problem.evaluate(x, residual, jacobian, why)) {
      break;
    }
    // The first weights of the estimated groups at each span: their residuals' spread (so that
    // columns of different units count alike until the fit's residuals say how noisy each is).
    for (Group& group : groups) {
      if (group.estimated) {
        group.sigma = std::max(groupSpread(group, residual, mask).first, 1e-300);
        // Data that the model meets exactly (a fit to the model's own output) must not drive the
        // estimated noise to zero and the weights past overflow: it stops 1e-12 below the first.
        if (group.floor == 0.0) {
          group.floor = 1e-12 * group.sigma;
        }
      }
    }
    for (int round = 0; round < 6 && iterations < options.max_iterations; ++round) {
      const Eigen::VectorXd w = weights(groups, mask);
      double cost = 0.5 * (w.asDiagonal() * residual).squaredNorm();
      converged = false;
      lambda = std::min(lambda, 1e-2);
      while (iterations < options.max_iterations) {
        ++iterations;
        const Eigen::MatrixXd scaled = w.asDiagonal() * jacobian * scale.asDiagonal();
        const Eigen::VectorXd r = w.asDiagonal() * residual;
        Eigen::MatrixXd normal = scaled.transpose() * scaled;
        Eigen::VectorXd gradient = scaled.transpose() * r;
        // A parameter at its bound with the gradient pushing it out is held there.
        for (Eigen::Index j = 0; j < p; ++j) {
          const DifferentiableKey& key = keys[static_cast<std::size_t>(j)];
          const bool at_lower = x(j) <= key.lower + 1e-9 * scale(j) && gradient(j) > 0.0;
          held[static_cast<std::size_t>(j)] = at_lower;
          if (at_lower) {
            normal.row(j).setZero();
            normal.col(j).setZero();
            normal(j, j) = 1.0;
            gradient(j) = 0.0;
          }
        }
        Eigen::MatrixXd damped = normal;
        for (Eigen::Index j = 0; j < p; ++j) {
          damped(j, j) += lambda * std::max(normal(j, j), 1e-12 * normal.diagonal().maxCoeff());
        }
        const Eigen::VectorXd dz = damped.ldlt().solve(-gradient);
        const Eigen::VectorXd trial = project(x, x + scale.cwiseProduct(dz), keys);
        const Eigen::VectorXd actual_dz = (trial - x).cwiseQuotient(scale);
        Eigen::VectorXd trial_residual;
        Eigen::MatrixXd trial_jacobian;
        std::string trial_why;
        const bool ok = problem.evaluate(trial, trial_residual, trial_jacobian, trial_why);
        const double trial_cost = ok ? 0.5 * (w.asDiagonal() * trial_residual).squaredNorm() : kNaN;
        const double predicted =
            -(gradient.dot(actual_dz) + 0.5 * actual_dz.dot(normal * actual_dz));
        const double gain = ok ? (cost - trial_cost) / std::max(predicted, 1e-300) : -1.0;
        if (ok && trial_cost <= cost) {
          x = trial;
          residual = trial_residual;
          jacobian = trial_jacobian;
          const double old_cost = cost;
          cost = trial_cost;
          lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * gain - 1.0, 3));
          nu = 2.0;
          if (actual_dz.lpNorm<Eigen::Infinity>() < options.step_tolerance ||
              old_cost - cost <= 1e-10 * old_cost) {
            converged = true;
            break;
          }
        } else {
          why = ok ? "" : trial_why;
          lambda *= nu;
          nu *= 2.0;
          if (lambda > 1e10) {
            // No step lowers the cost: at a minimum to the model's own precision.
            converged = true;
            break;
          }
        }
      }
      // Re-estimate the noise of the groups without a given sigma.
      const double counted = mask.sum();
      const double share = static_cast<double>(p) / std::max(counted, 1.0);
      bool settled = true;
      for (Group& group : groups) {
        if (!group.estimated) {
          continue;
        }
        const auto [rms, n] = groupSpread(group, residual, mask);
        const double sigma = rms * std::sqrt(n / std::max(n * (1.0 - share), 1.0));
        const double updated = std::max(sigma, group.floor);
        settled = settled && std::abs(updated - group.sigma) <= 0.02 * group.sigma;
        group.sigma = updated;
      }
      if (settled && converged) {
        break;
      }
    }
  }

  // The covariance of the free parameters from the information matrix at the optimum.
  const Eigen::VectorXd w = weights(groups, mask);
  const Eigen::MatrixXd scaled = w.asDiagonal() * jacobian * scale.asDiagonal();
  std::vector<Eigen::Index> free;
  for (Eigen::Index j = 0; j < p; ++j) {
    const DifferentiableKey& key = keys[static_cast<std::size_t>(j)];
    if (!(held[static_cast<std::size_t>(j)] || x(j) <= key.lower)) {
      free.push_back(j);
    }
  }
  const auto f = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd information(f, f);
  for (Eigen::Index a = 0; a < f; ++a) {
    for (Eigen::Index b = 0; b < f; ++b) {
      information(a, b) = scaled.col(free[static_cast<std::size_t>(a)])
                              .dot(scaled.col(free[static_cast<std::size_t>(b)]));
    }
  }
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Constant(p, p, kNaN);
  bool singular = false;
  // The directions (scaled units, over the free parameters) without information.
  std::vector<Eigen::VectorXd> null_directions;
  if (f > 0) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(information);
    const Eigen::VectorXd& values = eigen.eigenvalues();
    singular = !(values(0) > 1e-12 * values(f - 1)) || !(values(f - 1) > 0.0);
    Eigen::VectorXd inverse = values;
    for (Eigen::Index k = 0; k < f; ++k) {
      const bool informed = values(k) > 1e-12 * values(f - 1);
      inverse(k) = informed ? 1.0 / values(k) : kNaN;
      if (!informed) {
        null_directions.emplace_back(eigen.eigenvectors().col(k));
      }
    }
    const Eigen::MatrixXd free_covariance =
        singular ? Eigen::MatrixXd::Constant(f, f, kNaN)
                 : Eigen::MatrixXd(eigen.eigenvectors() * inverse.asDiagonal() *
                                   eigen.eigenvectors().transpose());
    for (Eigen::Index a = 0; a < f; ++a) {
      for (Eigen::Index b = 0; b < f; ++b) {
        const Eigen::Index i = free[static_cast<std::size_t>(a)];
        const Eigen::Index j = free[static_cast<std::size_t>(b)];
        covariance(i, j) = free_covariance(a, b) * scale(i) * scale(j);
      }
    }
  }
  report.correlation = Eigen::MatrixXd::Constant(p, p, kNaN);
  for (Eigen::Index i = 0; i < p; ++i) {
    for (Eigen::Index j = 0; j < p; ++j) {
      report.correlation(i, j) = covariance(i, j) / std::sqrt(covariance(i, i) * covariance(j, j));
    }
  }
  for (Eigen::Index j = 0; j < p; ++j) {
    FittedParameter fitted;
    fitted.key = keys[static_cast<std::size_t>(j)].key;
    fitted.initial = initial(j);
    fitted.value = x(j);
    fitted.std = std::sqrt(covariance(j, j));
    fitted.at_bound = std::find(free.begin(), free.end(), j) == free.end();
    report.parameters.push_back(fitted);
  }

  // What the data cannot separate: pairs correlated beyond 0.99, or a singular information
  // matrix; the combination determined is the information's stiff direction in the logarithms of
  // the parameters (a product of powers), its spread that direction's.
  const auto logarithmic = [&](Eigen::Index j) {
    return x(j) > 0.0 ? x(j) / scale(j) : 1.0;  // d/d ln p = p d/dp, in the scaled units
  };
  std::vector<std::vector<Eigen::Index>> sets;
  for (Eigen::Index a = 0; a < p; ++a) {
    for (Eigen::Index b = a + 1; b < p; ++b) {
      if (std::abs(report.correlation(a, b)) > 0.99) {
        sets.push_back({a, b});
      }
    }
  }
  // The information of a set of parameters in the logarithms of their values (scaled units).
  const auto logInformation = [&](const std::vector<Eigen::Index>& set) {
    const auto n = static_cast<Eigen::Index>(set.size());
    Eigen::MatrixXd info(n, n);
    for (Eigen::Index a = 0; a < n; ++a) {
      for (Eigen::Index b = 0; b < n; ++b) {
        const Eigen::Index i = set[static_cast<std::size_t>(a)];
        const Eigen::Index j = set[static_cast<std::size_t>(b)];
        info(a, b) = scaled.col(i).dot(scaled.col(j)) * logarithmic(i) * logarithmic(j);
      }
    }
    return info;
  };
  // A product of powers of the set's keys, the exponents normalised to a largest of 1 (those
  // below 1 % of it left out of the text).
  const auto product = [&](const std::vector<Eigen::Index>& set, Eigen::VectorXd direction,
                           IdentifiedCombination& combination) {
    direction /= direction(static_cast<Eigen::Index>(
        std::max_element(direction.begin(), direction.end(),
                         [](double a, double b) { return std::abs(a) < std::abs(b); }) -
        direction.begin()));
    std::ostringstream text;
    bool first = true;
    for (Eigen::Index a = 0; a < direction.size(); ++a) {
      const std::string& key = keys[static_cast<std::size_t>(set[static_cast<std::size_t>(a)])].key;
      combination.keys.push_back(key);
      combination.exponents.push_back(direction(a));
      if (std::abs(direction(a)) >= 0.01) {
        text << (first ? "" : " * ") << key << "^" << formatSignificant(direction(a), 3);
        first = false;
      }
    }
    return text.str();
  };
  // Each direction without information (the same test that left the covariance undetermined): a
  // combination the data do not determine at all, in the logarithms of the parameters
  // (d ln p = dz scale / p).
  for (const Eigen::VectorXd& direction : null_directions) {
    Eigen::VectorXd in_logarithms = direction;
    for (Eigen::Index a = 0; a < in_logarithms.size(); ++a) {
      in_logarithms(a) /= logarithmic(free[static_cast<std::size_t>(a)]);
    }
    IdentifiedCombination combination;
    combination.relative_std = kNaN;
    combination.correlation = kNaN;
    combination.text = "the data do not determine " + product(free, in_logarithms, combination) +
                       " at all (the information matrix is singular in that direction)";
    report.unidentified.push_back(combination);
  }
  for (const std::vector<Eigen::Index>& set : sets) {
    // A correlated pair: the product of powers the data determine (the information's stiff
    // direction), and how well.
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(logInformation(set));
    const Eigen::Index n = eigen.eigenvalues().size();
    IdentifiedCombination combination;
    const Eigen::VectorXd direction = eigen.eigenvectors().col(n - 1);
    const std::string determined = product(set, direction, combination);
    // The spread of the product: 1 / sqrt(lambda_max) along the unit eigenvector, scaled by the
    // normalisation of the exponents.
    combination.relative_std = 1.0 / (direction.cwiseAbs().maxCoeff() *
                                      std::sqrt(std::max(eigen.eigenvalues()(n - 1), 1e-300)));
    combination.correlation = report.correlation(set[0], set[1]);
    combination.text = combination.keys[0] + " and " + combination.keys[1] +
                       " cannot be told apart (correlation " +
                       formatSignificant(combination.correlation, 4) + "): the data determine " +
                       determined + " (to " +
                       formatSignificant(100.0 * combination.relative_std, 2) + " %)";
    report.unidentified.push_back(combination);
  }

  // The residuals per group, in their units, and the noise used.
  for (const Group& group : groups) {
    double sum = 0.0;
    for (Eigen::Index e : group.entries) {
      sum += residual(e) * residual(e);
    }
    report.residual_rms[group.name] = std::sqrt(sum / static_cast<double>(group.entries.size()));
    report.sigma[group.name] = group.sigma;
    report.sigma_estimated[group.name] = group.estimated;
  }
  if (frequencies != nullptr) {
    // The frequencies' residuals are the last entries, in the file's order.
    Eigen::Index entry = problem.size() - static_cast<Eigen::Index>(frequencies->size());
    for (const MeasuredFrequency& measured : *frequencies) {
      report.frequencies.push_back(
          {measured.line, measured.frequency_hz, measured.frequency_hz + residual(entry++)});
    }
  }
  report.converged = converged;
  report.iterations = iterations;
  report.measurements = problem.size();
  report.cost = 0.5 * (w.asDiagonal() * residual).squaredNorm();
  if (!converged) {
    std::ostringstream message;
    message << "did not converge in " << options.max_iterations << " iterations";
    if (!why.empty()) {
      message << " (the last rejected step: " << why << ")";
    }
    report.message = message.str();
  } else {
    report.message = "converged: no step lowers the weighted residual further";
  }
  const std::vector<ScenarioOverride> fitted_overrides = problem.overridesAt(x);
  std::ostringstream header;
  header << "# Fitted by flexarm fit from " << text.source() << ":\n";
  if (report.rtol < nominal.simulation.rtol) {
    header << "#   simulation.rtol tightened from " << formatShortest(nominal.simulation.rtol)
           << " to " << formatShortest(report.rtol)
           << " (atol alike) for the fit: its integration error stays below the noise it fits\n";
  }
  for (const FittedParameter& fitted : report.parameters) {
    header << "#   " << fitted.key << " = " << formatShortest(fitted.value) << " (std "
           << formatSignificant(fitted.std, 3) << ", initially " << formatShortest(fitted.initial)
           << ")\n";
  }
  report.fitted_yaml = header.str() + text.text(fitted_overrides);

  // The fitted run, and what the calibration means for a shaper.
  const Scenario fitted = text.load(fitted_overrides);
  if (series != nullptr) {
    // The fitted arm under the experiment's command (what the measurements are compared with).
    const bool holds_law = std::none_of(keys.begin(), keys.end(), [](const DifferentiableKey& k) {
      return k.kind != ParameterKind::kArm;
    });
    if (holds_law) {
      const RunPlan plan(fitted, *experiment, HeldInputs::kCommandAndController);
      RunRecorder recorder(plan.description(), RowStorage::kKeep);
      report.fitted_run = recorder.finish(plan.simulate(recorder));
    } else {
      report.fitted_run = runScenario(fitted);
    }
  }
  if (nominal.control && nominal.control->law != ControlLaw::kPrescribed) {
    const RunPlan fitted_plan(fitted);
    report.nominal_first_frequency_hz = firstLinkModeHz(*experiment);
    report.fitted_first_frequency_hz = firstLinkModeHz(fitted_plan);
    if (nominal.shaper.active() && nominal.trajectory) {
      const RunPlan held(fitted, *experiment, HeldInputs::kCommandAndController);
      report.residual_nominal_shaper = residualTipMotion(held);
      report.residual_fitted_shaper = residualTipMotion(fitted_plan);
    }
  }
  report.runs = problem.runs();
  report.compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return report;
}

std::string fitJson(const FitReport& report, const std::string& scenario_source,
                    const std::string& data_source) {
  const auto number = numberOrNull;
  nlohmann::ordered_json out;
  out["scenario"] = scenario_source;
  if (!data_source.empty()) {
    out["data"] = data_source;
  }
  out["converged"] = report.converged;
  out["message"] = report.message;
  out["iterations"] = report.iterations;
  out["runs"] = report.runs;
  out["measurements"] = report.measurements;
  out["rtol"] = report.rtol;
  nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
  for (const FittedParameter& fitted : report.parameters) {
    parameters[fitted.key] = {{"value", fitted.value},
                              {"std", number(fitted.std)},
                              {"initial", fitted.initial},
                              {"at_bound", fitted.at_bound}};
  }
  out["parameters"] = parameters;
  nlohmann::ordered_json correlation = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < report.correlation.rows(); ++i) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (Eigen::Index j = 0; j < report.correlation.cols(); ++j) {
      row.push_back(number(report.correlation(i, j)));
    }
    correlation.push_back(row);
  }
  out["correlation"] = correlation;
  nlohmann::ordered_json rms = nlohmann::ordered_json::object();
  nlohmann::ordered_json sigma = nlohmann::ordered_json::object();
  for (const auto& [name, value] : report.residual_rms) {
    rms[name] = number(value);
    sigma[name] = {{"value", number(report.sigma.at(name))},
                   {"estimated", report.sigma_estimated.at(name)}};
  }
  out["residual_rms"] = rms;
  out["sigma"] = sigma;
  out["cost"] = number(report.cost);
  if (!report.frequencies.empty()) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const FrequencyResidual& row : report.frequencies) {
      rows.push_back({{"line", row.line},
                      {"measured_hz", row.measured_hz},
                      {"model_hz", number(row.model_hz)}});
    }
    out["frequencies"] = rows;
  }
  nlohmann::ordered_json unidentified = nlohmann::ordered_json::array();
  for (const IdentifiedCombination& combination : report.unidentified) {
    nlohmann::ordered_json entry;
    entry["keys"] = combination.keys;
    entry["exponents"] = combination.exponents;
    entry["relative_std"] = number(combination.relative_std);
    entry["correlation"] = number(combination.correlation);
    entry["text"] = combination.text;
    unidentified.push_back(entry);
  }
  out["unidentified"] = unidentified;
  out["first_frequency_hz"] = {{"nominal", number(report.nominal_first_frequency_hz)},
                               {"fitted", number(report.fitted_first_frequency_hz)}};
  out["residual_vibration"] = {{"nominal_shaper", number(report.residual_nominal_shaper)},
                               {"fitted_shaper", number(report.residual_fitted_shaper)}};
  out["compute_seconds"] = report.compute_seconds;
  return out.dump(2) + "\n";
}

}  // namespace flexarm
