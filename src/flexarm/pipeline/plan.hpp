#pragma once
// The first stage of a run: from a scenario to the pieces the simulation needs, each built once.
//   scenario -> model, initial state -> command (a tip path's inverse kinematics or joint moves,
//   shaped) -> controller (or prescribed joints) -> (simulate into pipeline/derive.hpp's
//   RunRecorder)

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "flexarm/command/commands.hpp"
#include "flexarm/command/shaped_command.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/pipeline/derive.hpp"
#include "flexarm/pipeline/result.hpp"

namespace flexarm {

/// Everything one run of a scenario simulates. Built in place and never moved: the controller
/// refers to the model and the command.
/// The settling time a run gets after its command comes to rest when the scenario gives no
/// simulation.duration, s (long enough to see a residual vibration of 1 Hz or more twice).
inline constexpr double kSettlingTime = 2.0;

class RunPlan {
 public:
  /// Builds the model, the command, the controller and the initial state. Throws
  /// flexarm::InputError naming the scenario and the key for anything the scenario loader could
  /// not check on its own (a shaper's `auto` frequency without an oscillatory mode, an equilibrium
  /// that cannot be found, say).
  explicit RunPlan(const Scenario& scenario);
  RunPlan(const RunPlan&) = delete;
  RunPlan& operator=(const RunPlan&) = delete;

  /// Simulates the plan into `sink` (with the controller, or the joints prescribed).
  SimulationOutcome simulate(SampleSink& sink) const;

  std::string source;  // the scenario file, for messages
  Model model;
  Eigen::VectorXd q0, v0;
  SimulationSettings settings;
  double settling_tolerance = 1e-3;  // m, metrics.settling_tolerance
  /// The unshaped command: the trajectory's (a tip path or joint moves), or the held angles.
  std::shared_ptr<const Command> unshaped;
  /// The command the joints follow: `unshaped`, or it shaped.
  std::shared_ptr<const Command> command;
  /// The torque law (null when the joints are prescribed).
  std::unique_ptr<Controller> controller;
  bool prescribed = false;
  bool has_trajectory = false;
  ShaperFigures shaper;
  std::vector<std::string> segment_types;  // per trajectory segment ("arc", "line", ...)
  /// The scenario's warnings and the plan's own (a shaper frequency far from every closed-loop
  /// mode, a loop faster than the output step shows): the run adds its findings after them.
  std::vector<std::string> warnings;

  /// What the RunRecorder needs to know of this run.
  [[nodiscard]] RunDescription description() const;
};

}  // namespace flexarm
