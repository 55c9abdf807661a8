#include "tfs/optimize/genetic_optimizer.h"

#include <gtest/gtest.h>

#include <atomic>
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

// sum (x_i - c_i)^2 over [0, 1]^10; a random genome has energy about 1.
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

TEST(GeneticOptimizer, MinimisesSphereWithPaperParameters) {
    const Problem p = sphere();
    for (std::uint64_t seed : {1, 2, 3}) {
        const Result r = GeneticOptimizer().minimize(p, fixedLength(200, seed), {});
        // Observed 1.4e-4 .. 4.7e-4 after 200 generations, from about 1 initially.
        EXPECT_LT(r.bestEnergy, 2e-3) << "seed " << seed;
        for (std::size_t i = 0; i < kCentre.size(); ++i) EXPECT_NEAR(r.best[i], kCentre[i], 0.045);
        EXPECT_DOUBLE_EQ(r.bestEnergy, squaredDistance(r.best, kCentre));
        EXPECT_EQ(r.generations, 200);
        EXPECT_FALSE(r.converged);
        EXPECT_NE(r.stopReason.find("generation limit"), std::string::npos) << r.stopReason;
    }
}

TEST(GeneticOptimizer, FindsOptimumOnTheBounds) {
    // Targets outside [0, 1] put the constrained optimum on the bounds: 0 or 1 in each gene, with
    // energy 10 * 0.5^2 = 2.5.
    std::vector<double> target(10);
    for (int i = 0; i < 10; ++i) target[i] = i % 2 ? 1.5 : -0.5;
    const Result r = GeneticOptimizer().minimize(sphere(target), fixedLength(150), {});
    EXPECT_NEAR(r.bestEnergy, 2.5, 0.01);
    for (int i = 0; i < 10; ++i) EXPECT_NEAR(r.best[i], i % 2 ? 1.0 : 0.0, 0.01) << i;
}

TEST(GeneticOptimizer, ElitismKeepsBestOfEachGenerationMonotone) {
    // Strong mutation makes a generation without elites lose its best genome now and then, which
    // shows the monotonicity check below can fail.
    const Problem p = sphere();
    OptimizerSettings s = fixedLength(60);
    s.mutation = 0.3;
    s.mutationScale = 0.3;
    const Result kept = GeneticOptimizer().minimize(p, s, {});
    ASSERT_EQ(kept.bestPerGeneration.size(), 61u);
    for (std::size_t g = 1; g < kept.bestPerGeneration.size(); ++g) {
        EXPECT_LE(kept.bestPerGeneration[g], kept.bestPerGeneration[g - 1]) << "generation " << g;
    }
    EXPECT_EQ(kept.bestEnergy, kept.bestPerGeneration.back());

    s.elitism = 0;
    const Result lost = GeneticOptimizer().minimize(p, s, {});
    int increases = 0;
    for (std::size_t g = 1; g < lost.bestPerGeneration.size(); ++g) {
        increases += lost.bestPerGeneration[g] > lost.bestPerGeneration[g - 1];
    }
    EXPECT_GT(increases, 0);
    // The result is the best ever seen even when a generation lost it.
    double bestEver = lost.bestPerGeneration[0];
    for (double e : lost.bestPerGeneration) bestEver = std::min(bestEver, e);
    EXPECT_EQ(lost.bestEnergy, bestEver);
}

// The search's candidates may be scored in batches; the run is the same, generation by
// generation, with one thread or two.
TEST(GeneticOptimizer, ABatchEnergyGivesTheSameRun) {
    const Problem single = sphere();
    Problem batched = sphere();
    batched.energy = [](std::span<const double>, int) -> double {
        throw Error("the single energy is not called when a batch energy is set");
    };
    batched.batch = 8;
    batched.energies = [](std::span<const std::span<const double>> genomes, std::span<double> out,
                          int) {
        for (std::size_t i = 0; i < genomes.size(); ++i)
            out[i] = squaredDistance(genomes[i], kCentre);
    };
    for (const int threads : {1, 2}) {
        OptimizerSettings s = fixedLength(30, 3);
        s.threads = threads;
        GeneticOptimizer ga;
        const Result a = ga.minimize(single, s, {});
        const Result b = ga.minimize(batched, s, {});
        EXPECT_EQ(a.best, b.best);
        EXPECT_EQ(a.bestPerGeneration, b.bestPerGeneration);
        EXPECT_EQ(a.meanPerGeneration, b.meanPerGeneration);
        EXPECT_EQ(a.evaluations, b.evaluations);
    }
}

TEST(GeneticOptimizer, SeedsAreHonoured) {
    Problem p = sphere();
    std::vector<double> worse(10, 0.5);
    p.seeds = {worse, kCentre};
    const Result r = GeneticOptimizer().minimize(p, fixedLength(20), {});
    EXPECT_EQ(r.bestEnergy, 0.0);
    EXPECT_EQ(r.best, kCentre);
    ASSERT_EQ(r.seedEnergies.size(), 2u);
    EXPECT_DOUBLE_EQ(r.seedEnergies[0], squaredDistance(worse, kCentre));
    EXPECT_EQ(r.seedEnergies[1], 0.0);
    EXPECT_EQ(r.bestPerGeneration[0], 0.0);
}

TEST(GeneticOptimizer, InitialPopulationComesFromSampler) {
    // Samples are random mixtures of two "source" genomes, as the TF producer does.
    Problem p = sphere();
    const std::vector<double> a(10, 0.2), b(10, 0.8);
    int samples = 0;
    p.seeds = {a};
    p.sampleInitial = [&](std::mt19937_64& rng) {
        ++samples;
        const double w = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
        std::vector<double> g(10);
        for (int i = 0; i < 10; ++i) g[i] = w * a[i] + (1 - w) * b[i];
        return g;
    };
    const Result r = GeneticOptimizer().minimize(p, fixedLength(0), {});
    EXPECT_EQ(samples, 49);
    EXPECT_EQ(r.generations, 0);
    // Every genome of generation 0 lies on the segment a-b, so the best is the point of that
    // segment nearest kCentre: all genes equal to mean(kCentre) = 0.485, energy ~ 0.665.
    double mean = 0;
    for (double c : kCentre) mean += c / 10;
    EXPECT_GE(r.bestEnergy, squaredDistance(std::vector<double>(10, mean), kCentre) - 1e-12);
    for (double v : r.best) EXPECT_NEAR(v, r.best[0], 1e-12);
}

TEST(GeneticOptimizer, SameSeedSameResultWhateverTheThreadCount) {
    const Problem p = sphere();
    OptimizerSettings s = fixedLength(40, 9);
    const Result one = GeneticOptimizer().minimize(p, s, {});
    s.threads = 2;
    const Result two = GeneticOptimizer().minimize(p, s, {});
    const Result again = GeneticOptimizer().minimize(p, s, {});
    for (const Result* r : {&two, &again}) {
        EXPECT_EQ(r->best, one.best);
        EXPECT_EQ(r->bestEnergy, one.bestEnergy);
        EXPECT_EQ(r->bestPerGeneration, one.bestPerGeneration);
        EXPECT_EQ(r->meanPerGeneration, one.meanPerGeneration);
        EXPECT_EQ(r->evaluations, one.evaluations);
    }
    s.seed = 10;
    const Result other = GeneticOptimizer().minimize(p, s, {});
    EXPECT_NE(other.best, one.best);
    EXPECT_NE(other.bestPerGeneration, one.bestPerGeneration);
}

TEST(GeneticOptimizer, CountsEnergyCallsHonestlyAndSkipsClones) {
    Problem p = sphere();
    std::atomic<long> calls{0};
    auto inner = p.energy;
    p.energy = [&](std::span<const double> g, int w) {
        ++calls;
        return inner(g, w);
    };
    OptimizerSettings s = fixedLength(30);
    s.threads = 2;
    const Result r = GeneticOptimizer().minimize(p, s, {});
    EXPECT_EQ(r.evaluations, calls.load());
    // Elites and unmutated clones (about 40% of pairs are cloned) are not re-evaluated.
    EXPECT_LT(r.evaluations, 31L * 50);
}

TEST(GeneticOptimizer, ClonesOfEarlierGenomesCostNoEvaluation) {
    // Without crossover or mutation every offspring clones a parent of the previous generation,
    // so only the 50 initial genomes are ever evaluated.
    OptimizerSettings s = fixedLength(10);
    s.crossover = 0;
    s.mutation = 0;
    const Result r = GeneticOptimizer().minimize(sphere(), s, {});
    EXPECT_EQ(r.generations, 10);
    EXPECT_EQ(r.evaluations, 50);
}

TEST(GeneticOptimizer, ReportsProgressAndCanBeCancelled) {
    const Problem p = sphere();
    std::vector<Progress> seen;
    auto cancelAt3 = [&](const Progress& pr) {
        seen.push_back(pr);
        EXPECT_EQ(pr.best.size(), 10u);
        EXPECT_DOUBLE_EQ(pr.bestEnergy, squaredDistance(pr.best, kCentre));
        return pr.generation < 3;
    };
    EXPECT_THROW(GeneticOptimizer().minimize(p, fixedLength(50), cancelAt3), Cancelled);
    ASSERT_EQ(seen.size(), 4u);
    for (int g = 0; g < 4; ++g) EXPECT_EQ(seen[g].generation, g);
    for (int g = 1; g < 4; ++g) {
        EXPECT_LE(seen[g].bestEnergy, seen[g - 1].bestEnergy);
        EXPECT_GE(seen[g].evaluations, seen[g - 1].evaluations);
    }
    EXPECT_EQ(seen[0].evaluations, 50);

    int calls = 0;
    const Result r = GeneticOptimizer().minimize(p, fixedLength(5), [&](const Progress&) {
        ++calls;
        return true;
    });
    EXPECT_EQ(calls, 6);
    EXPECT_EQ(r.generations, 5);
}

TEST(GeneticOptimizer, StopsWhenConverged) {
    Problem p = sphere();
    p.energy = [](std::span<const double>, int) { return 1.0; };  // nothing ever improves
    OptimizerSettings s;
    s.threads = 1;
    s.stallGenerations = 15;
    const Result r = GeneticOptimizer().minimize(p, s, {});
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.generations, 15);
    EXPECT_EQ(r.bestPerGeneration.size(), 16u);
    EXPECT_NE(r.stopReason.find("converged"), std::string::npos) << r.stopReason;
}

TEST(GeneticOptimizer, ConvergenceIsRelativeToTheEnergysScale) {
    // Every generation improves the best energy by about 0.05 % of itself: far above the absolute
    // tolerance, below a 1 % relative one. The run stops after the stall window, not at the
    // generation limit; without the relative part it runs to the limit.
    Problem p = sphere();
    int calls = 0;
    p.energy = [&](std::span<const double>, int) { return 100.0 * std::pow(0.99999, calls++); };
    OptimizerSettings s;
    s.threads = 1;
    s.maxGenerations = 80;
    s.stallGenerations = 10;
    s.tolerance = 1e-4;
    s.relativeTolerance = 0.01;
    const Result relative = GeneticOptimizer().minimize(p, s, {});
    EXPECT_TRUE(relative.converged) << relative.stopReason;
    EXPECT_LT(relative.generations, 80);
    calls = 0;
    s.relativeTolerance = 0.0;
    const Result absolute = GeneticOptimizer().minimize(p, s, {});
    EXPECT_FALSE(absolute.converged) << absolute.stopReason;
    EXPECT_EQ(absolute.generations, 80);
}

TEST(GeneticOptimizer, EnergyErrorsPropagate) {
    Problem p = sphere();
    p.energy = [](std::span<const double>, int) -> double { throw Error("render failed"); };
    OptimizerSettings s;
    s.threads = 2;
    EXPECT_THROW(GeneticOptimizer().minimize(p, s, {}), Error);
}

}  // namespace
}  // namespace tfs
