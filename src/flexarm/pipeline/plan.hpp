#pragma once
// The first stage of a run: from a scenario to the pieces the simulation needs, each built once.
//   scenario -> model, initial state -> command (the path's inverse kinematics, shaped) ->
//   controller -> (simulate into pipeline/derive.hpp's RunRecorder)

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "flexarm/command/command.hpp"
#include "flexarm/control/controller.hpp"
#include "flexarm/io/scenario.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/pipeline/derive.hpp"
#include "flexarm/pipeline/result.hpp"

namespace flexarm {

/// Everything one run of a scenario simulates. Built in place and never moved: the controller
/// refers to the model and the command.
class RunPlan {
 public:
  /// Builds the model, the initial state, the command and the controller. Throws
  /// flexarm::InputError naming the scenario and the key for anything the scenario loader could
  /// not check on its own (a shaper's `auto` frequency without an oscillatory mode, say).
  explicit RunPlan(const Scenario& scenario);
  RunPlan(const RunPlan&) = delete;
  RunPlan& operator=(const RunPlan&) = delete;

  std::string source;  // the scenario file, for messages
  Model model;
  Eigen::VectorXd q0, v0;
  SimulationSettings settings;
  /// With a trajectory: the hub-angle command of its path, shaped (else null).
  std::unique_ptr<TrajectoryCommand> trajectory_command;
  /// Without a trajectory: the initial hub angles, held.
  std::unique_ptr<HoldCommand> hold_command;
  std::unique_ptr<Controller> controller;
  ShaperFigures shaper;
  std::vector<std::string> segment_types;  // per trajectory segment ("arc", "line", ...)

  /// What the RunRecorder needs to know of this run.
  [[nodiscard]] RunDescription description() const;
};

}  // namespace flexarm
