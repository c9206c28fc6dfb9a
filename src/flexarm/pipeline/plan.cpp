#include "flexarm/pipeline/plan.hpp"

#include <algorithm>

#include "flexarm/common/error.hpp"

namespace flexarm {
namespace {

// The step at which `auto` samples the closed-loop mode along the path: the frequency changes
// smoothly with the configuration, and a cubic spline through 20 ms samples follows it to far
// better than the shapers' insensitivity.
constexpr double kModeScheduleStep = 0.02;

// The model the shaper is designed for: the arm itself, or with shaper.design_payload.
Model designModel(const Scenario& scenario) {
  ArmParameters parameters = scenario.arm;
  if (scenario.shaper.design_payload) {
    parameters.payload.mass = *scenario.shaper.design_payload;
  }
  return Model::build(parameters);
}

void describeSequence(const shaping::ImpulseSequence& sequence, ShaperFigures& figures) {
  figures.impulses = sequence.amplitudes.size();
  figures.length_s = sequence.length();
  figures.delay_s = sequence.centroid();
}

// The reference stage: inverse kinematics of the path, shaped as the scenario says.
std::unique_ptr<TrajectoryCommand> buildCommand(const Scenario& scenario, ShaperFigures& figures) {
  trajectory::PathInverseKinematics reference = trajectoryReference(scenario);
  const ShaperSettings& shaper = scenario.shaper;
  figures.type = shaper.type;
  if (!shaper.active()) {
    return std::make_unique<TrajectoryCommand>(std::move(reference));
  }
  figures.automatic = !shaper.frequency_hz.has_value();
  const std::string key = scenario.source + ": shaper";
  try {
    auto fixed = [&](double frequency, double damping) {
      figures.frequency_hz = frequency;
      figures.damping_ratio = damping;
      figures.lowest_hz = figures.highest_hz = frequency;
      auto command = std::make_unique<TrajectoryCommand>(
          std::move(reference), shaping::designShaper(shaperSpec(shaper, frequency, damping)));
      describeSequence(command->sequenceAtStart(), figures);
      return command;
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
    figures.frequency_hz = schedule.frequency_hz.front();
    figures.damping_ratio = damping;
    figures.lowest_hz =
        *std::min_element(schedule.frequency_hz.begin(), schedule.frequency_hz.end());
    figures.highest_hz =
        *std::max_element(schedule.frequency_hz.begin(), schedule.frequency_hz.end());
    auto command = std::make_unique<TrajectoryCommand>(
        std::move(reference), shaperSpec(shaper, schedule.frequency_hz.front(), damping),
        std::move(schedule));
    describeSequence(command->sequenceAtStart(), figures);
    return command;
  } catch (const InputError& error) {
    const std::string message = error.what();
    if (message.rfind(scenario.source, 0) == 0) {
      throw;
    }
    throw InputError(key + ": " + message);
  }
}

}  // namespace

RunPlan::RunPlan(const Scenario& scenario)
    : source(scenario.source), model(Model::build(scenario.arm)), settings(scenario.simulation) {
  if (settings.duration <= 0.0) {
    throw InputError(scenario.source +
                     ": simulation.duration: expected a positive duration in s, got nothing");
  }
  initialState(scenario, model, q0, v0);
  // The command: the shaped trajectory, or, without a trajectory, the initial hub angles.
  const JointCommand* command = nullptr;
  if (scenario.trajectory) {
    trajectory_command = buildCommand(scenario, shaper);
    command = trajectory_command.get();
    for (const trajectory::SegmentSpec& segment : scenario.trajectory->segments) {
      segment_types.emplace_back(trajectory::toString(segment.type));
    }
  } else {
    hold_command = std::make_unique<HoldCommand>(scenario.initial.theta);
    command = hold_command.get();
  }
  if (scenario.control) {
    controller = makeController(model, *scenario.control, *command);
  } else {
    controller = std::make_unique<ZeroTorque>(model);
  }
}

RunDescription RunPlan::description() const {
  RunDescription run;
  run.source = source;
  run.model = &model;
  run.settings = settings;
  if (trajectory_command) {
    run.command = trajectory_command.get();
    run.path = &trajectory_command->unshaped().trajectory();
    run.settle_time = trajectory_command->settleTime();
    run.shaper = shaper;
    run.segment_types = segment_types;
  }
  return run;
}

}  // namespace flexarm
