#include "tfs/optimize/evaluator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "tfs/core/parallel.h"

namespace tfs {

std::size_t Evaluator::BitsHash::operator()(const Genome& g) const {
    // Equality is bitwise, so the hash is over bit patterns too (splitmix64-style mixing).
    std::uint64_t h = 0x9e3779b97f4a7c15ull ^ g.size();
    for (double v : g) {
        std::uint64_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        h ^= bits + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    h ^= h >> 31;
    h *= 0xbf58476d1ce4e5b9ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
}

bool Evaluator::BitsEqual::operator()(const Genome& a, const Genome& b) const {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

Evaluator::Evaluator(const Problem& problem, int threads)
    : problem_(problem), threads_(resolveThreads(threads)) {}

std::vector<double> Evaluator::evaluate(const std::vector<Genome>& genomes) {
    const int count = static_cast<int>(genomes.size());
    std::vector<double> energies(count, 0.0);
    // source[i] == i: genome i is evaluated; otherwise it copies genome source[i]'s energy.
    std::vector<int> source(count);
    std::vector<int> pending;
    std::unordered_map<Genome, int, BitsHash, BitsEqual> firstIndex;
    std::vector<bool> cached(count, false);
    for (int i = 0; i < count; ++i) {
        if (auto hit = previous_.find(genomes[i]); hit != previous_.end()) {
            energies[i] = hit->second;
            cached[i] = true;
            source[i] = i;
            continue;
        }
        auto [it, inserted] = firstIndex.try_emplace(genomes[i], i);
        source[i] = it->second;
        if (inserted) pending.push_back(i);
    }

    // One body per worker, each claiming genomes from a shared counter, so that `worker` is
    // unique among concurrent calls. Which worker evaluates which genome varies; results do not.
    const int workers = std::min(threads_, static_cast<int>(pending.size()));
    std::atomic<int> next{0};
    std::atomic<bool> failed{false};
    parallelFor(workers, workers, [&](int worker) {
        while (!failed.load(std::memory_order_relaxed)) {
            const int k = next.fetch_add(1, std::memory_order_relaxed);
            if (k >= static_cast<int>(pending.size())) return;
            const int i = pending[k];
            try {
                const double e = problem_.energy(genomes[i], worker);
                energies[i] = std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
            } catch (...) {
                failed = true;
                throw;
            }
        }
    });
    evaluations_ += static_cast<long>(pending.size());

    Cache current;
    current.reserve(count);
    for (int i = 0; i < count; ++i) {
        if (!cached[i]) energies[i] = energies[source[i]];
        current.try_emplace(genomes[i], energies[i]);
    }
    previous_ = std::move(current);
    return energies;
}

}  // namespace tfs
