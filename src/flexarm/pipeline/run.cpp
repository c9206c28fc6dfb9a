#include "flexarm/pipeline/run.hpp"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <memory>
#include <nlohmann/json.hpp>

#include "flexarm/common/error.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/io/atomic_file.hpp"
#include "flexarm/reference/command.hpp"

namespace flexarm {
namespace {

std::vector<double> toList(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

}  // namespace

namespace {

// The step at which `auto` samples the closed-loop mode along the path: the frequency changes
// smoothly with the configuration, and linear interpolation between 20 ms samples follows it to
// far better than the shapers' insensitivity.
constexpr double kModeScheduleStep = 0.02;

Model designModel(const Scenario& scenario) {
  ArmParameters parameters = scenario.arm;
  if (scenario.shaper.design_payload) {
    parameters.payload.mass = *scenario.shaper.design_payload;
  }
  return Model::build(parameters);
}

// What the shaper was designed for, for the summary.
struct ShaperDesign {
  double frequency_hz = 0.0;  // at the start
  double damping_ratio = 0.0;
  double lowest_hz = 0.0;  // along the path (equal to frequency_hz when fixed)
  double highest_hz = 0.0;
};

// The reference stage: inverse kinematics of the path, shaped as the scenario says.
std::unique_ptr<TrajectoryCommand> buildCommand(const Scenario& scenario, ShaperDesign& design) {
  trajectory::JointReference reference = trajectoryReference(scenario);
  const ShaperSettings& shaper = scenario.shaper;
  if (!shaper.active()) {
    return std::make_unique<TrajectoryCommand>(std::move(reference));
  }
  const std::string key = scenario.source + ": shaper";
  try {
    auto fixed = [&](double frequency, double damping) {
      design = {frequency, damping, frequency, frequency};
      return std::make_unique<TrajectoryCommand>(
          std::move(reference), shaping::designShaper(shaperSpec(shaper, frequency, damping)));
    };
    if (!shaper.automatic()) {
      return fixed(*shaper.frequency_hz * shaper.frequency_scale, *shaper.damping_ratio);
    }
    const JointImpedance impedance{scenario.control->kp, scenario.control->kd};
    ModeSchedule schedule = firstModeAlongReference(designModel(scenario), reference, impedance,
                                                    kModeScheduleStep, key + ".frequency");
    const double damping = shaper.damping_ratio ? *shaper.damping_ratio : schedule.meanDamping();
    if (shaper.frequency_hz) {
      return fixed(*shaper.frequency_hz * shaper.frequency_scale, damping);
    }
    for (double& frequency : schedule.frequency_hz) {
      frequency *= shaper.frequency_scale;
    }
    schedule.prepare();
    design = {schedule.frequency_hz.front(), damping,
              *std::min_element(schedule.frequency_hz.begin(), schedule.frequency_hz.end()),
              *std::max_element(schedule.frequency_hz.begin(), schedule.frequency_hz.end())};
    return std::make_unique<TrajectoryCommand>(
        std::move(reference), shaperSpec(shaper, schedule.frequency_hz.front(), damping),
        std::move(schedule));
  } catch (const InputError& error) {
    const std::string message = error.what();
    if (message.rfind(scenario.source, 0) == 0) {
      throw;
    }
    throw InputError(key + ": " + message);
  }
}

nlohmann::ordered_json shaperSummary(const Scenario& scenario, const TrajectoryCommand& command,
                                     const ShaperDesign& design) {
  nlohmann::ordered_json out;
  out["type"] = scenario.shaper.type;
  if (!scenario.shaper.active()) {
    return out;
  }
  const shaping::ImpulseSequence sequence = command.sequenceAtStart();
  out["automatic"] = !scenario.shaper.frequency_hz.has_value();
  out["frequency_hz"] = design.frequency_hz;
  out["frequency_range_hz"] = {design.lowest_hz, design.highest_hz};
  out["damping_ratio"] = design.damping_ratio;
  out["impulses"] = sequence.amplitudes.size();
  out["length_s"] = sequence.length();
  out["delay_s"] = sequence.centroid();
  return out;
}

}  // namespace

namespace {

RunReport executeScenario(const Scenario& scenario, const std::filesystem::path* output) {
  if (scenario.simulation.duration <= 0.0) {
    throw InputError(scenario.source +
                     ": simulation.duration: expected a positive duration in s, got nothing");
  }
  const Model model = Model::build(scenario.arm);
  Eigen::VectorXd q0, v0;
  initialState(scenario, model, q0, v0);

  // Reference: the shaped trajectory command, or, without a trajectory, the initial hub angles.
  ConstantReference hold(scenario.initial.theta);
  std::unique_ptr<TrajectoryCommand> command;
  ShaperDesign design;
  const JointReference* reference = &hold;
  if (scenario.trajectory) {
    command = buildCommand(scenario, design);
    reference = command.get();
  }
  std::optional<JointController> controlled;
  if (scenario.control) {
    controlled.emplace(model, *scenario.control, *reference);
  } else {
    controlled.emplace(model);
  }

  RunReport report;
  report.scenario_name = scenario.source;
  std::optional<io::AtomicFile> timeseries;
  if (output != nullptr) {
    std::error_code error;
    std::filesystem::create_directories(*output, error);
    if (error) {
      throw InputError(output->string() + ": cannot create the output folder: " + error.message());
    }
    report.output_folder = *output;
    timeseries.emplace(*output / "timeseries.csv");
  }
  const auto start = std::chrono::steady_clock::now();
  io::TipReference tip_reference;
  std::optional<TrackingMetrics> metrics;
  if (command) {
    const trajectory::Trajectory& path = command->unshaped().trajectory();
    tip_reference = [&path](double t) { return path.at(t).position; };
    metrics.emplace(path, command->settleTime(), model.linkCount());
  }
  io::TimeseriesRecorder recorder(model, *controlled, timeseries ? &timeseries->stream() : nullptr,
                                  tip_reference);
  if (metrics) {
    recorder.observer =
        [&metrics](double t, const Eigen::Vector2d& tip, const Eigen::VectorXd& deflections,
                   const Eigen::Vector2d& desired) { metrics->add(t, tip, deflections, desired); };
  }
  report.outcome = simulate(model, *controlled, q0, v0, scenario.simulation, recorder);
  recorder.finish();
  if (timeseries) {
    timeseries->commit();
  }
  report.compute_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.complete = report.outcome.complete;
  report.message = report.outcome.message;
  report.figures = recorder.figures();

  nlohmann::ordered_json summary;
  summary["complete"] = report.complete;
  summary["time_reached"] = report.outcome.time_reached;
  if (!report.complete) {
    summary["message"] = report.message;
  }
  summary["max_abs_tip_deflection"] = toList(report.figures.max_abs_tip_deflection);
  for (int i = 0; i < model.linkCount(); ++i) {
    summary["max_abs_tip_deflection_" + std::to_string(i + 1)] =
        report.figures.max_abs_tip_deflection(i);
  }
  summary["max_abs_torque"] = toList(report.figures.max_abs_torque);
  summary["final_theta"] = toList(report.figures.final_theta);
  summary["final_tip"] = {report.figures.final_tip.x(), report.figures.final_tip.y()};
  if (command) {
    const trajectory::Trajectory& path = command->unshaped().trajectory();
    summary["trajectory"] = {{"duration", path.duration()}, {"settle_time", command->settleTime()}};
    nlohmann::ordered_json segments = nlohmann::json::array();
    for (std::size_t k = 0; k < metrics->segments().size(); ++k) {
      const SegmentTracking& figures = metrics->segments()[k];
      segments.push_back({{"index", k},
                          {"type", trajectory::toString(scenario.trajectory->segments[k].type)},
                          {"max_error_time_aligned", figures.max_error_time_aligned},
                          {"max_error_to_path", figures.max_error_to_path}});
      report.tracking.push_back(figures);
    }
    summary["tracking"] = {{"segments", segments}};
    const ResidualVibration& residual = metrics->residual();
    report.residual = residual;
    nlohmann::ordered_json residual_json;
    residual_json["measured"] = residual.measured;
    residual_json["from_time"] = residual.from_time;
    residual_json["max_abs_tip_deflection"] = toList(residual.max_abs_tip_deflection);
    residual_json["max_tip_distance"] = residual.max_tip_distance;
    summary["residual"] = residual_json;
    summary["shaper"] = shaperSummary(scenario, *command, design);
    if (scenario.shaper.active()) {
      report.shaper_delay = summary["shaper"]["delay_s"].get<double>();
    }
  }
  summary["rows"] = report.outcome.rows;
  summary["integrator"] = {
      {"method", scenario.simulation.method == IntegrationMethod::kBdf ? "bdf" : "adams"},
      {"rtol", scenario.simulation.rtol},
      {"atol", scenario.simulation.atol},
      {"steps", report.outcome.steps},
      {"rhs_evaluations", report.outcome.rhs_evaluations},
      {"jacobian_evaluations", report.outcome.jacobian_evaluations}};
  summary["compute_seconds"] = report.compute_seconds;
  report.summary_json = summary.dump(2) + "\n";
  if (output != nullptr) {
    io::writeFileAtomically(*output / "summary.json", report.summary_json);
  }
  return report;
}

}  // namespace

RunReport runScenario(const Scenario& scenario, const std::filesystem::path& folder) {
  return executeScenario(scenario, &folder);
}

RunReport evaluateScenario(const Scenario& scenario) {
  return executeScenario(scenario, nullptr);
}

RunReport runScenarioFile(const std::string& scenario_path, const std::filesystem::path& folder) {
  return runScenario(loadScenario(scenario_path), folder);
}

void printRunReport(const RunReport& report, std::ostream& out) {
  out << report.scenario_name << ": " << (report.complete ? "complete" : "INCOMPLETE") << ", "
      << report.outcome.rows << " rows to t = " << report.outcome.time_reached << " s in "
      << std::setprecision(3) << report.compute_seconds * 1e3 << " ms (" << report.outcome.steps
      << " steps)\n";
  out << "  max |tip deflection| [mm]:";
  for (Eigen::Index i = 0; i < report.figures.max_abs_tip_deflection.size(); ++i) {
    out << " link " << i + 1 << " " << std::setprecision(4)
        << report.figures.max_abs_tip_deflection(i) * 1e3;
  }
  for (std::size_t k = 0; k < report.tracking.size(); ++k) {
    out << "\n  segment " << k + 1 << ": max tracking error [mm] " << std::setprecision(4)
        << report.tracking[k].max_error_time_aligned * 1e3 << " (time-aligned), "
        << report.tracking[k].max_error_to_path * 1e3 << " (to the path)";
  }
  if (report.residual.measured) {
    out << "\n  residual after " << report.residual.from_time << " s: tip within "
        << std::setprecision(4) << report.residual.max_tip_distance * 1e3 << " mm of the end point";
  }
  if (report.shaper_delay > 0.0) {
    out << "\n  delay added by shaping: " << std::setprecision(4) << report.shaper_delay << " s";
  }
  out << "\n  outputs: " << (report.output_folder / "timeseries.csv").string() << ", "
      << (report.output_folder / "summary.json").string() << "\n";
}

}  // namespace flexarm
