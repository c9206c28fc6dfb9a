#include "flexarm/cli/process_memory.hpp"

#include <link.h>
#include <malloc.h>
#include <sys/mman.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <thread>
#include <utility>

namespace flexarm::cli {

namespace {

constexpr std::uintptr_t kPage = 4096;

// A run of study 2 touches some 460 KiB of heap (the scenario's tables, the CSV blocks in flight,
// CVODE's and the workspaces' arrays); a longer run or more links, a little more.
constexpr std::size_t kHeapBytes = std::size_t{768} << 10;
// Above the heap kept, so that the block below is carved from the heap and not mapped apart.
constexpr int kMmapThreshold = 1 << 20;
// Freed memory at the top of the heap is given back only beyond this, so the populated pages stay.
constexpr int kTrimThreshold = 8 << 20;
// The main thread's stack in use at its deepest (yaml-cpp's recursive parser, CLI11) is ~80 KiB.
constexpr std::uintptr_t kStackBytes = std::uintptr_t{256} << 10;

void populate(std::uintptr_t begin, std::uintptr_t end, int advice) {
  begin &= ~(kPage - 1);
  end = (end + kPage - 1) & ~(kPage - 1);
  if (end > begin) {
    // NOLINTNEXTLINE(performance-no-int-to-ptr): the address range comes from the loader
    (void)madvise(reinterpret_cast<void*>(begin), end - begin, advice);
  }
}

// Sets malloc up to keep a heap and returns the range of a block of it, now free.
std::pair<std::uintptr_t, std::uintptr_t> reserveHeap() {
  (void)mallopt(M_MMAP_THRESHOLD, kMmapThreshold);
  (void)mallopt(M_TRIM_THRESHOLD, kTrimThreshold);
  void* block = std::malloc(kHeapBytes);  // NOLINT(cppcoreguidelines-no-malloc): glibc's heap
  if (block == nullptr) {
    return {0, 0};
  }
  const auto begin = reinterpret_cast<std::uintptr_t>(block);
  std::free(block);  // NOLINT(cppcoreguidelines-no-malloc): back to the top of the heap, kept
  // The block was the top of the heap (it did not fit below), so the heap ends at or past it.
  return {begin, begin + kHeapBytes};
}

// Populates the part of a thread's stack that is already mapped below `top`.
void populateStackBelow(std::uintptr_t top) {
  // The stack's mapping reaches some way below the current frame (132 KiB at first, on Linux) and
  // grows page by page on faults beyond. Populate what it already maps, found by bisection with
  // mincore(), which fails with ENOMEM on a range that is not wholly mapped.
  constexpr std::size_t kMost = kStackBytes / kPage;
  std::array<unsigned char, kMost> residency{};
  std::size_t mapped = 0;  // pages below `top` known to be mapped
  std::size_t unmapped = kMost + 1;
  while (unmapped - mapped > 1) {
    const std::size_t pages = (mapped + unmapped) / 2;
    // NOLINTNEXTLINE(performance-no-int-to-ptr): an address on the caller's stack
    if (mincore(reinterpret_cast<void*>(top - pages * kPage), pages * kPage, residency.data()) ==
        0) {
      mapped = pages;
    } else {
      unmapped = pages;
    }
  }
  populate(top - mapped * kPage, top, MADV_POPULATE_WRITE);
}

int populateExecutable(dl_phdr_info* info, std::size_t /*size*/, void* /*data*/) {
  // NOLINTNEXTLINE(cppcoreguidelines-pro-bounds-pointer-arithmetic): the loader's header array
  const auto headers = std::span(info->dlpi_phdr, info->dlpi_phnum);
  // The part of the writable segment made read-only after relocation (.data.rel.ro, the GOT)
  // cannot be populated for writing: madvise would refuse the whole range.
  std::uintptr_t relro_end = 0;
  for (const ElfW(Phdr) & header : headers) {
    if (header.p_type == PT_GNU_RELRO) {
      relro_end = (info->dlpi_addr + header.p_vaddr + header.p_memsz + kPage - 1) & ~(kPage - 1);
    }
  }
  for (const ElfW(Phdr) & header : headers) {
    if (header.p_type != PT_LOAD) {
      continue;
    }
    std::uintptr_t begin = info->dlpi_addr + header.p_vaddr;
    const std::uintptr_t end = begin + header.p_memsz;
    if ((header.p_flags & PF_W) == 0) {
      populate(begin, end, MADV_POPULATE_READ);
      continue;
    }
    // Writable segments (data, bss) are copied on write: populating them for writing saves the
    // copy's fault as well.
    if (relro_end > begin && relro_end < end) {
      populate(begin, relro_end, MADV_POPULATE_READ);
      begin = relro_end;
    }
    populate(begin, end, MADV_POPULATE_WRITE);
  }
  return 1;  // the first object listed is the executable itself; the shared libraries are left
}

}  // namespace

std::thread prefaultProcessMemory() {
  const auto heap = reserveHeap();
  const int marker = 0;
  const std::uintptr_t stack_top = reinterpret_cast<std::uintptr_t>(&marker) & ~(kPage - 1);
  // Populating is left to a thread of its own: the pages it has not reached yet when the caller
  // touches them fault as they would have, and the rest are ready.
  return std::thread([heap, stack_top] {
    populate(heap.first, heap.second, MADV_POPULATE_WRITE);
    populateStackBelow(stack_top);
    (void)dl_iterate_phdr(populateExecutable, nullptr);
  });
}

}  // namespace flexarm::cli
