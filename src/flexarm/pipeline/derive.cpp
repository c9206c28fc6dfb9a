#include "flexarm/pipeline/derive.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "flexarm/dynamics/dynamics.hpp"

namespace flexarm {

RunRecorder::RunRecorder(const RunDescription& run, RowStorage storage)
    : run_(run), keep_rows_(storage == RowStorage::kKeep), workspace_(*run.model) {
  const Model& model = *run.model;
  const int links = model.linkCount();
  deflections_ = Eigen::VectorXd::Zero(links);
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
      metrics_.emplace(*run.path, run.settle_time, links);
    } else {
      run.unshaped->evaluate(run.unshaped->restTime(), angles_, rates_, accelerations_);
      metrics_.emplace(run.unshaped->partTimes(), rigid_arm_->tipPosition(angles_), run.settle_time,
                       links);
    }
  }
  result_.source = run.source;
  result_.joint_indices = model.jointIndices();
  result_.coordinate_names = model.coordinateNames();
  Summary& summary = result_.summary;
  summary.max_abs_tip_deflection = Eigen::VectorXd::Zero(links);
  summary.max_abs_torque = Eigen::VectorXd::Zero(links);
  summary.max_abs_link_rate = Eigen::VectorXd::Zero(links);
  summary.final_theta = Eigen::VectorXd::Zero(links);
  if (keep_rows_) {
    // Sized once for the rows the settings ask for; a run stopped early is cut in finish().
    const long rows = outputRowCount(run.settings);
    const int n = model.coordinateCount();
    result_.t.resize(rows);
    result_.q.resize(rows, n);
    result_.v.resize(rows, n);
    result_.torques.resize(rows, links);
    result_.tip.resize(rows, 2);
    result_.tip_deflection.resize(rows, links);
    if (run.command != nullptr) {
      result_.theta_ref.resize(rows, links);
    }
    if (run.command != nullptr) {
      result_.tip_ref.resize(rows, 2);
    }
  }
}

void RunRecorder::record(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                         const Eigen::VectorXd& torques) {
  const Model& model = *run_.model;
  tipDeflections(model, q, deflections_);
  const Eigen::Vector2d tip = tipPosition(model, workspace_, q);
  Summary& summary = result_.summary;
  summary.max_abs_tip_deflection = summary.max_abs_tip_deflection.cwiseMax(deflections_.cwiseAbs());
  double link_rate = 0.0;
  for (int i = 0; i < model.linkCount(); ++i) {
    summary.max_abs_torque(i) = std::max(summary.max_abs_torque(i), std::abs(torques(i)));
    link_rate += v(result_.joint_indices[static_cast<std::size_t>(i)]);
    summary.max_abs_link_rate(i) = std::max(summary.max_abs_link_rate(i), std::abs(link_rate));
    summary.final_theta(i) = q(result_.joint_indices[static_cast<std::size_t>(i)]);
  }
  summary.final_tip = tip;
  Eigen::Vector2d desired = tip;
  if (run_.path != nullptr) {
    desired = run_.path->at(t).position;
  } else if (rigid_arm_) {
    run_.unshaped->evaluate(t, angles_, rates_, accelerations_);
    desired = rigid_arm_->tipPosition(angles_);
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
    metrics_->add(t, tip, deflections_, desired, rigid_arm_->tipPosition(angles_));
  }
  if (keep_rows_) {
    storeRow(t, q, v, torques, tip, desired);
  }
  ++rows_;
  last_time_ = t;
}

void RunRecorder::storeRow(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                           const Eigen::VectorXd& torques, const Eigen::Vector2d& tip,
                           const Eigen::Vector2d& desired) {
  if (rows_ == result_.t.size()) {
    // More rows than the settings said (never, for the simulator): grow by half.
    const Eigen::Index capacity = std::max<Eigen::Index>(16, 3 * result_.t.size() / 2);
    result_.t.conservativeResize(capacity);
    for (Result::Rows* rows : {&result_.q, &result_.v, &result_.torques, &result_.tip,
                               &result_.tip_deflection, &result_.theta_ref, &result_.tip_ref}) {
      if (rows->cols() > 0) {
        rows->conservativeResize(capacity, Eigen::NoChange);
      }
    }
  }
  result_.t(rows_) = t;
  result_.q.row(rows_) = q.transpose();
  result_.v.row(rows_) = v.transpose();
  result_.torques.row(rows_) = torques.transpose();
  result_.tip.row(rows_) = tip.transpose();
  result_.tip_deflection.row(rows_) = deflections_.transpose();
  if (run_.command != nullptr) {
    result_.theta_ref.row(rows_) = angles_.transpose();
  }
  if (run_.command != nullptr) {
    result_.tip_ref.row(rows_) = desired.transpose();
  }
}

std::vector<std::string> stiffeningWarnings(const Model& model,
                                            const Eigen::VectorXd& max_abs_link_rate) {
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
      warnings.emplace_back(text);
    }
  }
  return warnings;
}

Result RunRecorder::finish(const SimulationOutcome& outcome) {
  if (keep_rows_) {
    result_.t.conservativeResize(rows_);
    for (Result::Rows* rows : {&result_.q, &result_.v, &result_.torques, &result_.tip,
                               &result_.tip_deflection, &result_.theta_ref, &result_.tip_ref}) {
      if (rows->cols() > 0) {
        rows->conservativeResize(rows_, Eigen::NoChange);
      }
    }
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
      run_.commanded_link_rates.size() > 0 ? run_.commanded_link_rates : summary.max_abs_link_rate);
  summary.warnings.insert(summary.warnings.end(), rotation.begin(), rotation.end());
  return std::move(result_);
}

}  // namespace flexarm
