#pragma once
// What every optimizer run shares, whatever the search: the initial population (seeds, then
// samples), the best genome ever seen, per-generation history, the convergence test, progress
// reporting with cancellation, and the final Result.
#include <random>
#include <span>
#include <string>
#include <vector>

#include "tfs/optimize/optimizer.h"

namespace tfs {

/// The initial population: problem.seeds as they are, then problem.sampleInitial draws (uniform
/// in the bounds when it is empty) up to settings.population genomes. All draws use `rng`.
/// Throws InputError when sampleInitial returns a genome of the wrong size or one that is
/// non-finite or out of bounds.
[[nodiscard]] std::vector<std::vector<double>> initialPopulation(const Problem& problem,
                                                                 const OptimizerSettings& settings,
                                                                 std::mt19937_64& rng);

class RunTracker {
  public:
    /// seedCount: how many leading genomes of the first recorded population are Problem::seeds.
    RunTracker(const OptimizerSettings& settings, const ProgressCallback& onProgress,
               int seedCount);

    /// Records one evaluated generation (the first call is generation 0) and reports progress.
    /// Throws Cancelled when the callback returns false.
    void record(const std::vector<std::vector<double>>& population,
                std::span<const double> energies, long evaluations);

    /// Whether the run must stop now: converged, or maxGenerations generations evolved.
    [[nodiscard]] bool done() const { return done_; }
    /// Stops the run early with a reason (e.g. a collapsed CMA-ES step size); counts as converged.
    void stopConverged(std::string reason);

    [[nodiscard]] int generation() const { return generation_; }
    [[nodiscard]] const std::vector<double>& best() const { return result_.best; }
    [[nodiscard]] double bestEnergy() const { return result_.bestEnergy; }

    /// The Result, once done() or after stopConverged().
    [[nodiscard]] Result finish(long evaluations);

  private:
    const OptimizerSettings& settings_;
    const ProgressCallback& onProgress_;
    int seedCount_;
    int generation_ = -1;
    double reference_ = 0;  // best energy when the current stall window began
    int stalled_ = 0;
    bool done_ = false;
    Result result_;
};

}  // namespace tfs
