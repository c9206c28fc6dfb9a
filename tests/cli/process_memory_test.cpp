// prefaultProcessMemory(): the memory a run touches afterwards costs (almost) no page faults. The
// faults are counted by the kernel (getrusage's minor faults), against a fresh mapping touched
// the same way, which must fault once per page.
#include "flexarm/cli/process_memory.hpp"

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <cstring>

namespace {

constexpr std::size_t kPage = 4096;
constexpr std::size_t kBytes = std::size_t{512} << 10;  // 128 pages

long minorFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

bool kernelPopulates() {
  void* probe = mmap(nullptr, kPage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  const bool supported = madvise(probe, kPage, MADV_POPULATE_WRITE) == 0;
  munmap(probe, kPage);
  return supported;
}

// Writes to every page of [memory, memory + bytes) and returns the page faults that took.
long faultsToTouch(volatile char* memory, std::size_t bytes) {
  const long before = minorFaults();
  for (std::size_t offset = 0; offset < bytes; offset += kPage) {
    memory[offset] = 1;
  }
  return minorFaults() - before;
}

TEST(ProcessMemory, HeapAllocatedAfterwardsIsAlreadyMapped) {
  if (!kernelPopulates()) {
    GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE (Linux < 5.14)";
  }
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's allocator serves malloc, not glibc's heap";
#endif
  // The yardstick: a fresh mapping faults once per page.
  void* fresh = mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(fresh, MAP_FAILED);
  EXPECT_GE(faultsToTouch(static_cast<char*>(fresh), kBytes), static_cast<long>(kBytes / kPage));
  munmap(fresh, kBytes);

  flexarm::cli::prefaultProcessMemory().join();
  // Allocated in pieces, as a run does (scenario tables, CSV blocks, workspaces).
  constexpr int kPieces = 16;
  char* pieces[kPieces];
  long faults = 0;
  for (char*& piece : pieces) {
    piece = static_cast<char*>(std::malloc(kBytes / kPieces));
    ASSERT_NE(piece, nullptr);
    faults += faultsToTouch(piece, kBytes / kPieces);
  }
  EXPECT_LE(faults, 4) << "of " << kBytes / kPage << " pages";
  for (char* piece : pieces) {
    std::free(piece);
  }
}

// Touches `bytes` of stack below the caller's frame.
[[gnu::noinline]] long faultsForStack(std::size_t bytes) {
  auto* frame = static_cast<volatile char*>(alloca(bytes));
  return faultsToTouch(frame, bytes);
}

TEST(ProcessMemory, StackBelowTheCallerIsAlreadyMapped) {
  if (!kernelPopulates()) {
    GTEST_SKIP() << "this kernel has no MADV_POPULATE_WRITE (Linux < 5.14)";
  }
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer poisons the frame in shadow memory, whose pages fault";
#endif
  flexarm::cli::prefaultProcessMemory().join();
  EXPECT_LE(faultsForStack(std::size_t{96} << 10), 2);
}

TEST(ProcessMemory, MallocStillServesLargeAndSmallBlocks) {
  flexarm::cli::prefaultProcessMemory().join();
  // Above the raised mmap threshold and far below it; written and read back whole.
  for (const std::size_t bytes : {std::size_t{16}, std::size_t{300} << 10, std::size_t{4} << 20}) {
    auto* block = static_cast<unsigned char*>(std::malloc(bytes));
    ASSERT_NE(block, nullptr);
    std::memset(block, 0xA5, bytes);
    std::size_t mismatches = 0;
    for (std::size_t k = 0; k < bytes; ++k) {
      mismatches += block[k] != 0xA5 ? 1 : 0;
    }
    EXPECT_EQ(mismatches, 0U) << bytes << " bytes";
    std::free(block);
  }
}

}  // namespace
