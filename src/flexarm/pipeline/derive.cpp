#include "flexarm/pipeline/derive.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/pipeline/input_checks.hpp"

namespace flexarm {
namespace {

// The buffers that keep a run's tip positions for its settling time, pooled per thread: a sweep's
// runs on one thread reuse them rather than allocating and freeing some 50 kB per run (whose
// pages the allocator would give back and fault in again). A recorder takes one for its life, so
// that recorders alive at once (a run nested in another's controller) never share one.
std::vector<std::vector<Eigen::Vector2d>>& historyPool() {
  thread_local std::vector<std::vector<Eigen::Vector2d>> pool;
  return pool;
}

std::vector<Eigen::Vector2d> takeHistory() {
  std::vector<std::vector<Eigen::Vector2d>>& pool = historyPool();
  if (pool.empty()) {
    return {};
  }
  std::vector<Eigen::Vector2d> history = std::move(pool.back());
  pool.pop_back();
  history.clear();
  return history;
}

}  // namespace

RunRecorder::~RunRecorder() {
  if (tips_.capacity() > 0) {
    historyPool().push_back(std::move(tips_));
  }
}

RunRecorder::RunRecorder(const RunDescription& run, RowStorage storage)
    : run_(run),
      keep_rows_(storage == RowStorage::kKeep),
      context_(*run.model),
      layout_(*run.model, run.command != nullptr) {
  const Model& model = *run.model;
  const int links = model.linkCount();
  angles_ = Eigen::VectorXd::Zero(links);
  rates_ = Eigen::VectorXd::Zero(links);
  accelerations_ = Eigen::VectorXd::Zero(links);
  if (run.command != nullptr) {
    // The rigid arm's tip at the commanded angles (what the tip is asked to do, shaping
    // included); for joint moves also the desired tip, at the unshaped angles.
    std::vector<double> lengths;
    for (const LinkModel& link : model.links()) {
      lengths.push_back(link.parameters.length);
    }
    rigid_arm_.emplace(lengths);
    if (run.path != nullptr) {
      metrics_.emplace(*run.path, run.settle_time, links, run.command == run.unshaped);
    } else {
      run.unshaped->evaluate(run.unshaped->restTime(), angles_, rates_, accelerations_);
      metrics_.emplace(run.unshaped->partTimes(), rigid_arm_->tipPosition(angles_), run.settle_time,
                       links);
    }
    context_.setCommand(angles_, desired_);
  }
  result_.source = run.source;
  result_.joint_indices = model.jointIndices();
  result_.coordinate_names = model.coordinateNames();
  result_.header = layout_.header();
  Summary& summary = result_.summary;
  summary.max_abs_tip_deflection = Eigen::VectorXd::Zero(links);
  summary.max_abs_torque = Eigen::VectorXd::Zero(links);
  summary.max_abs_link_rate = Eigen::VectorXd::Zero(links);
  summary.final_theta = Eigen::VectorXd::Zero(links);
  summary.max_abs_root_moment = Eigen::VectorXd::Zero(links);
  summary.max_abs_root_strain = Eigen::VectorXd::Zero(links);
  for (int i = 0; i < links; ++i) {
    if (!(model.link(i).parameters.thickness > 0.0)) {
      summary.max_abs_root_strain(i) = std::numeric_limits<double>::quiet_NaN();
    }
  }
  max_abs_tip_slope_ = Eigen::VectorXd::Zero(links);
  summary.settling_tolerance = run.settling_tolerance;
  // Sized once for the rows the settings ask for; a run stopped early is cut in finish().
  const long rows = outputRowCount(run.settings);
  tips_ = takeHistory();
  tips_.reserve(static_cast<std::size_t>(rows));
  if (keep_rows_) {
    result_.values.resize(rows, layout_.size());
  }
}

void RunRecorder::record(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                         const Eigen::VectorXd& torques) {
  const Model& model = *run_.model;
  context_.set(t, q, v, torques);
  const Eigen::VectorXd& deflections = context_.tipDeflections();
  const Eigen::Vector2d tip = context_.tip();
  const Eigen::VectorXd& moments = context_.rootMoments();
  Summary& summary = result_.summary;
  summary.max_abs_tip_deflection = summary.max_abs_tip_deflection.cwiseMax(deflections.cwiseAbs());
  summary.max_abs_root_moment = summary.max_abs_root_moment.cwiseMax(moments.cwiseAbs());
  double link_rate = 0.0;
  for (int i = 0; i < model.linkCount(); ++i) {
    summary.max_abs_torque(i) = std::max(summary.max_abs_torque(i), std::abs(torques(i)));
    link_rate += v(result_.joint_indices[static_cast<std::size_t>(i)]);
    summary.max_abs_link_rate(i) = std::max(summary.max_abs_link_rate(i), std::abs(link_rate));
    summary.final_theta(i) = q(result_.joint_indices[static_cast<std::size_t>(i)]);
    const LinkParameters& link = model.link(i).parameters;
    if (link.thickness > 0.0 && link.flexural_rigidity > 0.0) {
      // eps = (t / 2) w'' = (t / 2) M / EI at the root.
      summary.max_abs_root_strain(i) =
          std::max(summary.max_abs_root_strain(i),
                   0.5 * link.thickness * std::abs(moments(i)) / link.flexural_rigidity);
    }
  }
  bool pinned = false;
  for (int i = 0; i < model.linkCount(); ++i) {
    const LinkModel& link = model.link(i);
    if (link.modes > 0) {
      const double slope = link.tip_slope.dot(q.segment(link.coordinate_offset + 1, link.modes));
      max_abs_tip_slope_(i) = std::max(max_abs_tip_slope_(i), std::abs(slope));
    }
    // At the limit to round-off: the controller's clamp returns the limit itself.
    if (i < run_.torque_limit.size() &&
        std::abs(torques(i)) >= run_.torque_limit(i) * (1.0 - 1e-9)) {
      pinned = true;
    }
  }
  pinned_rows_ += pinned ? 1 : 0;
  summary.final_tip = tip;
  tips_.push_back(tip);
  if (rows_ == 0) {
    first_time_ = t;
  }
  desired_ = tip;
  if (run_.path != nullptr) {
    desired_ = run_.path->at(t).position;
  } else if (rigid_arm_) {
    run_.unshaped->evaluate(t, angles_, rates_, accelerations_);
    desired_ = rigid_arm_->tipPosition(angles_);
  }
  if (run_.command != nullptr) {
    // The command the controller has just sampled at this time (or the prescribed motion's).
    if (run_.controller != nullptr) {
      run_.controller->commandedAngles(t, angles_);
    } else {
      run_.command->evaluate(t, angles_, rates_, accelerations_);
    }
  }
  if (metrics_) {
    metrics_->add(t, tip, deflections, desired_, rigid_arm_->tipPosition(angles_));
  }
  if (keep_rows_) {
    storeRow();
  }
  ++rows_;
  last_time_ = t;
}

void RunRecorder::storeRow() {
  if (rows_ == result_.values.rows()) {
    // More rows than the settings said (never, for the simulator): grow by half.
    const Eigen::Index capacity = std::max<Eigen::Index>(16, 3 * result_.values.rows() / 2);
    result_.values.conservativeResize(capacity, Eigen::NoChange);
  }
  layout_.evaluate(context_, result_.values.row(rows_).data());
}

void RunRecorder::findSettlingTime(Summary& summary) const {
  summary.settling_time = std::numeric_limits<double>::quiet_NaN();
  if (!summary.complete || tips_.empty()) {
    summary.settling_note = "the run did not complete";
    return;
  }
  // The last row outside the band about the final point; the tip has stayed inside from the row
  // after it on.
  const Eigen::Vector2d& rest = tips_.back();
  const double band = summary.settling_tolerance;
  std::size_t first_inside = 0;
  for (std::size_t k = tips_.size(); k-- > 0;) {
    if ((tips_[k] - rest).norm() > band) {
      first_inside = k + 1;
      break;
    }
  }
  // Evidence that the tip rests rather than passes its final point: it stays inside over at least
  // a quarter of the time the run has after its command comes to rest.
  // The rows are on the output grid: row k at min(t_0 + k dt, duration).
  const auto timeOf = [&](std::size_t k) {
    return std::min(first_time_ + static_cast<double>(k) * run_.settings.output_step, last_time_);
  };
  const double end = last_time_;
  const double from = run_.command != nullptr ? std::min(run_.settle_time, end) : first_time_;
  const double settled = timeOf(first_inside);
  if (end - settled < 0.25 * (end - from) || first_inside + 1 >= tips_.size()) {
    std::ostringstream note;
    note << "the tip is still moving at the end of the run: within " << band * 1e3
         << " mm of its final point only over the last " << end - settled << " s";
    summary.settling_note = note.str();
    return;
  }
  summary.settling_time = settled;
}

std::vector<std::string> stiffeningWarnings(const Model& model,
                                            const Eigen::VectorXd& max_abs_link_rate,
                                            const std::string& cause) {
  std::vector<std::string> warnings;
  if (model.geometricStiffening()) {
    return warnings;
  }
  for (int i = 0; i < model.linkCount(); ++i) {
    const LinkModel& link = model.links()[static_cast<std::size_t>(i)];
    if (link.modes == 0 || i >= max_abs_link_rate.size()) {
      continue;
    }
    // Without foreshortening a link turning at Omega keeps the centrifugal softening of its
    // in-plane bending (omega^2 - Omega^2) and loses the stiffening (about +1.19 Omega^2 for the
    // first clamped-free mode): at Omega = 0.3 omega_1 its first frequency is some 5 % low, and at
    // omega_1 it buckles (docs/model.md, "Geometric stiffening").
    const double first = link.natural_frequencies(0);
    const double rate = max_abs_link_rate(i);
    if (rate > kStiffeningWarningFraction * first) {
      char text[320];
      std::snprintf(text, sizeof text,
                    "arm.geometric_stiffening: link %d turns at up to %.3g rad/s, %.0f %% of its "
                    "first frequency %.3g rad/s; without geometric stiffening the model softens a "
                    "link under rotation (its frequencies come out low, and it buckles at 100 %%): "
                    "set arm.geometric_stiffening: true",
                    i + 1, rate, 100.0 * rate / first, first);
      warnings.emplace_back(std::string(text) + cause);
    }
  }
  return warnings;
}

std::vector<std::string> RunRecorder::validityWarnings(const Summary& summary) const {
  const Model& model = *run_.model;
  const std::string cause = likelierCause(run_.implausible_inputs);
  std::vector<std::string> warnings;
  char text[400];
  for (int i = 0; i < model.linkCount(); ++i) {
    const LinkModel& link = model.link(i);
    if (link.modes == 0) {
      continue;
    }
    const double length = link.parameters.length;
    const double deflection = summary.max_abs_tip_deflection(i);
    if (deflection > kMaxDeflectionFraction * length) {
      std::snprintf(text, sizeof text,
                    "arm.links[%d]: link %d's tip deflects up to %.4g mm, %.3g %% of its %.3g m "
                    "length: beyond %.0f %% the small-deflection beam of the model no longer holds "
                    "(its error passes 1 %%), and the result is outside the model",
                    i, i + 1, 1e3 * deflection, 100.0 * deflection / length, length,
                    100.0 * kMaxDeflectionFraction);
      warnings.emplace_back(std::string(text) + cause);
    } else if (max_abs_tip_slope_(i) > kMaxTipSlope) {
      std::snprintf(text, sizeof text,
                    "arm.links[%d]: link %d's tip turns up to %.3g rad from its chord: beyond "
                    "%.2g rad the small-slope beam of the model no longer holds, and the result is "
                    "outside the model",
                    i, i + 1, max_abs_tip_slope_(i), kMaxTipSlope);
      warnings.emplace_back(std::string(text) + cause);
    }
  }
  if (rows_ > 0 &&
      static_cast<double>(pinned_rows_) > kMaxPinnedShare * static_cast<double>(rows_)) {
    std::snprintf(text, sizeof text,
                  "control.torque_limit: a joint is at its torque limit on %.0f %% of the rows: "
                  "the arm is not following its command, and the result shows the limit more "
                  "than the arm (a move too fast for the limit, or an arm heavier than meant)",
                  100.0 * static_cast<double>(pinned_rows_) / static_cast<double>(rows_));
    warnings.emplace_back(std::string(text) + cause);
  }
  return warnings;
}

Result RunRecorder::finish(const SimulationOutcome& outcome) {
  if (keep_rows_) {
    result_.values.conservativeResize(rows_, Eigen::NoChange);
  }
  Summary& summary = result_.summary;
  summary.complete = outcome.complete;
  summary.time_reached = outcome.time_reached;
  summary.message = outcome.message;
  summary.rows = outcome.rows;
  summary.method = run_.settings.method;
  summary.rtol = run_.settings.rtol;
  summary.atol = run_.settings.atol;
  summary.steps = outcome.steps;
  summary.rhs_evaluations = outcome.rhs_evaluations;
  summary.jacobian_evaluations = outcome.jacobian_evaluations;
  findSettlingTime(summary);
  if (metrics_) {
    summary.has_trajectory = true;
    summary.trajectory_duration = run_.unshaped->restTime();
    summary.settle_time = run_.settle_time;
    summary.segment_types = run_.segment_types;
    summary.tracking = metrics_->segments();
    summary.residual = metrics_->residual();
    summary.shaper = run_.shaper;
  }
  summary.warnings = run_.warnings;
  // The links' turning rates: the command's where there is one (what the user asked for, also in
  // a run that diverges), else the arm's own.
  const std::vector<std::string> rotation = stiffeningWarnings(
      *run_.model,
      run_.commanded_link_rates.size() > 0 ? run_.commanded_link_rates : summary.max_abs_link_rate,
      likelierCause(run_.implausible_inputs));
  summary.warnings.insert(summary.warnings.end(), rotation.begin(), rotation.end());
  const std::vector<std::string> validity = validityWarnings(summary);
  summary.warnings.insert(summary.warnings.end(), validity.begin(), validity.end());
  summary.within_model = summary.complete && validity.empty();
  return std::move(result_);
}

}  // namespace flexarm
