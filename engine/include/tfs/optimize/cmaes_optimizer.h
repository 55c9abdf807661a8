#pragma once
// A (mu/mu_w, lambda)-CMA-ES (Hansen, "The CMA Evolution Strategy: A Tutorial", 2016) as an
// alternative to the genetic algorithm behind the same interface.
#include <string>

#include "tfs/optimize/optimizer.h"

namespace tfs {

/// Searches in coordinates normalised to [0, 1] per gene (pinned genes are left out), with
/// lambda = settings.population samples per generation and mu = lambda / 2. The initial
/// population (seeds and samples, as for the GA) is evaluated first and the search starts at its
/// best genome with step size 0.3. Samples outside the bounds are reflected back inside; the
/// repaired point is both evaluated and used for the update. crossover, mutation and elitism are
/// ignored. Also stops (converged) once the step size collapses below 1e-12.
class CmaesOptimizer final : public Optimizer {
  public:
    [[nodiscard]] std::string name() const override { return "cmaes"; }
    /// Throws as Optimizer::minimize.
    Result minimize(const Problem& problem, const OptimizerSettings& settings,
                    const ProgressCallback& onProgress) override;
};

}  // namespace tfs
