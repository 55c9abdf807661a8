// parallelFor over the persistent pool: every index once, nested and concurrent calls finish,
// the first exception reaches the caller and the pool still works after it.
#include "tfs/core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace tfs {
namespace {

TEST(ParallelFor, CallsEveryIndexOnce) {
    for (int threads : {1, 2, 3, 8}) {
        std::vector<std::atomic<int>> hits(1000);
        parallelFor(1000, threads, [&](int i) { hits[i].fetch_add(1); });
        for (int i = 0; i < 1000; ++i) ASSERT_EQ(hits[i].load(), 1) << i << ", " << threads;
    }
}

TEST(ParallelFor, UsesSeveralThreadsWhenAsked) {
    std::atomic<int> inside{0}, peak{0};
    parallelFor(64, 4, [&](int) {
        const int now = inside.fetch_add(1) + 1;
        int seen = peak.load();
        while (now > seen && !peak.compare_exchange_weak(seen, now)) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        inside.fetch_sub(1);
    });
    EXPECT_GE(peak.load(), 2);
    EXPECT_LE(peak.load(), 4);
}

TEST(ParallelFor, NestedCallsFinish) {
    std::atomic<int> sum{0};
    parallelFor(8, 2,
                [&](int i) { parallelFor(50, 2, [&](int j) { sum.fetch_add(i * 50 + j); }); });
    EXPECT_EQ(sum.load(), 400 * 399 / 2);
}

TEST(ParallelFor, ConcurrentCallersEachGetTheirWork) {
    std::vector<long long> sums(4, 0);
    std::vector<std::thread> callers;
    for (int c = 0; c < 4; ++c)
        callers.emplace_back([&, c] {
            for (int round = 0; round < 20; ++round) {
                std::atomic<long long> s{0};
                parallelFor(100, 2, [&](int i) { s.fetch_add(i + c); });
                sums[c] += s.load();
            }
        });
    for (auto& t : callers) t.join();
    for (int c = 0; c < 4; ++c) EXPECT_EQ(sums[c], 20LL * (4950 + 100 * c));
}

TEST(ParallelFor, RethrowsTheFirstExceptionAndKeepsWorking) {
    std::atomic<int> ran{0};
    EXPECT_THROW(parallelFor(100, 2,
                             [&](int i) {
                                 ran.fetch_add(1);
                                 if (i == 10) throw std::runtime_error("item 10");
                             }),
                 std::runtime_error);
    EXPECT_GE(ran.load(), 1);
    std::atomic<int> after{0};
    parallelFor(100, 2, [&](int) { after.fetch_add(1); });
    EXPECT_EQ(after.load(), 100);
}

}  // namespace
}  // namespace tfs
