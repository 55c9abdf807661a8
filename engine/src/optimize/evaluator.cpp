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

    // Work comes in chunks (one genome each without a batch energy), claimed from a shared
    // counter by one body per worker, so that `worker` is unique among concurrent calls. With a
    // batch energy the chunks are as even as the batch size allows and a multiple of the workers
    // in number, so no worker idles while another finishes a last full batch. Which worker
    // evaluates which genome varies; results do not.
    const int p = static_cast<int>(pending.size());
    const bool batched = problem_.energies && problem_.batch > 1;
    const int workers = std::min(threads_, p);
    int chunks = p;
    if (batched && workers > 0) {
        const std::int64_t per = std::int64_t(workers) * problem_.batch;
        chunks = int(std::min<std::int64_t>(p, workers * ((p + per - 1) / per)));
    }
    std::atomic<int> next{0};
    std::atomic<bool> failed{false};
    parallelFor(workers, workers, [&](int worker) {
        std::vector<std::span<const double>> batch;
        std::vector<double> out;
        while (!failed.load(std::memory_order_relaxed)) {
            const int c = next.fetch_add(1, std::memory_order_relaxed);
            if (c >= chunks) return;
            const int first = int(std::int64_t(c) * p / chunks);
            const int last = int(std::int64_t(c + 1) * p / chunks);
            try {
                if (batched) {
                    batch.clear();
                    for (int k = first; k < last; ++k) batch.emplace_back(genomes[pending[k]]);
                    out.assign(batch.size(), 0.0);
                    problem_.energies(batch, out, worker);
                    for (int k = first; k < last; ++k) energies[pending[k]] = out[k - first];
                } else {
                    for (int k = first; k < last; ++k)
                        energies[pending[k]] = problem_.energy(genomes[pending[k]], worker);
                }
                for (int k = first; k < last; ++k)
                    if (std::isnan(energies[pending[k]]))
                        energies[pending[k]] = std::numeric_limits<double>::infinity();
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
