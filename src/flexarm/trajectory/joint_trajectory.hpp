#pragma once
// A joint-space trajectory: the hub angles from a start configuration through segments, each a
// move to target angles under a timing law (rest to rest, as the tip segments), or a spin-up of
// the hub rates to target rates. After the last segment the joints hold their angles, or, after a
// spin-up, keep turning at its rates.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "flexarm/trajectory/spec.hpp"
#include "flexarm/trajectory/timing.hpp"

namespace flexarm::trajectory {

class JointTrajectory {
 public:
  /// Validates the segments (all of type joint or spin_up; a joint move starts at rest) and
  /// precomputes them. Throws flexarm::InputError naming "KEY_PATH.segments[k]...".
  JointTrajectory(Eigen::VectorXd start, const std::vector<SegmentSpec>& segments,
                  const std::string& key_path = "trajectory");

  /// theta, theta' and theta'' (each of size jointCount()) at time t, s. Before 0 the joints rest
  /// at the start. Does not allocate.
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> theta, Eigen::Ref<Eigen::VectorXd> rate,
                Eigen::Ref<Eigen::VectorXd> acceleration) const;

  [[nodiscard]] int jointCount() const { return static_cast<int>(start_.size()); }
  [[nodiscard]] double duration() const { return segment_times_.back(); }
  /// 0, the end of each segment, ..., duration().
  [[nodiscard]] const std::vector<double>& segmentTimes() const { return segment_times_; }
  /// Every time at which theta'' jumps (segment ends, the switches of bang-bang and trapezoidal
  /// timing), ascending.
  [[nodiscard]] const std::vector<double>& breakpoints() const { return breakpoints_; }
  [[nodiscard]] const Eigen::VectorXd& startConfiguration() const { return start_; }
  /// The angles at the end of the last segment.
  [[nodiscard]] Eigen::VectorXd finalConfiguration() const;

 private:
  struct Segment {
    SegmentType type = SegmentType::kJoint;
    double begin = 0.0;
    double duration = 0.0;
    Eigen::VectorXd from;        // angles at its start
    Eigen::VectorXd change;      // joint: target - from
    Eigen::VectorXd start_rate;  // spin_up: the rates at its start
    Eigen::VectorXd end_rate;    // spin_up: the target rates (0 for a joint move)
    SegmentTiming timing{TimingLaw::kBangBang, 1.0, 1.0};  // joint: of a unit length
  };
  // theta, theta', theta'' of segment k at local time tau (0 <= tau; beyond its end the rest or
  // steady turning that follows it).
  void evaluateSegment(const Segment& segment, double tau, Eigen::Ref<Eigen::VectorXd> theta,
                       Eigen::Ref<Eigen::VectorXd> rate,
                       Eigen::Ref<Eigen::VectorXd> acceleration) const;
  Eigen::VectorXd start_;
  std::vector<Segment> segments_;
  std::vector<double> segment_times_;
  std::vector<double> breakpoints_;
};

}  // namespace flexarm::trajectory
