#include "flexarm/pipeline/plan.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "flexarm/pipeline/input_checks.hpp"

#include "flexarm/command/mode_schedule.hpp"
#include "flexarm/common/error.hpp"
#include "flexarm/dynamics/dynamics.hpp"
#include "flexarm/simulate/simulator.hpp"

namespace flexarm {
namespace {

// The step at which `auto` samples the closed-loop modes along the command: the frequency changes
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

// The unshaped command of the scenario: its trajectory's, or the initial hub angles held.
std::shared_ptr<const Command> unshapedCommand(const Scenario& scenario) {
  if (!scenario.trajectory) {
    return std::make_shared<HoldCommand>(scenario.initial.theta);
  }
  if (scenario.trajectory->jointSpace()) {
    return std::make_shared<JointMoves>(jointTrajectory(scenario));
  }
  return std::make_shared<PathCommand>(trajectoryReference(scenario));
}

// The closed-loop modes along the command that `auto` designs for, one schedule per mode shaped:
// under the law's linear feedback, PD's included, on the design model (the arm, or with
// shaper.design_payload). On the arm itself the start's analysis is the first sample.
std::vector<ModeSchedule> modeSchedules(const Scenario& scenario, const Command& command,
                                        const StartAnalysis& start, const std::string& key) {
  if (!scenario.shaper.design_payload) {
    return modesAlongCommand(start.model(), command, start.law.feedback, kModeScheduleStep,
                             scenario.shaper.modes, key, &start.modes);
  }
  const Model model = designModel(scenario);
  const JointFeedback feedback = linearFeedback(model, *scenario.control, start.hub_angles);
  return modesAlongCommand(model, command, feedback, kModeScheduleStep, scenario.shaper.modes, key);
}

// The frequency (Hz) of mode m on part k: given, or the mean of its schedule over the part.
double partFrequency(const ShaperSettings& shaper, const std::vector<ModeSchedule>& schedules,
                     std::size_t part, std::size_t mode, double begin, double end) {
  if (!shaper.segment_frequencies_hz.empty()) {
    const auto& given = shaper.segment_frequencies_hz.size() == 1
                            ? shaper.segment_frequencies_hz.front()
                            : shaper.segment_frequencies_hz[part];
    return given[mode] * shaper.frequency_scale;
  }
  if (shaper.frequency_hz && mode == 0) {
    return *shaper.frequency_hz * shaper.frequency_scale;
  }
  return schedules[mode].meanFrequency(begin, end);  // already scaled
}

// The command shaped as the scenario's shaper says, and what was designed, into `figures`.
std::shared_ptr<const Command> shapeCommand(const Scenario& scenario,
                                            std::shared_ptr<const Command> unshaped,
                                            const StartAnalysis& start, ShaperFigures& figures) {
  const ShaperSettings& shaper = scenario.shaper;
  figures.type = shaper.type;
  if (!shaper.active()) {
    return unshaped;
  }
  figures.automatic = !shaper.frequenciesGiven();
  figures.modes = shaper.modes;
  figures.scheme = nameOf(kShaperSchemeNames, shaper.scheme);
  const bool path_space = shaper.space == ShaperSpace::kPath;
  figures.space = nameOf(kShaperSpaceNames, shaper.space);
  const std::string key = scenario.source + ": shaper";
  try {
    // The modes along the command, when anything is automatic.
    std::vector<ModeSchedule> schedules;
    if (shaper.automatic()) {
      schedules = modeSchedules(scenario, *unshaped, start, key + ".frequency");
      for (ModeSchedule& schedule : schedules) {
        for (double& frequency : schedule.frequency_hz) {
          frequency *= shaper.frequency_scale;
        }
        schedule.prepare();
      }
    }
    const auto damping = [&](std::size_t mode) {
      return shaper.damping_ratio ? *shaper.damping_ratio : schedules[mode].meanDamping();
    };
    // One shaper for the whole command when one fixed frequency shapes one mode overlapped;
    // otherwise one per part (segment), each for its own frequencies.
    const bool whole = shaper.frequency_hz && shaper.modes.size() == 1 &&
                       shaper.scheme == ShaperScheme::kOverlapped && !path_space;
    const std::vector<double> parts =
        whole ? std::vector<double>{0.0, unshaped->restTime()} : unshaped->partTimes();
    std::vector<shaping::Shaper> sequences;
    figures.lowest_hz = std::numeric_limits<double>::infinity();
    figures.highest_hz = 0.0;
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      shaping::Shaper sequence;
      std::vector<double> frequencies;
      for (std::size_t m = 0; m < shaper.modes.size(); ++m) {
        const double frequency = partFrequency(shaper, schedules, k, m, parts[k], parts[k + 1]);
        frequencies.push_back(frequency);
        const shaping::Shaper design =
            shaping::designShaper(shaperSpec(shaper, frequency, damping(m)));
        sequence = m == 0 ? design : shaping::convolve(sequence, design);
      }
      figures.part_frequencies_hz.push_back(frequencies);
      sequences.push_back(std::move(sequence));
    }
    // The range of the first mode's frequency designed for: along the path when automatic.
    if (figures.automatic && !schedules.empty()) {
      const std::vector<double>& along = schedules.front().frequency_hz;
      figures.frequency_hz = along.front();
      figures.lowest_hz = *std::min_element(along.begin(), along.end());
      figures.highest_hz = *std::max_element(along.begin(), along.end());
    } else {
      for (const std::vector<double>& frequencies : figures.part_frequencies_hz) {
        figures.lowest_hz = std::min(figures.lowest_hz, frequencies.front());
        figures.highest_hz = std::max(figures.highest_hz, frequencies.front());
      }
      figures.frequency_hz = figures.part_frequencies_hz.front().front();
    }
    figures.damping_ratio = damping(0);
    std::shared_ptr<const Command> shaped;
    if (path_space) {
      const auto* path = dynamic_cast<const PathCommand*>(unshaped.get());
      if (path == nullptr) {
        throw InputError("space: expected a tip path to shape the timing of");
      }
      shaped = shapePathTiming(*path, sequences);
    } else if (whole) {
      shaped = shapeWhole(unshaped, sequences.front());
    } else {
      shaped = shapeParts(unshaped, sequences, shaper.scheme);
    }
    figures.impulses = sequences.front().size();
    figures.length_s = sequences.front().length();
    figures.delay_s = sequences.front().centroid();
    figures.added_motion_time = shaped->restTime() - unshaped->restTime();
    return shaped;
  } catch (const InputError& error) {
    const std::string message = error.what();
    if (message.rfind(scenario.source, 0) == 0) {
      throw;
    }
    throw InputError(key + ": " + message);
  }
}

// The residual of the equations of motion at rest at q: r = ID(q, 0, 0) - S tau(0, q, 0) (the
// generalised forces not balanced), for the equilibrium start.
Eigen::VectorXd staticResidual(const Model& model, Workspace& workspace, Controller* controller,
                               const Eigen::VectorXd& q) {
  const int n = model.coordinateCount();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  inverseDynamics(model, workspace, q, zero, zero);
  Eigen::VectorXd residual = workspace.generalized_forces;
  if (controller != nullptr) {
    Eigen::VectorXd torques(model.linkCount());
    controller->jointTorques(0.0, q, zero, torques);
    for (int i = 0; i < model.linkCount(); ++i) {
      residual(model.jointIndices()[static_cast<std::size_t>(i)]) -= torques(i);
    }
  }
  return residual;
}

// The static equilibrium nearest the start under gravity and the controller: every coordinate
// with a controller; the deflections alone with the joints prescribed (held at the command's start
// angles). Newton's method on the residual with a finite-difference Jacobian.
Eigen::VectorXd equilibriumStart(const Model& model, Controller* controller,
                                 const Eigen::VectorXd& start, const std::string& source) {
  Workspace workspace(model);
  std::vector<int> unknowns;
  for (const LinkModel& link : model.links()) {
    for (int j = controller != nullptr ? 0 : 1; j <= link.modes; ++j) {
      unknowns.push_back(link.coordinate_offset + j);
    }
  }
  const auto count = static_cast<Eigen::Index>(unknowns.size());
  Eigen::VectorXd q = start;
  // The scale of the forces: gravity's on the arm as it starts (or 1 without gravity).
  const double scale = std::max(1.0, staticResidual(model, workspace, controller, start).norm());
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::VectorXd residual = staticResidual(model, workspace, controller, q);
    Eigen::VectorXd reduced(count);
    for (Eigen::Index r = 0; r < count; ++r) {
      reduced(r) = residual(unknowns[static_cast<std::size_t>(r)]);
    }
    if (reduced.norm() <= 1e-13 * scale) {
      return q;
    }
    Eigen::MatrixXd jacobian(count, count);
    for (Eigen::Index c = 0; c < count; ++c) {
      const int k = unknowns[static_cast<std::size_t>(c)];
      const double h = 1e-7 * std::max(1e-3, std::abs(q(k)));
      Eigen::VectorXd plus = q, minus = q;
      plus(k) += h;
      minus(k) -= h;
      const Eigen::VectorXd difference = (staticResidual(model, workspace, controller, plus) -
                                          staticResidual(model, workspace, controller, minus)) /
                                         (2.0 * h);
      for (Eigen::Index r = 0; r < count; ++r) {
        jacobian(r, c) = difference(unknowns[static_cast<std::size_t>(r)]);
      }
    }
    const Eigen::VectorXd step = jacobian.fullPivLu().solve(reduced);
    for (Eigen::Index r = 0; r < count; ++r) {
      q(unknowns[static_cast<std::size_t>(r)]) -= step(r);
    }
    if (!q.allFinite()) {
      break;
    }
  }
  throw InputError(source +
                   ": initial.equilibrium: no static equilibrium found near the start (the "
                   "controller does not hold the arm against gravity there?)");
}

}  // namespace

namespace {

// The largest turning rate a command asks of each link's base frame over a run of `duration`,
// sampled at 200 instants (the end included, where a spin-up keeps its final rate).
Eigen::VectorXd commandedLinkRates(const Command& command, double duration) {
  const Eigen::Index links = command.jointCount();
  Eigen::VectorXd angles(links), rates(links), accelerations(links);
  Eigen::VectorXd largest = Eigen::VectorXd::Zero(links);
  constexpr int kSamples = 200;
  for (int k = 0; k <= kSamples; ++k) {
    command.evaluate(duration * k / kSamples, angles, rates, accelerations);
    double link_rate = 0.0;
    for (Eigen::Index i = 0; i < links; ++i) {
      link_rate += rates(i);
      largest(i) = std::max(largest(i), std::abs(link_rate));
    }
  }
  return largest;
}

// The scenario's model: the one its loader built to check it, while the arm is unchanged.
Model scenarioModel(const Scenario& scenario) {
  return scenario.checked_model && scenario.checked_model->parameters() == scenario.arm
             ? *scenario.checked_model
             : Model::build(scenario.arm);
}

}  // namespace

RunPlan::RunPlan(const Scenario& scenario, const ControllerFactory& controller)
    : source_(scenario.source),
      model_(scenarioModel(scenario)),
      settings_(scenario.simulation),
      settling_tolerance_(scenario.metrics.settling_tolerance) {
  prepare(scenario);
  analyseStart(scenario);
  unshaped_ = unshapedCommand(scenario);
  command_ = shapeCommand(scenario, unshaped_, start_, shaper_);
  buildController(scenario, controller);
  finishStart(scenario);
  warnings_ = scenario.warnings;
  const std::vector<std::string> found = planWarnings(scenario, model_, settings_, start_);
  warnings_.insert(warnings_.end(), found.begin(), found.end());
  if (has_trajectory_ && settings_.duration < command_->restTime() - 1e-9) {
    // The residual vibration and the tracking of the last parts are then not measured.
    std::ostringstream text;
    text << std::setprecision(4) << "simulation.duration: the run ends at " << settings_.duration
         << " s, before the command comes to rest at " << command_->restTime()
         << " s: what the motion leaves behind is not measured (give a longer duration, or none "
            "for the command's length plus "
         << kSettlingTime << " s)";
    warnings_.push_back(text.str());
  }
}

RunPlan::RunPlan(const Scenario& scenario, const RunPlan& experiment, HeldInputs held)
    : source_(scenario.source),
      model_(scenarioModel(scenario)),
      settings_(scenario.simulation),
      settling_tolerance_(scenario.metrics.settling_tolerance) {
  prepare(scenario);
  if (model_.coordinateCount() != experiment.model_.coordinateCount() ||
      prescribed_ != experiment.prescribed_) {
    throw std::invalid_argument("RunPlan: the experiment's arm has other coordinates or law");
  }
  unshaped_ = experiment.unshaped_;
  command_ = experiment.command_;
  shaper_ = experiment.shaper_;
  if (held == HeldInputs::kCommandAndController) {
    controller_ = experiment.controller_;
    start_ = experiment.start_;
  } else {
    analyseStart(scenario);
    buildController(scenario, {});
  }
  finishStart(scenario);
}

void RunPlan::prepare(const Scenario& scenario) {
  if (settings_.duration <= 0.0 && !scenario.trajectory) {
    throw InputError(scenario.source +
                     ": simulation.duration: expected a positive duration in s (without a "
                     "trajectory there is no command whose length could set it), got nothing");
  }
  initialState(scenario, model_, q0_, v0_);
  has_trajectory_ = scenario.trajectory.has_value();
  if (has_trajectory_) {
    for (const trajectory::SegmentSpec& segment : scenario.trajectory->segments) {
      segment_types_.emplace_back(nameOf(trajectory::kSegmentTypeNames, segment.type));
    }
  }
  prescribed_ = scenario.control && scenario.control->law == ControlLaw::kPrescribed;
  implausible_inputs_ = scenario.implausible_inputs;
  if (scenario.control) {
    torque_limit_ = scenario.control->torque_limit;
  }
}

void RunPlan::analyseStart(const Scenario& scenario) {
  if (scenario.control && !prescribed_) {
    // The start, once: the law's linear feedback (an LQR gain designed here) and its modes.
    start_.arm = &model_;
    start_.hub_angles = scenario.initial.theta;
    start_.law = linearLaw(model_, *scenario.control, start_.hub_angles);
    Workspace workspace(model_);
    start_.modes = feedbackModes(model_, workspace, start_.hub_angles, start_.law.feedback);
  }
}

void RunPlan::buildController(const Scenario& scenario, const ControllerFactory& factory) {
  if (factory) {
    own_controller_ = factory(model_, *command_);
  } else if (!scenario.control) {
    own_controller_ = std::make_unique<ZeroTorque>(model_);
  } else if (!prescribed_) {
    own_controller_ = makeController(model_, *scenario.control, *command_, start_.hub_angles,
                                     start_.law.lqr ? &*start_.law.lqr : nullptr);
  }
  controller_ = own_controller_.get();
}

void RunPlan::finishStart(const Scenario& scenario) {
  if (scenario.initial.equilibrium) {
    q0_ = equilibriumStart(model_, controller_, q0_, scenario.source);
  }
  if (settings_.duration <= 0.0) {
    // No duration given: the command's length and time to see what it leaves behind.
    settings_.duration = command_->restTime() + kSettlingTime;
    if (settings_.duration / settings_.output_step > kMaxOutputRows) {
      throw InputError(scenario.source +
                       ": simulation.output_step: expected at most 1e8 output rows over the "
                       "command's length plus the settling time");
    }
  }
}

SimulationOutcome RunPlan::simulate(SampleSink& sink) const {
  if (prescribed_) {
    return simulatePrescribed(model_, *command_, q0_, v0_, settings_, sink);
  }
  return flexarm::simulate(model_, *controller_, q0_, v0_, settings_, sink);
}

RunDescription RunPlan::description() const {
  RunDescription run;
  run.source = source_;
  run.model = &model_;
  run.settings = settings_;
  if (has_trajectory_) {
    run.command = command_.get();
    run.unshaped = unshaped_.get();
    run.controller = controller_;
    run.path = unshaped_->tipPath();  // the desired path: the unshaped command's
    run.settle_time = command_->restTime();
    run.shaper = shaper_;
    run.segment_types = segment_types_;
  }
  run.warnings = warnings_;
  run.settling_tolerance = settling_tolerance_;
  run.torque_limit = torque_limit_;
  run.implausible_inputs = implausible_inputs_;
  if (has_trajectory_) {
    run.commanded_link_rates = commandedLinkRates(*command_, settings_.duration);
  }
  return run;
}

double firstLinkModeHz(const RunPlan& plan) {
  const ModalAnalysis& modes = plan.start().modes;
  const std::vector<std::size_t> links = modes.linkModes();
  return links.empty() ? std::numeric_limits<double>::quiet_NaN()
                       : modes.modes[links.front()].frequency_hz;
}

}  // namespace flexarm
