#pragma once
// A minimal parallel-for: work items are claimed from an atomic counter by `threads` workers.
// No global pool: callers choose the thread count (0 = all hardware threads).
#include <functional>

namespace tfs {

/// Number of threads `requested` resolves to (0 -> std::thread::hardware_concurrency()).
int resolveThreads(int requested);

/// Calls body(i) for every i in [0, count) on up to `threads` threads (the caller's thread is one
/// of them). The first exception thrown by a body is rethrown after all workers stop.
void parallelFor(int count, int threads, const std::function<void(int)>& body);

}  // namespace tfs
