#pragma once
// The operators of Algorithm 1 (paper Sections 6.4-6.5): roulette-wheel selection adapted to
// minimisation, two-point crossover and per-gene mutation. Exposed on their own so they can be
// tested, and reused by other genome-based searches.
#include <random>
#include <span>
#include <vector>

#include "tfs/optimize/optimizer.h"

namespace tfs {

/// Roulette-wheel fitness for MINIMISATION: f_i = (E_worst - E_i) + 0.05 * (E_worst - E_best),
/// over the finite energies ("windowing"). It is positive, decreases with energy, and does not
/// change when energies are shifted or scaled, so selection pressure does not depend on the units
/// of the energy; the 5% floor keeps the worst genome selectable, which preserves diversity. When
/// all finite energies are equal every such genome gets fitness 1 (uniform selection). Genomes
/// with a non-finite energy get fitness 0, unless no energy is finite (then all get 1).
[[nodiscard]] std::vector<double> rouletteFitness(std::span<const double> energies);

/// Picks indices with probability proportional to a fitness vector (see rouletteFitness).
class RouletteWheel {
  public:
    /// fitness must be non-negative with a positive sum.
    explicit RouletteWheel(std::span<const double> fitness);
    [[nodiscard]] int spin(std::mt19937_64& rng) const;

  private:
    std::vector<double> cumulative_;
};

/// Two-point crossover: picks cut points 0 < a < b < n and swaps genes [a, b) between the two
/// genomes, so each child keeps a non-empty head and tail of one parent. With n == 2 it swaps the
/// second gene (one-point); with n < 2 it does nothing. The genomes must have equal sizes.
void twoPointCrossover(std::vector<double>& a, std::vector<double>& b, std::mt19937_64& rng);

/// Mutates each gene independently with probability `probability`: the gene moves by a Gaussian
/// step of sigma = scale * (upper - lower), clamped to the bounds. Clamping (rather than
/// reflecting) lets genes reach a bound exactly, where TF optima often lie (opacity 0 deletes a
/// feature). Returns whether any gene was chosen for mutation.
bool mutateGaussian(std::vector<double>& genome, const Bounds& bounds, double probability,
                    double scale, std::mt19937_64& rng);

}  // namespace tfs
