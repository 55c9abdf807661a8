#include <algorithm>
#include <cmath>

#include "tfs/core/error.h"
#include "tfs/io/volume_io.h"

namespace tfs {

namespace {

// Percentiles by linear interpolation between order statistics (numpy's default), found with
// nth_element on a copy: O(n) per percentile instead of a full sort.
std::array<float, 5> percentiles(const std::vector<float>& data) {
    static constexpr double kLevels[5] = {1.0, 25.0, 50.0, 75.0, 99.0};
    std::vector<float> work(data);
    std::array<float, 5> out{};
    auto from = work.begin();
    for (int p = 0; p < 5; ++p) {
        const double rank = kLevels[p] / 100.0 * static_cast<double>(work.size() - 1);
        const auto lower = static_cast<std::size_t>(std::floor(rank));
        const double frac = rank - static_cast<double>(lower);
        const auto nth = work.begin() + static_cast<std::ptrdiff_t>(lower);
        std::nth_element(from, nth, work.end());
        double value = *nth;
        if (frac > 0.0 && nth + 1 != work.end())
            value += frac * (*std::min_element(nth + 1, work.end()) - value);
        out[p] = static_cast<float>(value);
        from = nth;  // later ranks are larger: the prefix is settled
    }
    return out;
}

}  // namespace

VolumeInfo describe(const Volume& volume, int histogramBins) {
    if (histogramBins < 1)
        throw InputError(volume.source,
                         "histogram needs at least one bin, got " + std::to_string(histogramBins));
    const auto [lo, hi] = valueRange(volume);  // throws on empty or non-finite data
    VolumeInfo info{};
    info.dims = volume.dims;
    info.spacing = volume.spacing;
    info.origin = volume.origin;
    info.sourceType = volume.sourceType;
    info.minValue = lo;
    info.maxValue = hi;

    const double n = static_cast<double>(volume.data.size());
    double sum = 0.0;
    for (float v : volume.data) sum += v;
    info.mean = sum / n;
    double squares = 0.0;
    for (float v : volume.data) squares += (v - info.mean) * (v - info.mean);
    info.stddev = std::sqrt(squares / n);

    info.percentiles = percentiles(volume.data);

    info.histogram.assign(static_cast<std::size_t>(histogramBins), 0);
    const double range = static_cast<double>(hi) - lo;
    for (float v : volume.data) {
        std::size_t bin = 0;
        if (range > 0.0)
            bin = std::min<std::size_t>(static_cast<std::size_t>((v - lo) / range * histogramBins),
                                        histogramBins - 1);
        ++info.histogram[bin];
    }
    return info;
}

}  // namespace tfs
