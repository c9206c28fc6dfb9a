#include "flexarm/pipeline/result.hpp"

#include <cmath>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace flexarm {
namespace {

using nlohmann::ordered_json;

std::vector<double> toList(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

ordered_json shaperJson(const ShaperFigures& shaper) {
  ordered_json out;
  out["type"] = shaper.type;
  if (!shaper.active()) {
    return out;
  }
  out["automatic"] = shaper.automatic;
  out["frequency_hz"] = shaper.frequency_hz;
  out["frequency_range_hz"] = {shaper.lowest_hz, shaper.highest_hz};
  out["damping_ratio"] = shaper.damping_ratio;
  out["impulses"] = shaper.impulses;
  out["length_s"] = shaper.length_s;
  out["delay_s"] = shaper.delay_s;
  out["modes"] = shaper.modes;
  out["scheme"] = shaper.scheme;
  out["space"] = shaper.space;
  out["added_motion_time"] = shaper.added_motion_time;
  out["part_frequencies_hz"] = shaper.part_frequencies_hz;
  return out;
}

}  // namespace

Table timeseriesTable(const Result& result) {
  const int links = result.linkCount();
  const bool with_reference = result.theta_ref.cols() > 0;
  std::vector<int> modal_columns;  // the columns of q that are modal coordinates
  for (Eigen::Index k = 0; k < result.q.cols(); ++k) {
    if (std::find(result.joint_indices.begin(), result.joint_indices.end(), k) ==
        result.joint_indices.end()) {
      modal_columns.push_back(static_cast<int>(k));
    }
  }
  Table table;
  const auto perLink = [&](const std::string& name) {
    for (int i = 1; i <= links; ++i) {
      table.header.push_back(name + std::to_string(i));
    }
  };
  table.header.emplace_back("t");
  perLink("theta_");
  perLink("dtheta_");
  perLink("tip_deflection_");
  table.header.emplace_back("x");
  table.header.emplace_back("y");
  perLink("torque_");
  if (with_reference) {
    table.header.emplace_back("x_ref");
    table.header.emplace_back("y_ref");
    perLink("theta_ref_");
  }
  // The modal coordinates, so that the deformed arm can be drawn from the file alone.
  for (const int k : modal_columns) {
    table.header.push_back(result.coordinate_names[static_cast<std::size_t>(k)]);
  }
  const auto columns = static_cast<Eigen::Index>(table.header.size());
  table.values.resize(result.rows(), columns);
  for (Eigen::Index row = 0; row < result.rows(); ++row) {
    Eigen::Index c = 0;
    auto put = [&](double value) { table.values(row, c++) = value; };
    put(result.t(row));
    for (const int joint : result.joint_indices) {
      put(result.q(row, joint));
    }
    for (const int joint : result.joint_indices) {
      put(result.v(row, joint));
    }
    for (int i = 0; i < links; ++i) {
      put(result.tip_deflection(row, i));
    }
    put(result.tip(row, 0));
    put(result.tip(row, 1));
    for (int i = 0; i < links; ++i) {
      put(result.torques(row, i));
    }
    if (with_reference) {
      put(result.tip_ref(row, 0));
      put(result.tip_ref(row, 1));
      for (int i = 0; i < links; ++i) {
        put(result.theta_ref(row, i));
      }
    }
    for (const int k : modal_columns) {
      put(result.q(row, k));
    }
  }
  return table;
}

std::string summaryJson(const Summary& summary) {
  ordered_json out;
  out["complete"] = summary.complete;
  out["time_reached"] = summary.time_reached;
  if (!summary.complete) {
    out["message"] = summary.message;
  }
  out["max_abs_tip_deflection"] = toList(summary.max_abs_tip_deflection);
  for (Eigen::Index i = 0; i < summary.max_abs_tip_deflection.size(); ++i) {
    out["max_abs_tip_deflection_" + std::to_string(i + 1)] = summary.max_abs_tip_deflection(i);
  }
  out["max_abs_torque"] = toList(summary.max_abs_torque);
  out["final_theta"] = toList(summary.final_theta);
  out["final_tip"] = {summary.final_tip.x(), summary.final_tip.y()};
  if (summary.has_trajectory) {
    out["trajectory"] = {{"duration", summary.trajectory_duration},
                         {"settle_time", summary.settle_time}};
    ordered_json segments = ordered_json::array();
    for (std::size_t k = 0; k < summary.tracking.size(); ++k) {
      const SegmentTracking& figures = summary.tracking[k];
      // A segment the run never reached has no figures: null (NaN dumps as null), never 0.
      segments.push_back(
          {{"index", k},
           {"type", summary.segment_types[k]},
           {"reached", !std::isnan(figures.max_error_time_aligned)},
           {"max_error_to_path", figures.max_error_to_path},
           {"max_error_time_aligned", figures.max_error_time_aligned},
           {"max_error_to_command", figures.max_error_to_command},
           {"command_max_deviation_from_path", figures.command_max_deviation_from_path}});
    }
    out["tracking"] = {{"segments", segments}};
    const ResidualVibration& residual = summary.residual;
    ordered_json residual_json;
    residual_json["measured"] = residual.measured;
    residual_json["from_time"] = residual.from_time;
    // Not measured (the run ended before the command came to rest): null, never 0.
    if (residual.measured) {
      residual_json["max_abs_tip_deflection"] = toList(residual.max_abs_tip_deflection);
      residual_json["max_tip_distance"] = residual.max_tip_distance;
      residual_json["tip_distance_at_rest"] = residual.tip_distance_at_rest;
    } else {
      residual_json["max_abs_tip_deflection"] = nullptr;
      residual_json["max_tip_distance"] = nullptr;
      residual_json["tip_distance_at_rest"] = nullptr;
    }
    out["residual"] = residual_json;
    out["shaper"] = shaperJson(summary.shaper);
  }
  out["rows"] = summary.rows;
  out["integrator"] = {{"method", nameOf(kIntegrationMethodNames, summary.method)},
                       {"rtol", summary.rtol},
                       {"atol", summary.atol},
                       {"steps", summary.steps},
                       {"rhs_evaluations", summary.rhs_evaluations},
                       {"jacobian_evaluations", summary.jacobian_evaluations}};
  out["compute_seconds"] = summary.compute_seconds;
  out["warnings"] = summary.warnings;
  return out.dump(2) + "\n";
}

}  // namespace flexarm
