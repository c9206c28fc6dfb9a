#include "flexarm/pipeline/derive.hpp"

#include <optional>

#include "flexarm/dynamics/dynamics.hpp"

namespace flexarm {
Result deriveResult(const RunDescription& run, StateHistory& history,
                    const SimulationOutcome& outcome) {
  history.finish();
  const Model& model = *run.model;
  const int links = model.linkCount();
  const long rows = history.rows();
  Result result;
  result.source = run.source;
  result.joint_indices = model.jointIndices();
  result.coordinate_names = model.coordinateNames();
  result.t = std::move(history.t);
  result.q = std::move(history.q);
  result.v = std::move(history.v);
  result.torques = std::move(history.torques);
  result.tip.resize(rows, 2);
  result.tip_deflection.resize(rows, links);

  const JointCommand* command = run.command;
  const trajectory::Trajectory* path = run.path;
  std::optional<TrackingMetrics> metrics;
  if (command != nullptr) {
    result.theta_ref.resize(rows, links);
  }
  if (path != nullptr) {
    result.tip_ref.resize(rows, 2);
    metrics.emplace(*path, run.settle_time, links);
  }

  Summary& summary = result.summary;
  summary.max_abs_tip_deflection = Eigen::VectorXd::Zero(links);
  summary.max_abs_torque = Eigen::VectorXd::Zero(links);
  summary.final_theta = Eigen::VectorXd::Zero(links);
  Workspace workspace(model);
  Eigen::VectorXd q(model.coordinateCount()), deflections(links);
  Eigen::VectorXd angles(links), rates(links), accelerations(links);
  for (long k = 0; k < rows; ++k) {
    q = result.q.row(k).transpose();
    tipDeflections(model, q, deflections);
    const Eigen::Vector2d tip = tipPosition(model, workspace, q);
    result.tip_deflection.row(k) = deflections.transpose();
    result.tip.row(k) = tip.transpose();
    summary.max_abs_tip_deflection = summary.max_abs_tip_deflection.cwiseMax(deflections.cwiseAbs());
    for (int i = 0; i < links; ++i) {
      summary.max_abs_torque(i) = std::max(summary.max_abs_torque(i), std::abs(result.torques(k, i)));
      summary.final_theta(i) = q(result.joint_indices[static_cast<std::size_t>(i)]);
    }
    summary.final_tip = tip;
    const double t = result.t(k);
    if (command != nullptr) {
      command->evaluate(t, angles, rates, accelerations);
      result.theta_ref.row(k) = angles.transpose();
    }
    if (path != nullptr) {
      const Eigen::Vector2d desired = path->at(t).position;
      result.tip_ref.row(k) = desired.transpose();
      metrics->add(t, tip, deflections, desired);
    }
  }

  summary.complete = outcome.complete;
  summary.time_reached = outcome.time_reached;
  summary.message = outcome.message;
  summary.rows = outcome.rows;
  summary.method = run.settings.method;
  summary.rtol = run.settings.rtol;
  summary.atol = run.settings.atol;
  summary.steps = outcome.steps;
  summary.rhs_evaluations = outcome.rhs_evaluations;
  summary.jacobian_evaluations = outcome.jacobian_evaluations;
  if (path != nullptr) {
    summary.has_trajectory = true;
    summary.trajectory_duration = path->duration();
    summary.settle_time = run.settle_time;
    summary.segment_types = run.segment_types;
    summary.tracking = metrics->segments();
    summary.residual = metrics->residual();
    summary.shaper = run.shaper;
  }
  return result;
}

}  // namespace flexarm
