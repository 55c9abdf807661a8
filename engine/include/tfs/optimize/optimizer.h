#pragma once
// Problem-agnostic minimisation over bounded real-valued genomes. The TF producer (paper
// Section 6) encodes a transfer function as such a genome and supplies the energy; nothing here
// knows about TFs or rendering. Optimizers sit behind one interface so the genetic algorithm of
// Algorithm 1 can be swapped for another (e.g. CMA-ES) by name.
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace tfs {

/// Per-gene search interval [lower[i], upper[i]]; lower[i] == upper[i] pins a gene.
struct Bounds {
    std::vector<double> lower, upper;
};

/// What to minimise.
struct Problem {
    Bounds bounds;
    /// Energy to minimise. Must be a pure function of the genome (results are cached and reused
    /// for identical genomes) and safe to call concurrently. `worker` lies in [0, threads) and no
    /// two concurrent calls share it, so callers can keep per-thread scratch such as a render
    /// buffer. A NaN energy counts as +infinity (the worst).
    std::function<double(std::span<const double> genome, int worker)> energy;
    /// Optional: the energies of up to `batch` genomes in one call, each exactly what `energy`
    /// gives it (e.g. one pass of a renderer for all of them), under the same rules. When set,
    /// workers take genomes `batch` at a time at most, so results stay those of `energy`.
    std::function<void(std::span<const std::span<const double>> genomes, std::span<double> out,
                       int worker)>
        energies;
    int batch = 1;
    /// Genomes put into the initial population as they are (e.g. the best linear combination of
    /// the source TFs), so the result is never worse than the best of them.
    std::vector<std::vector<double>> seeds;
    /// Draws one genome of the initial population (e.g. a random linear combination of the
    /// source TFs); it runs on the calling thread only. Empty: uniform within the bounds.
    std::function<std::vector<double>(std::mt19937_64&)> sampleInitial;
};

struct OptimizerSettings {
    int population = 50;     ///< Genomes per generation (CMA-ES: samples per generation).
    double crossover = 0.6;  ///< Probability that a selected pair is crossed rather than cloned.
    double mutation = 0.01;  ///< Per-gene mutation probability.
    double mutationScale = 0.1;  ///< Mutation step sigma as a fraction of (upper - lower).
    int maxGenerations = 100;    ///< Generations evolved after the initial population.
    int elitism = 1;             ///< Best genomes carried over unchanged (genetic algorithm only).
    /// Stop once the best energy improved by less than max(tolerance, relativeTolerance x the
    /// best energy) over this many generations; 0 disables the convergence test. The relative
    /// part makes "converged" mean the same for energies of any scale: measured on the sample's
    /// fuse 1/1, 90 % of the search's gain comes in its first 20 generations, and under 1 % per
    /// 15 generations is left after about 40.
    int stallGenerations = 15;
    double tolerance = 1e-4;
    double relativeTolerance = 0.01;
    std::uint64_t seed = 1;  ///< Same seed -> identical result, whatever `threads` is.
    int threads = 0;         ///< Concurrent energy evaluations; 0 = all hardware threads.
};

/// Reported once per generation, generation 0 being the initial population.
struct Progress {
    int generation = 0;
    double bestEnergy = 0;         ///< Best energy found so far.
    double meanEnergy = 0;         ///< Mean energy of the current population.
    long evaluations = 0;          ///< Energy calls so far (cache hits not counted).
    std::span<const double> best;  ///< Best genome so far; valid during the callback only.
};

/// Return false to cancel the run.
using ProgressCallback = std::function<bool(const Progress&)>;

struct Result {
    std::vector<double> best;  ///< Best genome ever evaluated.
    double bestEnergy = 0;
    int generations = 0;   ///< Generations evolved after the initial population.
    long evaluations = 0;  ///< Energy calls actually made.
    /// Best and mean energy of the population of each generation, initial one first
    /// (generations + 1 entries). With elitism >= 1 the best is non-increasing.
    std::vector<double> bestPerGeneration, meanPerGeneration;
    std::vector<double> seedEnergies;  ///< Energy of each Problem::seeds entry, in order.
    bool converged = false;  ///< Stopped by the convergence test, not by the generation limit.
    std::string stopReason;
};

class Optimizer {
  public:
    virtual ~Optimizer() = default;
    [[nodiscard]] virtual std::string name() const = 0;
    /// Minimises problem.energy. onProgress may be empty.
    /// Throws InputError for invalid settings, bounds or seeds (see validateProblem), Cancelled
    /// when onProgress returns false, and rethrows whatever the energy function throws.
    virtual Result minimize(const Problem& problem, const OptimizerSettings& settings,
                            const ProgressCallback& onProgress) = 0;
};

/// Names makeOptimizer accepts: "ga" (Algorithm 1 with elitism) and "cmaes".
[[nodiscard]] std::vector<std::string> optimizerNames();

/// Creates an optimizer by name; an empty name gives "ga".
/// Throws InputError for an unknown name.
[[nodiscard]] std::unique_ptr<Optimizer> makeOptimizer(std::string_view name = "ga");

/// Checks settings (population >= 2, 0 <= elitism < population, probabilities in [0, 1],
/// non-negative limits), bounds (equal sizes, non-empty, finite, lower <= upper), the energy being
/// set and every seed (right size, finite, within bounds, no more seeds than the population).
/// Throws InputError naming the first problem found.
void validateProblem(const Problem& problem, const OptimizerSettings& settings);

}  // namespace tfs
