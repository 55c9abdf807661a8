#pragma once
// A minimal parallel-for: work items are claimed from an atomic counter by the caller and up to
// `threads` - 1 helpers from a process-wide pool of threads started once (0 = all hardware
// threads). Calls may nest and may come from several threads at once.
#include <functional>

namespace tfs {

/// Number of threads `requested` resolves to (0 -> std::thread::hardware_concurrency()).
int resolveThreads(int requested);

/// Calls body(i) for every i in [0, count) on up to `threads` threads (the caller's thread is one
/// of them). The first exception thrown by a body is rethrown after all workers stop.
void parallelFor(int count, int threads, const std::function<void(int)>& body);

}  // namespace tfs
