#include "worker_priority.h"

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace tfs::gui {

void lowerThreadPriority() {
#if defined(__linux__)
    // On Linux the nice value belongs to the thread; thread pool threads keep it, which is what
    // we want since they only ever run background work.
    constexpr int kNice = 5;
    const auto tid = static_cast<id_t>(syscall(SYS_gettid));
    if (getpriority(PRIO_PROCESS, tid) < kNice) (void)setpriority(PRIO_PROCESS, tid, kNice);
#endif
}

}  // namespace tfs::gui
