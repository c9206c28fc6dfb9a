#pragma once
// Counts the heap allocations a piece of code makes. tests/support/counting_allocator.cpp
// replaces the global operator new and delete and, on glibc without AddressSanitizer, malloc,
// calloc, realloc and the aligned allocations (which Eigen's dynamic matrices call directly) with
// counting versions. The replacement applies to the whole executable that links it (the CMake
// object library flexarm_counting_allocator): an allocation test has an executable of its own.

namespace flexarm::testing {

/// Whether malloc and its relatives are counted besides operator new (false under
/// AddressSanitizer, which brings its own malloc, and off glibc).
bool countsMalloc();

/// Starts counting (from zero) / stops and returns the allocations counted since the start.
void startCountingAllocations();
long stopCountingAllocations();

/// The number of allocations `work` makes.
template <typename Work>
long allocationsOf(Work&& work) {
  startCountingAllocations();
  work();
  return stopCountingAllocations();
}

}  // namespace flexarm::testing
