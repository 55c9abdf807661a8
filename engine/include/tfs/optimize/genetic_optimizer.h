#pragma once
// Algorithm 1 of the paper (simple genetic algorithm) plus elitism.
#include <string>

#include "tfs/optimize/optimizer.h"

namespace tfs {

/// Each generation: the `elitism` best genomes are carried over unchanged; the rest of the
/// population is bred from pairs chosen by roulette wheel (rouletteFitness), crossed by two-point
/// crossover with probability `crossover` or else cloned, then mutated per gene with probability
/// `mutation` (mutateGaussian). All random numbers are drawn on the calling thread before a
/// generation is evaluated, so the result depends on the seed only, never on the thread count.
class GeneticOptimizer final : public Optimizer {
  public:
    [[nodiscard]] std::string name() const override { return "ga"; }
    /// Throws as Optimizer::minimize.
    Result minimize(const Problem& problem, const OptimizerSettings& settings,
                    const ProgressCallback& onProgress) override;
};

}  // namespace tfs
