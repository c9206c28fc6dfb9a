// The evaluation functions run inside the simulator's right-hand side and must not allocate. This
// executable links the counting allocator of tests/support/counting_allocator.hpp, which counts
// operator new and, on glibc, malloc, calloc and realloc (Eigen's dynamic matrices take their
// memory from malloc directly), while the evaluations run.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flexarm/trajectory/path_inverse_kinematics.hpp"
#include "support/counting_allocator.hpp"

namespace flexarm::trajectory {
namespace {

using flexarm::testing::allocationsOf;

// Written so that the optimiser keeps the work.
volatile double sink = 0.0;

TEST(CountingAllocator, SeesEigenHeapVectors) {
  if (!flexarm::testing::countsMalloc()) {
    GTEST_SKIP() << "malloc is not counted here (AddressSanitizer or not glibc)";
  }
  EXPECT_GE(allocationsOf([] {
              const Eigen::VectorXd x = Eigen::VectorXd::Constant(64, sink + 1.0);
              sink = x.sum();
            }),
            1);
}

TEST(Evaluation, OfTheTipPathAndItsInverseKinematicsAllocatesNothing) {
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
    const long allocations = allocationsOf([&] {
      for (int j = 0; j <= 400; ++j) {
        const double t = 4.0 * j / 400.0 - 0.2;  // before, along and after the path
        const TipSample tip = reference.trajectory().at(t);
        reference.evaluate(t, theta, rate, acceleration);
        checksum += tip.position.x() + theta.sum() + rate.sum() + acceleration.sum();
      }
    });
    EXPECT_EQ(allocations, 0) << lengths.size() << " links";
    EXPECT_TRUE(std::isfinite(checksum));
  }
}

}  // namespace
}  // namespace flexarm::trajectory
