#include "tfs/optimize/genetic_optimizer.h"

#include <algorithm>
#include <numeric>
#include <random>

#include "tfs/optimize/evaluator.h"
#include "tfs/optimize/ga_operators.h"
#include "tfs/optimize/run_tracker.h"

namespace tfs {
namespace {

using Genome = std::vector<double>;

// Breeds the next generation from an evaluated one. Only the calling thread draws random
// numbers, in a fixed order, which is what makes runs reproducible for any thread count.
std::vector<Genome> breed(const std::vector<Genome>& population,
                          const std::vector<double>& energies, const Bounds& bounds,
                          const OptimizerSettings& s, std::mt19937_64& rng) {
    const auto size = static_cast<std::size_t>(s.population);
    std::vector<Genome> next;
    next.reserve(size);

    std::vector<int> order(population.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return energies[a] < energies[b]; });
    for (int k = 0; k < s.elitism; ++k) next.push_back(population[order[k]]);

    const RouletteWheel wheel(rouletteFitness(energies));
    std::uniform_real_distribution<double> coin(0.0, 1.0);
    while (next.size() < size) {
        Genome a = population[wheel.spin(rng)];
        Genome b = population[wheel.spin(rng)];
        if (coin(rng) < s.crossover) twoPointCrossover(a, b, rng);
        mutateGaussian(a, bounds, s.mutation, s.mutationScale, rng);
        mutateGaussian(b, bounds, s.mutation, s.mutationScale, rng);
        next.push_back(std::move(a));
        // An odd number of offspring drops the last second child (its draws are still made).
        if (next.size() < size) next.push_back(std::move(b));
    }
    return next;
}

}  // namespace

Result GeneticOptimizer::minimize(const Problem& problem, const OptimizerSettings& settings,
                                  const ProgressCallback& onProgress) {
    validateProblem(problem, settings);
    std::mt19937_64 rng(settings.seed);
    Evaluator evaluator(problem, settings.threads);
    RunTracker tracker(settings, onProgress, static_cast<int>(problem.seeds.size()));

    std::vector<Genome> population = initialPopulation(problem, settings, rng);
    std::vector<double> energies = evaluator.evaluate(population);
    tracker.record(population, energies, evaluator.evaluations());
    while (!tracker.done()) {
        population = breed(population, energies, problem.bounds, settings, rng);
        // Elites and unmutated clones hit the evaluator's cache: they cost no energy call.
        energies = evaluator.evaluate(population);
        tracker.record(population, energies, evaluator.evaluations());
    }
    return tracker.finish(evaluator.evaluations());
}

}  // namespace tfs
