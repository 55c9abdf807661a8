#include "tfs/optimize/ga_operators.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "tfs/core/error.h"

namespace tfs {

std::vector<double> rouletteFitness(std::span<const double> energies) {
    double best = std::numeric_limits<double>::infinity();
    double worst = -std::numeric_limits<double>::infinity();
    for (double e : energies) {
        if (!std::isfinite(e)) continue;
        best = std::min(best, e);
        worst = std::max(worst, e);
    }
    std::vector<double> fitness(energies.size(), 1.0);
    if (!(best <= worst)) return fitness;  // no finite energy at all
    const double range = worst - best;
    for (std::size_t i = 0; i < energies.size(); ++i) {
        if (!std::isfinite(energies[i])) {
            fitness[i] = 0.0;
        } else if (range > 0) {
            // Divided by the range so fitness lies in [0.05, 1.05] whatever the energy scale.
            fitness[i] = (worst - energies[i]) / range + 0.05;
        }
    }
    return fitness;
}

RouletteWheel::RouletteWheel(std::span<const double> fitness) {
    cumulative_.reserve(fitness.size());
    double sum = 0;
    for (double f : fitness) {
        sum += f;
        cumulative_.push_back(sum);
    }
    if (!(sum > 0)) throw Error("roulette wheel: fitness must have a positive sum");
}

int RouletteWheel::spin(std::mt19937_64& rng) const {
    const double u = std::uniform_real_distribution<double>(0.0, cumulative_.back())(rng);
    // First slot whose cumulative fitness exceeds u; zero-fitness slots can never be that slot.
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), u);
    const auto index = std::min<std::ptrdiff_t>(
        it - cumulative_.begin(), static_cast<std::ptrdiff_t>(cumulative_.size()) - 1);
    return static_cast<int>(index);
}

void twoPointCrossover(std::vector<double>& a, std::vector<double>& b, std::mt19937_64& rng) {
    assert(a.size() == b.size());
    const int n = static_cast<int>(a.size());
    if (n < 2) return;
    int first = 1, last = n;
    if (n >= 3) {
        // Two distinct cut points in [1, n-1]: draw the pair (first < last) uniformly.
        std::uniform_int_distribution<int> cut(1, n - 1);
        do {
            first = cut(rng);
            last = cut(rng);
        } while (first == last);
        if (first > last) std::swap(first, last);
    }
    std::swap_ranges(a.begin() + first, a.begin() + last, b.begin() + first);
}

bool mutateGaussian(std::vector<double>& genome, const Bounds& bounds, double probability,
                    double scale, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> coin(0.0, 1.0);
    std::normal_distribution<double> step(0.0, 1.0);
    bool mutated = false;
    for (std::size_t i = 0; i < genome.size(); ++i) {
        if (coin(rng) >= probability) continue;
        mutated = true;
        const double lo = bounds.lower[i], hi = bounds.upper[i];
        genome[i] = std::clamp(genome[i] + step(rng) * scale * (hi - lo), lo, hi);
    }
    return mutated;
}

}  // namespace tfs
