#pragma once
// One way to run independent jobs on several threads: studies run their scenarios, sweeps their
// runs, with it. Each job must own everything it writes (its model, workspace and outputs).

#include <cstddef>
#include <functional>

namespace flexarm {

/// The threads to use for `jobs` jobs when `requested` were asked for (0: one per core), at
/// least 1 and never more than the jobs.
unsigned threadCount(unsigned requested, std::size_t jobs);

/// Calls body(k) once for every k in [0, count), on threadCount(threads, count) threads, each
/// thread taking the next index as it finishes one. Returns when every call has returned. An
/// exception escaping `body` ends that thread's work; the first one is rethrown here after all
/// threads have joined (bodies that must not stop the others catch their own).
void parallelFor(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& body);

}  // namespace flexarm
