#include "tfs/core/parallel.h"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace tfs {

namespace {

// One parallelFor call. Every index is claimed exactly once and counted done exactly once (run,
// or passed over after a failure), so the caller may return as soon as all are done: a helper
// that picks the job up later finds nothing left to claim and never touches `body`.
struct Job {
    const std::function<void(int)>* body = nullptr;
    int count = 0;
    std::atomic<int> next{0};
    std::atomic<int> done{0};
    std::atomic<bool> failed{false};
    std::mutex mutex;  // guards error; with finished, wakes the caller
    std::condition_variable finished;
    std::exception_ptr error;

    void work() {
        for (;;) {
            const int i = next.fetch_add(1, std::memory_order_relaxed);
            if (i >= count) return;
            if (!failed.load(std::memory_order_relaxed)) {
                try {
                    (*body)(i);
                } catch (...) {
                    std::lock_guard lock(mutex);
                    if (!error) error = std::current_exception();
                    failed = true;
                }
            }
            if (done.fetch_add(1, std::memory_order_acq_rel) + 1 == count) {
                std::lock_guard lock(mutex);
                finished.notify_all();
            }
        }
    }
};

// Threads started once and kept: starting threads per call cost more than a cached render
// (about 2 ms) when the other core was busy. Deliberately never destroyed, so that no worker is
// joined during static destruction; the process ends them.
class Pool {
  public:
    // Offers the job to `helpers` workers, starting workers up to that many.
    void offer(const std::shared_ptr<Job>& job, int helpers) {
        std::lock_guard lock(mutex_);
        while (static_cast<int>(workers_.size()) < helpers)
            workers_.emplace_back([this] { run(); });
        for (int h = 0; h < helpers; ++h) queue_.push_back(job);
        wake_.notify_all();
    }

  private:
    void run() {
        for (;;) {
            std::shared_ptr<Job> job;
            {
                std::unique_lock lock(mutex_);
                wake_.wait(lock, [&] { return !queue_.empty(); });
                job = std::move(queue_.front());
                queue_.pop_front();
            }
            job->work();
        }
    }

    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::shared_ptr<Job>> queue_;
    std::vector<std::thread> workers_;
};

Pool& pool() {
    static Pool* p = new Pool;  // see Pool: never destroyed
    return *p;
}

}  // namespace

int resolveThreads(int requested) {
    if (requested > 0) return requested;
    const unsigned hw = std::thread::hardware_concurrency();
    return hw == 0 ? 1 : static_cast<int>(hw);
}

void parallelFor(int count, int threads, const std::function<void(int)>& body) {
    if (count <= 0) return;
    const int n = std::min(resolveThreads(threads), count);
    if (n == 1) {
        for (int i = 0; i < count; ++i) body(i);
        return;
    }
    auto job = std::make_shared<Job>();
    job->body = &body;
    job->count = count;
    pool().offer(job, n - 1);
    // The caller works too, so a nested call or a busy pool still finishes: at worst alone.
    job->work();
    {
        std::unique_lock lock(job->mutex);
        job->finished.wait(lock, [&] { return job->done.load() == count; });
    }
    if (job->error) std::rethrow_exception(job->error);
}

}  // namespace tfs
