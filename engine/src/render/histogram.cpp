#include "tfs/render/histogram.h"

#include <algorithm>
#include <cmath>

#include "render_internal.h"

namespace tfs {

ValueGradientHistogram valueGradientHistogram(const PreparedVolume& volume, double valueMin,
                                              double valueMax, double gradientMax, int valueBins,
                                              int gradientBins) {
    ValueGradientHistogram h;
    if (valueBins < 1 || gradientBins < 1) return h;
    h.valueBins = valueBins;
    h.gradientBins = gradientBins;
    h.counts.assign(static_cast<std::size_t>(valueBins) * gradientBins, 0);
    const double vSpan = valueMax > valueMin ? valueMax - valueMin : 1.0;
    const double gTop = gradientMax > 0 ? gradientMax : 1.0;
    const auto& impl = volume.impl();
    for (std::size_t i = 0, n = impl.volume.voxelCount(); i < n; ++i) {
        const auto s = render_detail::voxelSample(impl, i);
        const double g = std::sqrt(double(s[1]) * s[1] + double(s[2]) * s[2] + double(s[3]) * s[3]);
        const double x = (s[0] - valueMin) / vSpan;
        if (g > gTop || x < 0 || x > 1) continue;
        const int gb = std::min(gradientBins - 1, static_cast<int>(g / gTop * gradientBins));
        const int vb = std::min(valueBins - 1, static_cast<int>(x * valueBins));
        ++h.counts[static_cast<std::size_t>(gb) * valueBins + vb];
    }
    return h;
}

}  // namespace tfs
