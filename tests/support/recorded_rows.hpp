#pragma once
// A sample sink that keeps every output row in memory, for tests that inspect a whole run.

#include <Eigen/Core>
#include <vector>

#include "flexarm/simulate/simulator.hpp"

namespace flexarm::testing {

class RecordedRows final : public SampleSink {
 public:
  void record(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
              const Eigen::VectorXd& torques) override {
    times.push_back(t);
    positions.push_back(q);
    velocities.push_back(v);
    torque.push_back(torques);
  }
  std::vector<double> times;
  std::vector<Eigen::VectorXd> positions, velocities, torque;
};

}  // namespace flexarm::testing
