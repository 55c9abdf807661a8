#include "tfs/optimize/evaluator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

#include "tfs/core/error.h"

namespace tfs {
namespace {

Problem countingProblem(std::atomic<int>& calls) {
    Problem p;
    p.bounds = {{0.0, 0.0}, {1.0, 1.0}};
    p.energy = [&calls](std::span<const double> g, int) {
        ++calls;
        return g[0] + 10.0 * g[1];
    };
    return p;
}

TEST(Evaluator, EnergiesInOrderAndDuplicatesEvaluatedOnce) {
    std::atomic<int> calls{0};
    const Problem p = countingProblem(calls);
    Evaluator ev(p, 2);
    const auto e = ev.evaluate({{0.1, 0.2}, {0.3, 0.0}, {0.1, 0.2}, {0.1, 0.2}});
    ASSERT_EQ(e.size(), 4u);
    EXPECT_DOUBLE_EQ(e[0], 2.1);
    EXPECT_DOUBLE_EQ(e[1], 0.3);
    EXPECT_DOUBLE_EQ(e[2], 2.1);
    EXPECT_DOUBLE_EQ(e[3], 2.1);
    EXPECT_EQ(calls.load(), 2);
    EXPECT_EQ(ev.evaluations(), 2);
}

TEST(Evaluator, RemembersOnlyThePreviousBatch) {
    std::atomic<int> calls{0};
    const Problem p = countingProblem(calls);
    Evaluator ev(p, 1);
    ev.evaluate({{0.1, 0.1}});
    ev.evaluate({{0.1, 0.1}, {0.2, 0.2}});  // first genome is a cache hit
    EXPECT_EQ(ev.evaluations(), 2);
    ev.evaluate({{0.3, 0.3}});
    ev.evaluate({{0.1, 0.1}});  // last seen two batches ago: evaluated again
    EXPECT_EQ(ev.evaluations(), 4);
    EXPECT_EQ(calls.load(), 4);
}

// A batch energy (the renderer's one pass for several candidates) replaces the single one, in
// chunks of at most `batch`, as even as they can be and a multiple of the workers in number.
TEST(Evaluator, BatchEnergyTakesEvenChunksAndGivesTheSameEnergies) {
    std::atomic<int> singles{0};
    Problem p = countingProblem(singles);
    std::mutex m;
    std::vector<std::size_t> chunks;
    p.batch = 4;
    p.energies = [&](std::span<const std::span<const double>> genomes, std::span<double> out, int) {
        {
            const std::lock_guard<std::mutex> lock(m);
            chunks.push_back(genomes.size());
        }
        for (std::size_t i = 0; i < genomes.size(); ++i)
            out[i] = genomes[i][0] + 10.0 * genomes[i][1];
    };
    std::vector<std::vector<double>> genomes;
    for (int i = 0; i < 10; ++i) genomes.push_back({0.05 * i, 0.01 * i});
    genomes.push_back(genomes[3]);  // a duplicate is not evaluated again
    Evaluator batched(p, 2);
    const auto e = batched.evaluate(genomes);
    EXPECT_EQ(singles.load(), 0);
    std::sort(chunks.begin(), chunks.end());
    EXPECT_EQ(chunks, (std::vector<std::size_t>{2, 2, 3, 3}));  // 10 genomes, 2 workers
    EXPECT_EQ(batched.evaluations(), 10);
    ASSERT_EQ(e.size(), 11u);
    for (std::size_t i = 0; i < genomes.size(); ++i)
        EXPECT_EQ(e[i], genomes[i][0] + 10.0 * genomes[i][1]) << i;
}

TEST(Evaluator, NanEnergyCountsAsWorst) {
    Problem p;
    p.bounds = {{0.0}, {1.0}};
    p.energy = [](std::span<const double>, int) { return std::nan(""); };
    Evaluator ev(p, 1);
    EXPECT_EQ(ev.evaluate({{0.5}})[0], std::numeric_limits<double>::infinity());
}

TEST(Evaluator, WorkerIndicesAreInRangeAndNeverShared) {
    const int threads = 2;
    std::atomic<bool> busy[threads] = {false, false};
    std::atomic<int> bad{0};
    Problem p;
    p.bounds = {{0.0}, {100.0}};
    p.energy = [&](std::span<const double> g, int worker) {
        if (worker < 0 || worker >= threads) {
            ++bad;
            return 0.0;
        }
        if (busy[worker].exchange(true)) ++bad;
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        busy[worker] = false;
        return g[0];
    };
    Evaluator ev(p, threads);
    std::vector<std::vector<double>> genomes;
    for (int i = 0; i < 64; ++i) genomes.push_back({double(i)});
    const auto e = ev.evaluate(genomes);
    for (int i = 0; i < 64; ++i) EXPECT_EQ(e[i], i);
    EXPECT_EQ(bad.load(), 0);
    EXPECT_EQ(ev.threads(), threads);
}

TEST(Evaluator, RethrowsEnergyErrors) {
    Problem p;
    p.bounds = {{0.0}, {1.0}};
    p.energy = [](std::span<const double> g, int) -> double {
        if (g[0] > 0.5) throw Error("render failed");
        return g[0];
    };
    Evaluator ev(p, 2);
    EXPECT_THROW(ev.evaluate({{0.1}, {0.9}, {0.2}}), Error);
}

}  // namespace
}  // namespace tfs
