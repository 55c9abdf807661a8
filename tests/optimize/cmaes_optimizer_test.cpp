#include "tfs/optimize/cmaes_optimizer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tfs/core/error.h"

namespace tfs {
namespace {

const std::vector<double> kCentre{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.35};

double squaredDistance(std::span<const double> g, const std::vector<double>& c) {
    double s = 0;
    for (std::size_t i = 0; i < g.size(); ++i) s += (g[i] - c[i]) * (g[i] - c[i]);
    return s;
}

Problem sphere(std::vector<double> centre = kCentre) {
    Problem p;
    p.bounds = {std::vector<double>(centre.size(), 0.0), std::vector<double>(centre.size(), 1.0)};
    p.energy = [centre](std::span<const double> g, int) { return squaredDistance(g, centre); };
    return p;
}

OptimizerSettings fixedLength(int generations, std::uint64_t seed = 1) {
    OptimizerSettings s;
    s.maxGenerations = generations;
    s.stallGenerations = 0;
    s.seed = seed;
    s.threads = 1;
    return s;
}

TEST(CmaesOptimizer, MinimisesSphere) {
    const Result r = CmaesOptimizer().minimize(sphere(), fixedLength(100), {});
    // Observed about 1e-11 after 100 generations.
    EXPECT_LT(r.bestEnergy, 1e-8);
    for (std::size_t i = 0; i < kCentre.size(); ++i) EXPECT_NEAR(r.best[i], kCentre[i], 1e-4);
}

TEST(CmaesOptimizer, MinimisesIllConditionedRotatedValley) {
    // Rosenbrock in 4-D on [-2, 2]^4: minimum 0 at (1, 1, 1, 1), a curved narrow valley that only
    // an adapted covariance follows quickly.
    Problem p;
    p.bounds = {std::vector<double>(4, -2.0), std::vector<double>(4, 2.0)};
    p.energy = [](std::span<const double> x, int) {
        double s = 0;
        for (int i = 0; i + 1 < 4; ++i) {
            s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
        }
        return s;
    };
    const Result r = CmaesOptimizer().minimize(p, fixedLength(300), {});
    EXPECT_LT(r.bestEnergy, 1e-6);
    for (double v : r.best) EXPECT_NEAR(v, 1.0, 1e-2);
}

TEST(CmaesOptimizer, FindsOptimumOnTheBoundsAndKeepsPinnedGenes) {
    std::vector<double> target(10);
    for (int i = 0; i < 10; ++i) target[i] = i % 2 ? 1.5 : -0.5;
    Problem p = sphere(target);
    p.bounds.lower[9] = p.bounds.upper[9] = 0.25;  // pinned: contributes (0.25 - 1.5)^2
    const Result r = CmaesOptimizer().minimize(p, fixedLength(150), {});
    EXPECT_NEAR(r.bestEnergy, 9 * 0.25 + 1.25 * 1.25, 1e-3);
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(r.best[i], i % 2 ? 1.0 : 0.0, 1e-3) << i;
    EXPECT_EQ(r.best[9], 0.25);
}

TEST(CmaesOptimizer, SeedsAreHonoured) {
    Problem p = sphere();
    p.seeds = {kCentre};
    const Result r = CmaesOptimizer().minimize(p, fixedLength(10), {});
    EXPECT_EQ(r.bestEnergy, 0.0);
    EXPECT_EQ(r.best, kCentre);
    ASSERT_EQ(r.seedEnergies.size(), 1u);
    EXPECT_EQ(r.seedEnergies[0], 0.0);
}

TEST(CmaesOptimizer, SameSeedSameResultWhateverTheThreadCount) {
    const Problem p = sphere();
    OptimizerSettings s = fixedLength(30, 4);
    const Result one = CmaesOptimizer().minimize(p, s, {});
    s.threads = 2;
    const Result two = CmaesOptimizer().minimize(p, s, {});
    EXPECT_EQ(two.best, one.best);
    EXPECT_EQ(two.bestPerGeneration, one.bestPerGeneration);
    EXPECT_EQ(two.evaluations, one.evaluations);
    s.seed = 5;
    EXPECT_NE(CmaesOptimizer().minimize(p, s, {}).best, one.best);
}

TEST(CmaesOptimizer, CanBeCancelled) {
    int calls = 0;
    auto cancelAt2 = [&](const Progress& pr) {
        ++calls;
        return pr.generation < 2;
    };
    EXPECT_THROW(CmaesOptimizer().minimize(sphere(), fixedLength(50), cancelAt2), Cancelled);
    EXPECT_EQ(calls, 3);
}

TEST(CmaesOptimizer, AllGenesPinnedStopsAfterInitialPopulation) {
    Problem p = sphere();
    p.bounds.upper = p.bounds.lower;
    const Result r = CmaesOptimizer().minimize(p, fixedLength(50), {});
    EXPECT_EQ(r.generations, 0);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.evaluations, 1);  // every genome of the initial population is identical
}

}  // namespace
}  // namespace tfs
