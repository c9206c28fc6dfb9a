// The evaluation functions run inside the simulator's right-hand side and must not allocate.
// This test binary counts every call of the global operator new while they run.

#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "flexarm/trajectory/path_inverse_kinematics.hpp"

namespace {
std::atomic<long> allocation_count{0};
}  // namespace

void* operator new(std::size_t size) {
  ++allocation_count;
  if (void* memory = std::malloc(size == 0 ? 1 : size)) {
    return memory;
  }
  throw std::bad_alloc();
}
void operator delete(void* memory) noexcept {
  std::free(memory);
}
void operator delete(void* memory, std::size_t) noexcept {
  std::free(memory);
}

namespace flexarm::trajectory {
namespace {

TEST(Evaluation, DoesNotAllocate) {
  SegmentSpec arc;
  arc.type = SegmentType::kArc;
  arc.center = {0.75, 0.0};
  arc.sweep_deg = 180.0;
  arc.duration = 2.0;
  SegmentSpec bspline;
  bspline.type = SegmentType::kBspline;
  bspline.degree = 3;
  bspline.control_points = {{0.6, 0.0}, {0.5, -0.2}, {0.7, -0.3}, {0.8, -0.1}, {0.9, 0.0}};
  bspline.duration = 1.5;
  bspline.timing = TimingLaw::kQuintic;
  const TrajectorySpec spec{{0.9, 0.0}, Elbow::kUp, {arc, bspline}};
  for (const auto& lengths :
       {std::vector<double>{0.5, 0.5}, std::vector<double>{0.4, 0.35, 0.25}}) {
    const PathInverseKinematics reference{Trajectory(spec), RigidArm(lengths)};
    const auto n = static_cast<Eigen::Index>(lengths.size());
    Eigen::VectorXd theta(n);
    Eigen::VectorXd rate(n);
    Eigen::VectorXd acceleration(n);
    double checksum = 0.0;
    const long before = allocation_count.load();
    for (int j = 0; j <= 400; ++j) {
      const double t = 4.0 * j / 400.0 - 0.2;
      const TipSample tip = reference.trajectory().at(t);
      reference.evaluate(t, theta, rate, acceleration);
      checksum += tip.position.x() + theta.sum() + rate.sum() + acceleration.sum();
    }
    EXPECT_EQ(allocation_count.load() - before, 0);
    EXPECT_TRUE(std::isfinite(checksum));
  }
}

}  // namespace
}  // namespace flexarm::trajectory
