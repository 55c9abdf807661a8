#include "tfs/render/visibility.h"

#include <algorithm>
#include <mutex>

#include "render_internal.h"
#include "tfs/core/error.h"
#include "tfs/core/parallel.h"

namespace tfs {

using namespace render_detail;

std::vector<double> visibleContribution(const PreparedVolume& volume, const Lut& lut,
                                        const Camera& camera, const RenderSettings& settings,
                                        const Mask* mask) {
    const PreparedVolume::Impl& v = volume.impl();
    const RayGenerator rays(v, camera, settings);
    if (mask && (mask->width != settings.width || mask->height != settings.height))
        throw InputError("feature mask is " + std::to_string(mask->width) + "x" +
                         std::to_string(mask->height) + ", the view is " +
                         std::to_string(settings.width) + "x" + std::to_string(settings.height));
    const CompositeTable table =
        makeCompositeTable(lut, rays.stepLength(), unitDistance(v, settings));
    const LutDomain& dom = table.domain;
    std::vector<double> total(table.entries.size(), 0.0);
    std::mutex merge;
    const auto tiles = makeTiles(settings.width, settings.height);
    parallelFor(static_cast<int>(tiles.size()), settings.threads, [&](int t) {
        std::vector<double> local(table.entries.size(), 0.0);
        const Tile& tile = tiles[t];
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                if (mask && !mask->values[std::size_t(y) * mask->width + x]) continue;
                const Ray ray = rays.ray(x, y);
                std::array<float, 3> p = ray.start;
                float a = 0.0f;
                for (int k = 0; k < ray.count && a < settings.earlyTermination; ++k) {
                    const auto s = fetch(v, p);
                    for (int q = 0; q < 3; ++q) p[q] += ray.step[q];
                    const int vb = static_cast<int>(dom.valueToBin(s[0]) + 0.5f);
                    const int gb =
                        dom.gradientToBin(std::sqrt(s[1] * s[1] + s[2] * s[2] + s[3] * s[3]));
                    const std::size_t cell = std::size_t(gb) * dom.valueBins + vb;
                    const float alpha = table.entries[cell][3];
                    if (alpha <= 0.0f) continue;
                    local[cell] += (1.0f - a) * alpha;
                    a += (1.0f - a) * alpha;
                }
            }
        std::lock_guard lock(merge);
        for (std::size_t i = 0; i < total.size(); ++i) total[i] += local[i];
    });
    return total;
}

Lut restrictToVisible(const Lut& lut, const std::vector<double>& contribution, double share,
                      int spread) {
    if (contribution.size() != lut.rgba.size())
        throw Error("restrictToVisible: contribution does not match the LUT");
    const double peak = *std::max_element(contribution.begin(), contribution.end());
    Lut out = lut;
    const int nv = lut.domain.valueBins;
    for (int g = 0; g < lut.domain.gradientBins; ++g)
        for (int vb = 0; vb < nv; ++vb) {
            bool keep = false;
            for (int d = std::max(0, vb - spread); d <= std::min(nv - 1, vb + spread) && !keep; ++d)
                keep = peak > 0 && contribution[std::size_t(g) * nv + d] >= share * peak;
            if (!keep) out.rgba[std::size_t(g) * nv + vb][3] = 0.0f;
        }
    return out;
}

}  // namespace tfs

namespace tfs {

VisibilityAttribution makeAttribution(const std::vector<Lut>& sourceLuts) {
    if (sourceLuts.empty()) throw Error("makeAttribution: no source LUTs");
    const std::size_t cells = sourceLuts.front().rgba.size();
    for (const Lut& l : sourceLuts)
        if (l.rgba.size() != cells) throw Error("makeAttribution: LUTs on different domains");
    VisibilityAttribution a;
    a.sources = static_cast<int>(sourceLuts.size());
    a.shares.assign(cells * a.sources, 0.0f);
    for (std::size_t c = 0; c < cells; ++c) {
        double total = 0;
        for (const Lut& l : sourceLuts) total += l.rgba[c][3];
        if (total <= 0) continue;
        for (int k = 0; k < a.sources; ++k)
            a.shares[c * a.sources + k] = static_cast<float>(sourceLuts[k].rgba[c][3] / total);
    }
    return a;
}

double VisibleWeights::sum(int k, const Mask* mask) const {
    if (k < 0 || k > sources) throw Error("VisibleWeights::sum: no column " + std::to_string(k));
    if (mask && (mask->width != width || mask->height != height))
        throw Error("VisibleWeights::sum: mask size differs from the image's");
    const std::size_t stride = std::size_t(sources) + 1;
    const int st = std::max(1, step);
    double s = 0;
    for (int y = 0; y < height; y += st)
        for (int x = 0; x < width; x += st) {
            const std::size_t p = std::size_t(y) * width + x;
            if (!mask || mask->values[p]) s += values[p * stride + k];
        }
    return s;
}

std::vector<double> VisibleWeights::shares(const Mask* mask) const {
    std::vector<double> out(sources, 0.0);
    double total = sum(sources, mask);
    for (int k = 0; k < sources; ++k) total += out[k] = sum(k, mask);
    if (total > 0)
        for (double& s : out) s /= total;
    return out;
}

}  // namespace tfs
