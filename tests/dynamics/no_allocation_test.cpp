// The dynamics algorithms allocate nothing per evaluation: this executable links the counting
// allocator of tests/support/counting_allocator.hpp (operator new and delete and, on glibc, malloc
// and its relatives, which Eigen calls directly) and counts what each algorithm allocates after its
// Workspace is built.
#include <gtest/gtest.h>

#include "flexarm/dynamics/dynamics.hpp"
#include "support/counting_allocator.hpp"
#include "support/test_arms.hpp"

namespace {

// Results are written here so that the optimiser keeps the work (and its allocations).
volatile double sink = 0.0;
int* volatile pointer_sink = nullptr;

}  // namespace

namespace flexarm {
namespace {

using Eigen::VectorXd;
using testing::allocationsOf;

TEST(CountingAllocator, SeesOperatorNewAndEigenHeapMatrices) {
  // The counter itself works: a new-expression and a dynamic Eigen vector are both seen.
  EXPECT_GE(allocationsOf([] {
              pointer_sink = new int(3);
              delete pointer_sink;
            }),
            1);
  if (testing::countsMalloc()) {
    EXPECT_GE(allocationsOf([] {
                VectorXd x = VectorXd::Constant(64, sink + 1.0);
                sink = x.sum();
              }),
              1);
  }
}

ArmParameters longChain(int links) {
  ArmParameters arm;
  for (int i = 0; i < links; ++i) {
    arm.links.push_back({.length = 0.3 + 0.01 * i,
                         .mass_per_length = 0.8,
                         .flexural_rigidity = 9.0,
                         .modes = 2,
                         .hub_inertia = 0.002});
  }
  arm.payload = {.mass = 0.1, .inertia = 0.0004};
  arm.gravity = 9.81;
  return arm;
}

ArmParameters manyModes() {
  // The largest link the workspace's fixed capacity admits, next to a rigid one.
  ArmParameters arm = testing::irregularArm(kMaxModesPerLink, 0);
  return arm;
}

class NoAllocation : public ::testing::TestWithParam<int> {
 protected:
  static ArmParameters arm(int which) {
    switch (which) {
      case 0:
        return testing::paperArm(2);
      case 1:
        return testing::irregularArm(2, 3);
      case 2:
        return testing::mixedChainArm();
      case 3:
        return longChain(16);
      case 4:
        return manyModes();
      case 5:
        return testing::loadedArm(true);  // tip masses, clamped-mass modes, foreshortening
      default: {
        ArmParameters stiffened = manyModes();  // the largest tensors P and Q
        stiffened.geometric_stiffening = true;
        return stiffened;
      }
    }
  }
};

TEST_P(NoAllocation, DynamicsAlgorithmsAllocateNothingPerEvaluation) {
  const Model model = Model::build(arm(GetParam()));
  Workspace ws(model);
  const int n = model.coordinateCount();
  VectorXd q = VectorXd::LinSpaced(n, -0.7, 0.9) * 0.01;
  VectorXd v = VectorXd::LinSpaced(n, 0.5, -0.3);
  VectorXd a = VectorXd::LinSpaced(n, -1.0, 2.0);
  VectorXd forces = VectorXd::LinSpaced(n, 0.2, -0.1);
  VectorXd elastic(n);
  VectorXd deflections(model.linkCount());
  for (int i : model.jointIndices()) {
    q(i) = 0.3 + 0.1 * i;
  }
  EXPECT_EQ(allocationsOf([&] { forwardDynamics(model, ws, q, v, forces); }), 0);
  EXPECT_EQ(allocationsOf([&] { massMatrix(model, ws, q); }), 0);
  EXPECT_EQ(allocationsOf([&] { velocityProducts(model, ws, q, v); }), 0);
  EXPECT_EQ(allocationsOf([&] { gravityForces(model, ws, q); }), 0);
  EXPECT_EQ(allocationsOf([&] { inverseDynamics(model, ws, q, v, a); }), 0);
  EXPECT_EQ(allocationsOf([&] { elasticForces(model, q, v, elastic); }), 0);
  EXPECT_EQ(allocationsOf([&] {
              sink = kineticEnergy(model, ws, q, v) + elasticEnergy(model, q) +
                     gravityEnergy(model, ws, q);
            }),
            0);
  EXPECT_EQ(allocationsOf([&] {
              tipJacobian(model, ws, q);
              tipDeflections(model, q, deflections);
              sink = tipPosition(model, ws, q).x();
            }),
            0);
  // And the results are the dynamics': the forward dynamics inverts the inverse dynamics, to the
  // round-off of the largest term (the strain forces of the stiff high modes).
  forwardDynamics(model, ws, q, v, forces);
  const VectorXd accelerations = ws.accelerations;
  inverseDynamics(model, ws, q, v, accelerations);
  elasticForces(model, q, v, elastic);
  EXPECT_LT((ws.generalized_forces - forces).norm(), 1e-12 * (forces.norm() + elastic.norm()));
}

INSTANTIATE_TEST_SUITE_P(Arms, NoAllocation, ::testing::Values(0, 1, 2, 3, 4, 5, 6));

}  // namespace
}  // namespace flexarm
