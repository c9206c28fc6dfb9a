// The dynamics algorithms allocate nothing per evaluation: this executable replaces the global
// operator new and delete (and, on glibc, malloc and its relatives, which Eigen calls directly)
// with counting versions, and counts what each algorithm allocates after its Workspace is built.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "flexarm/dynamics/dynamics.hpp"
#include "support/test_arms.hpp"

// Replacing malloc is left out under AddressSanitizer, which brings its own malloc (mixing the two
// crashes at start-up): there only operator new is counted.
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define FLEXARM_COUNT_MALLOC 1
#else
#define FLEXARM_COUNT_MALLOC 0
#endif

namespace {

std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
// Results are written here so that the optimiser keeps the work (and its allocations).
volatile double sink = 0.0;
int* volatile pointer_sink = nullptr;

void noteAllocation() {
  if (counting.load(std::memory_order_relaxed)) {
    allocations.fetch_add(1, std::memory_order_relaxed);
  }
}

void* allocateOrThrow(std::size_t size) {
  noteAllocation();
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}

void* allocateAlignedOrThrow(std::size_t size, std::align_val_t alignment) {
  noteAllocation();
  const auto align = static_cast<std::size_t>(alignment);
  void* p = nullptr;
  if (posix_memalign(&p, align < sizeof(void*) ? sizeof(void*) : align, size == 0 ? 1 : size) !=
      0) {
    throw std::bad_alloc();
  }
  return p;
}

}  // namespace

// The replaceable global allocation functions ([new.delete]).
void* operator new(std::size_t size) {
  return allocateOrThrow(size);
}
void* operator new[](std::size_t size) {
  return allocateOrThrow(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocateOrThrow(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return operator new(size, std::nothrow);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  return allocateAlignedOrThrow(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return allocateAlignedOrThrow(size, alignment);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

#if FLEXARM_COUNT_MALLOC
// Eigen's dynamic matrices take their memory from malloc, not operator new: count it too. glibc
// supports replacing malloc in the executable and exports its own implementation as __libc_*.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) noexcept {
  noteAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  noteAllocation();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  noteAllocation();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  noteAllocation();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  noteAllocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  noteAllocation();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) {
    return 12;  // ENOMEM
  }
  *out = p;
  return 0;
}
void free(void* p) noexcept {
  __libc_free(p);
}
}
#endif

namespace flexarm {
namespace {

using Eigen::VectorXd;

// Counts the allocations made by `work`.
template <typename Work>
long allocationsOf(Work&& work) {
  allocations.store(0);
  counting.store(true);
  work();
  counting.store(false);
  return allocations.load();
}

TEST(CountingAllocator, SeesOperatorNewAndEigenHeapMatrices) {
  // The counter itself works: a new-expression and a dynamic Eigen vector are both seen.
  EXPECT_GE(allocationsOf([] {
              pointer_sink = new int(3);
              delete pointer_sink;
            }),
            1);
#if FLEXARM_COUNT_MALLOC
  EXPECT_GE(allocationsOf([] {
              VectorXd x = VectorXd::Constant(64, sink + 1.0);
              sink = x.sum();
            }),
            1);
#endif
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
