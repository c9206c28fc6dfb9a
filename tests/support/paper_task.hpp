#pragma once
// The paper's tip task (Section 5): a 180 degree arc about (0.75, 0) from (0.9, 0) in 2 s, then
// the straight line back in 1 s, for the paper's arm of two 0.5 m links.

#include "flexarm/trajectory/path_inverse_kinematics.hpp"

namespace flexarm::testing {

inline trajectory::PathInverseKinematics paperPath() {
  trajectory::TrajectorySpec spec;
  spec.start = {0.9, 0.0};
  trajectory::SegmentSpec arc;
  arc.type = trajectory::SegmentType::kArc;
  arc.center = {0.75, 0.0};
  arc.sweep_deg = 180.0;
  arc.duration = 2.0;
  trajectory::SegmentSpec line;
  line.type = trajectory::SegmentType::kLine;
  line.to = {0.9, 0.0};
  line.duration = 1.0;
  spec.segments = {arc, line};
  return trajectory::PathInverseKinematics(trajectory::Trajectory(spec),
                                           trajectory::RigidArm({0.5, 0.5}));
}

}  // namespace flexarm::testing
