#pragma once
// Evaluates whole populations in parallel, deterministically, and without re-evaluating genomes
// that are bit-identical to one already evaluated in the current or the previous batch (elites,
// clones of unmutated parents). Only two batches are remembered so memory stays bounded however
// long a run lasts; the evaluation count is the number of energy calls actually made.
#include <cstddef>
#include <span>
#include <unordered_map>
#include <vector>

#include "tfs/optimize/optimizer.h"

namespace tfs {

class Evaluator {
  public:
    using Genome = std::vector<double>;

    /// `threads` as in OptimizerSettings (0 = all hardware threads).
    Evaluator(const Problem& problem, int threads);

    /// Energies of `genomes`, in order. Energies do not depend on the thread count: each genome's
    /// energy is computed independently and written to its own slot. NaN becomes +infinity.
    /// Rethrows the first exception an energy call throws.
    std::vector<double> evaluate(const std::vector<Genome>& genomes);

    [[nodiscard]] long evaluations() const { return evaluations_; }
    [[nodiscard]] int threads() const { return threads_; }

  private:
    struct BitsHash {
        std::size_t operator()(const Genome& g) const;
    };
    struct BitsEqual {
        bool operator()(const Genome& a, const Genome& b) const;
    };
    using Cache = std::unordered_map<Genome, double, BitsHash, BitsEqual>;

    const Problem& problem_;
    int threads_;
    long evaluations_ = 0;
    Cache previous_;
};

}  // namespace tfs
