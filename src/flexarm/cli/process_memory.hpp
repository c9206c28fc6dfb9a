#pragma once
// Page tables set up in bulk before the work starts.

#include <thread>

namespace flexarm::cli {

/// Maps, in a few system calls, the memory a run is about to touch page by page: the executable's
/// own segments, the top of the main thread's stack and a heap of a few hundred KiB kept by malloc
/// once freed. On the virtual machines this project is measured on a page fault costs about 11 us
/// while a page populated by madvise(MADV_POPULATE_*) costs under 1 us, and a `flexarm run` of
/// study 2 otherwise takes some 250 faults (docs/performance.md, "The process"). Best effort: on a
/// kernel without MADV_POPULATE_* (before Linux 5.14) nothing changes but the malloc settings.
/// The malloc settings are made at once; the populating is done by the thread returned (which the
/// caller joins, or detaches to go on meanwhile: populating the heap alone takes 0.1-0.4 ms).
std::thread prefaultProcessMemory();

}  // namespace flexarm::cli
