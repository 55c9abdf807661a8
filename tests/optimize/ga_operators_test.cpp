#include "tfs/optimize/ga_operators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <utility>

#include "tfs/core/error.h"

namespace tfs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(RouletteFitness, WindowedLinearScalingOfEnergies) {
    // Worst (3) gets the 5% floor, best (1) gets 1 + floor, linear in between.
    const std::vector<double> f = rouletteFitness(std::vector<double>{1.0, 2.0, 3.0});
    ASSERT_EQ(f.size(), 3u);
    EXPECT_NEAR(f[0], 1.05, 1e-12);
    EXPECT_NEAR(f[1], 0.55, 1e-12);
    EXPECT_NEAR(f[2], 0.05, 1e-12);
}

TEST(RouletteFitness, InvariantToShiftAndScaleOfEnergy) {
    const std::vector<double> e{0.3, 0.1, 0.7, 0.25};
    std::vector<double> scaled;
    for (double v : e) scaled.push_back(1000.0 * v - 42.0);
    const auto a = rouletteFitness(e), b = rouletteFitness(scaled);
    for (std::size_t i = 0; i < e.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-9) << i;
}

TEST(RouletteFitness, EqualEnergiesGiveUniformSelection) {
    const auto f = rouletteFitness(std::vector<double>{2.5, 2.5, 2.5});
    for (double v : f) EXPECT_EQ(v, 1.0);
}

TEST(RouletteFitness, InfiniteEnergiesAreNeverSelectedUnlessAllAre) {
    const auto f = rouletteFitness(std::vector<double>{kInf, 1.0, 2.0});
    EXPECT_EQ(f[0], 0.0);
    EXPECT_GT(f[1], f[2]);
    EXPECT_GT(f[2], 0.0);
    const auto all = rouletteFitness(std::vector<double>{kInf, kInf});
    EXPECT_EQ(all[0], 1.0);
    EXPECT_EQ(all[1], 1.0);
}

TEST(RouletteWheel, PicksProportionallyToFitness) {
    const RouletteWheel wheel(std::vector<double>{1.0, 3.0, 0.0});
    std::mt19937_64 rng(7);
    const int spins = 40000;
    std::vector<int> hits(3, 0);
    for (int i = 0; i < spins; ++i) ++hits[wheel.spin(rng)];
    // Binomial standard deviation sqrt(0.25 * 0.75 / 40000) = 0.0022; 0.01 is about 4.6 sigma.
    EXPECT_NEAR(hits[0] / double(spins), 0.25, 0.01);
    EXPECT_NEAR(hits[1] / double(spins), 0.75, 0.01);
    EXPECT_EQ(hits[2], 0);
}

TEST(RouletteWheel, RejectsFitnessWithoutPositiveSum) {
    EXPECT_THROW(RouletteWheel(std::vector<double>{0.0, 0.0}), Error);
}

TEST(TwoPointCrossover, SwapsOneInteriorSegmentAndCoversAllCutPairs) {
    const int n = 6;
    std::mt19937_64 rng(3);
    std::set<std::pair<int, int>> cuts;
    for (int trial = 0; trial < 2000; ++trial) {
        std::vector<double> a(n), b(n);
        std::iota(a.begin(), a.end(), 0.0);
        std::iota(b.begin(), b.end(), 100.0);
        twoPointCrossover(a, b, rng);
        int first = -1, last = -1;
        for (int i = 0; i < n; ++i) {
            const bool swapped = a[i] == 100.0 + i;
            ASSERT_EQ(b[i], swapped ? i : 100.0 + i) << "genes must be exchanged, not invented";
            if (!swapped) {
                ASSERT_EQ(a[i], i);
            }
            if (swapped && first < 0) first = i;
            if (swapped) last = i + 1;
        }
        ASSERT_GE(first, 1) << "the head must stay";
        ASSERT_LE(last, n - 1) << "the tail must stay";
        for (int i = first; i < last; ++i) ASSERT_EQ(a[i], 100.0 + i) << "one contiguous segment";
        cuts.insert({first, last});
    }
    // Cut pairs 1 <= first < last <= 5: C(5, 2) = 10.
    EXPECT_EQ(cuts.size(), 10u);
}

TEST(TwoPointCrossover, ShortGenomes) {
    std::mt19937_64 rng(1);
    std::vector<double> a{1, 2}, b{3, 4};
    twoPointCrossover(a, b, rng);
    EXPECT_EQ(a, (std::vector<double>{1, 4}));
    EXPECT_EQ(b, (std::vector<double>{3, 2}));
    std::vector<double> c{1}, d{2};
    twoPointCrossover(c, d, rng);
    EXPECT_EQ(c[0], 1);
    EXPECT_EQ(d[0], 2);
}

TEST(MutateGaussian, ProbabilityZeroChangesNothing) {
    std::mt19937_64 rng(1);
    const Bounds bounds{std::vector<double>(8, 0.0), std::vector<double>(8, 1.0)};
    std::vector<double> g(8, 0.5);
    EXPECT_FALSE(mutateGaussian(g, bounds, 0.0, 0.1, rng));
    EXPECT_EQ(g, std::vector<double>(8, 0.5));
}

TEST(MutateGaussian, PerGeneRateMatchesProbability) {
    std::mt19937_64 rng(11);
    const int n = 100000;
    const Bounds bounds{std::vector<double>(n, 0.0), std::vector<double>(n, 1.0)};
    std::vector<double> g(n, 0.5);
    EXPECT_TRUE(mutateGaussian(g, bounds, 0.01, 0.1, rng));
    int changed = 0;
    for (double v : g) changed += v != 0.5;
    // Expected 1000, binomial sd 31.5; 150 is about 4.8 sd.
    EXPECT_NEAR(changed, 1000, 150);
}

TEST(MutateGaussian, StepSigmaIsScaleTimesRangeAndClampedToBounds) {
    std::mt19937_64 rng(5);
    const int n = 10000;
    const Bounds wide{std::vector<double>(n, -1000.0), std::vector<double>(n, 1000.0)};
    std::vector<double> g(n, 0.0);
    mutateGaussian(g, wide, 1.0, 0.1, rng);
    double sq = 0;
    for (double v : g) sq += v * v;
    // sigma = 0.1 * 2000 = 200; the sample sd has a standard error of 200 / sqrt(2n) = 1.4.
    EXPECT_NEAR(std::sqrt(sq / n), 200.0, 6.0);

    const Bounds narrow{{0.0, 0.0, 0.3}, {1.0, 1.0, 0.3}};
    std::vector<double> h{0.0, 1.0, 0.3};
    int atBound = 0;
    for (int trial = 0; trial < 200; ++trial) {
        mutateGaussian(h, narrow, 1.0, 0.5, rng);
        for (int i = 0; i < 2; ++i) {
            ASSERT_GE(h[i], 0.0);
            ASSERT_LE(h[i], 1.0);
            atBound += h[i] == 0.0 || h[i] == 1.0;
        }
        ASSERT_EQ(h[2], 0.3) << "a pinned gene never moves";
    }
    EXPECT_GT(atBound, 0) << "clamping must let genes reach a bound exactly";
}

}  // namespace
}  // namespace tfs
