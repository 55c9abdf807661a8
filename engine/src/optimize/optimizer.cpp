// The optimizer factory, problem validation and the initial population every optimizer shares.
#include "tfs/optimize/optimizer.h"

#include <cmath>
#include <sstream>

#include "tfs/core/error.h"
#include "tfs/optimize/cmaes_optimizer.h"
#include "tfs/optimize/genetic_optimizer.h"
#include "tfs/optimize/run_tracker.h"

namespace tfs {
namespace {

[[noreturn]] void reject(const std::string& what) { throw InputError("optimizer: " + what); }

template <typename T>
std::string str(T value) {
    std::ostringstream s;
    s << value;
    return s.str();
}

// Empty when `genome` is a valid point of the search space, else what is wrong with it.
std::string genomeProblem(const std::vector<double>& genome, const Bounds& bounds) {
    if (genome.size() != bounds.lower.size()) {
        return "has " + str(genome.size()) + " genes, the bounds have " + str(bounds.lower.size());
    }
    for (std::size_t i = 0; i < genome.size(); ++i) {
        if (!std::isfinite(genome[i])) return "gene " + str(i) + " is not finite";
        if (genome[i] < bounds.lower[i] || genome[i] > bounds.upper[i]) {
            return "gene " + str(i) + " = " + str(genome[i]) + " lies outside [" +
                   str(bounds.lower[i]) + ", " + str(bounds.upper[i]) + "]";
        }
    }
    return {};
}

void checkProbability(const char* name, double p) {
    if (!(p >= 0.0 && p <= 1.0)) reject(std::string(name) + " must lie in [0, 1], got " + str(p));
}

}  // namespace

void validateProblem(const Problem& problem, const OptimizerSettings& settings) {
    const OptimizerSettings& s = settings;
    if (s.population < 2) reject("population must be at least 2, got " + str(s.population));
    if (s.elitism < 0 || s.elitism >= s.population) {
        reject("elitism must lie in [0, population), got " + str(s.elitism));
    }
    checkProbability("crossover probability", s.crossover);
    checkProbability("mutation probability", s.mutation);
    if (!(s.mutationScale >= 0.0 && std::isfinite(s.mutationScale))) {
        reject("mutation scale must be finite and >= 0, got " + str(s.mutationScale));
    }
    if (s.maxGenerations < 0) reject("maxGenerations must be >= 0, got " + str(s.maxGenerations));
    if (s.stallGenerations < 0) {
        reject("stallGenerations must be >= 0, got " + str(s.stallGenerations));
    }
    if (!(s.tolerance >= 0.0 && std::isfinite(s.tolerance))) {
        reject("tolerance must be finite and >= 0, got " + str(s.tolerance));
    }
    if (!(s.relativeTolerance >= 0.0 && s.relativeTolerance < 1.0)) {
        reject("relativeTolerance must lie in [0, 1), got " + str(s.relativeTolerance));
    }
    if (s.threads < 0) reject("threads must be >= 0, got " + str(s.threads));

    const Bounds& b = problem.bounds;
    if (b.lower.empty()) reject("the bounds are empty");
    if (b.lower.size() != b.upper.size()) {
        reject("bounds have " + str(b.lower.size()) + " lower and " + str(b.upper.size()) +
               " upper values");
    }
    for (std::size_t i = 0; i < b.lower.size(); ++i) {
        if (!std::isfinite(b.lower[i]) || !std::isfinite(b.upper[i])) {
            reject("bounds of gene " + str(i) + " are not finite");
        }
        if (b.lower[i] > b.upper[i]) {
            reject("bounds of gene " + str(i) + " are inverted: lower " + str(b.lower[i]) +
                   " > upper " + str(b.upper[i]));
        }
    }
    if (!problem.energy) reject("no energy function");
    if (problem.batch < 1) reject("a batch of " + str(problem.batch) + " genomes (at least 1)");
    if (problem.seeds.size() > static_cast<std::size_t>(s.population)) {
        reject(str(problem.seeds.size()) + " seeds do not fit a population of " +
               str(s.population));
    }
    for (std::size_t k = 0; k < problem.seeds.size(); ++k) {
        if (auto why = genomeProblem(problem.seeds[k], b); !why.empty()) {
            reject("seed " + str(k) + " " + why);
        }
    }
}

std::vector<std::vector<double>> initialPopulation(const Problem& problem,
                                                   const OptimizerSettings& settings,
                                                   std::mt19937_64& rng) {
    std::vector<std::vector<double>> population(problem.seeds);
    population.reserve(settings.population);
    const Bounds& b = problem.bounds;
    while (population.size() < static_cast<std::size_t>(settings.population)) {
        if (problem.sampleInitial) {
            auto genome = problem.sampleInitial(rng);
            if (auto why = genomeProblem(genome, b); !why.empty()) {
                reject("an initial sample " + why);
            }
            population.push_back(std::move(genome));
        } else {
            std::vector<double> genome(b.lower.size());
            for (std::size_t i = 0; i < genome.size(); ++i) {
                genome[i] = std::uniform_real_distribution<double>(b.lower[i], b.upper[i])(rng);
            }
            population.push_back(std::move(genome));
        }
    }
    return population;
}

std::vector<std::string> optimizerNames() { return {"ga", "cmaes"}; }

std::unique_ptr<Optimizer> makeOptimizer(std::string_view name) {
    if (name.empty() || name == "ga") return std::make_unique<GeneticOptimizer>();
    if (name == "cmaes") return std::make_unique<CmaesOptimizer>();
    throw InputError("optimizer: unknown optimizer '" + std::string(name) + "' (known: ga, cmaes)");
}

}  // namespace tfs
