#include <algorithm>

#include "tfs/edit/tf_encoding.h"

namespace tfs {

std::vector<std::pair<std::size_t, std::size_t>> genomeBands(std::span<const double> genome) {
    // A gene is a valley when it is under a fifth of the smaller of the highest genes on either
    // side: the dip between two bands, not the ramp of one.
    const std::size_t n = genome.size();
    std::vector<double> left(n + 1, 0.0), right(n + 1, 0.0);
    for (std::size_t g = 0; g < n; ++g) left[g + 1] = std::max(left[g], genome[g]);
    for (std::size_t g = n; g-- > 0;) right[g] = std::max(right[g + 1], genome[g]);
    auto inBand = [&](std::size_t g) {
        return genome[g] > 0.0 && genome[g] >= 0.2 * std::min(left[g], right[g + 1]);
    };
    std::vector<std::pair<std::size_t, std::size_t>> bands;
    for (std::size_t g = 0; g < n;) {
        if (!inBand(g)) {
            ++g;
            continue;
        }
        const std::size_t first = g;
        while (g < n && inBand(g)) ++g;
        bands.emplace_back(first, g);
    }
    if (bands.size() < 2) bands.clear();
    return bands;
}

}  // namespace tfs
