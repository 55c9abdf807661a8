#include "worker_priority.h"

#include <QCoreApplication>
#include <QThreadPool>

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace tfs::gui {

void lowerThreadPriority() {
#if defined(__linux__)
    // On Linux the nice value belongs to the thread and the threads it starts inherit it; thread
    // pool threads keep it, which is what we want since they only ever run background work.
    // (SCHED_BATCH was tried: it made the GUI thread's longest stalls worse, not better.)
    constexpr int kNice = 10;
    const auto tid = static_cast<pid_t>(syscall(SYS_gettid));
    if (getpriority(PRIO_PROCESS, id_t(tid)) < kNice)
        (void)setpriority(PRIO_PROCESS, id_t(tid), kNice);
#endif
}

QThreadPool* backgroundPool() {
    static QThreadPool* pool = new QThreadPool(QCoreApplication::instance());
    return pool;
}

}  // namespace tfs::gui
