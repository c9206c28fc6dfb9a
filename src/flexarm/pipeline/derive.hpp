#pragma once
// The stage after the simulation: one pass over its rows computes what is derived from the state
// (tip deflections, the tip, the command and the desired tip) and the figures of merit (peaks,
// tracking errors, residual vibration), and makes the Result.

#include <string>
#include <vector>

#include "flexarm/control/joint_command.hpp"
#include "flexarm/model/model.hpp"
#include "flexarm/pipeline/result.hpp"
#include "flexarm/simulate/simulator.hpp"
#include "flexarm/trajectory/trajectory.hpp"

namespace flexarm {

/// What the derivation needs to know of a run besides its rows.
struct RunDescription {
  std::string source;  // where the run came from, for messages
  const Model* model = nullptr;
  SimulationSettings settings;
  /// The command the controller followed, if it is to be recorded (theta_ref columns).
  const JointCommand* command = nullptr;
  /// The tip path it follows, if any: x_ref, y_ref, and the tracking and residual figures.
  const trajectory::Trajectory* path = nullptr;
  double settle_time = 0.0;  // when the command comes to rest (the residual is measured after)
  ShaperFigures shaper;
  std::vector<std::string> segment_types;  // per segment of the path
};

/// The Result of a finished simulation (its rows in `history`, which is emptied).
Result deriveResult(const RunDescription& run, StateHistory& history,
                    const SimulationOutcome& outcome);

}  // namespace flexarm
