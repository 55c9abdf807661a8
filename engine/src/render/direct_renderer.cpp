// The direct path: every sample is fetched from the volume, classified and shaded.
#include <cmath>

#include "render_internal.h"
#include "tfs/core/error.h"
#include "tfs/core/parallel.h"
#include "tfs/render/visibility.h"

namespace tfs {

using namespace render_detail;

namespace {

// `attribution` and `visible` are both null (a plain render) or both set.
Image renderDirect(const PreparedVolume& volume, const Lut& lut, const Camera& camera,
                   const RenderSettings& settings, const VisibilityAttribution* attribution,
                   VisibleWeights* visible) {
    const PreparedVolume::Impl& v = volume.impl();
    const RayGenerator rays(v, camera, settings);
    if (lut.rgba.size() != std::size_t(lut.domain.valueBins) * lut.domain.gradientBins)
        throw Error("render: LUT size does not match its domain");
    const CompositeTable table =
        makeCompositeTable(lut, rays.stepLength(), unitDistance(v, settings));
    const LutDomain& dom = table.domain;
    const float weak = weakGradient(v);
    const float stop = settings.earlyTermination;
    Image image(settings.width, settings.height);
    const auto tiles = makeTiles(settings.width, settings.height);
    const int sources = attribution ? attribution->sources : 0;
    const std::size_t stride = std::size_t(sources) + 1;
    if (attribution) {
        if (attribution->shares.size() != table.entries.size() * sources)
            throw Error("render: the visibility attribution is for another LUT domain");
        visible->width = settings.width;
        visible->height = settings.height;
        visible->sources = sources;
        visible->values.assign(std::size_t(settings.width) * settings.height * stride, 0.0f);
    }

    parallelFor(static_cast<int>(tiles.size()), settings.threads, [&](int t) {
        const Tile& tile = tiles[t];
        for (int y = tile.y0; y < tile.y1; ++y) {
            for (int x = tile.x0; x < tile.x1; ++x) {
                const Ray ray = rays.ray(x, y);
                Accumulator acc;
                std::array<float, 3> p = ray.start;
                for (int k = 0; k < ray.count && acc.a < stop; ++k) {
                    const auto s = fetch(v, p);
                    for (int q = 0; q < 3; ++q) p[q] += ray.step[q];
                    // Linear interpolation between value bins; nearest gradient bin.
                    const float fb = dom.valueToBin(s[0]);
                    const int b0 = static_cast<int>(fb);
                    const int b1 = b0 + 1 < dom.valueBins ? b0 + 1 : b0;
                    const float f = fb - b0;
                    const int g =
                        dom.gradientToBin(std::sqrt(s[1] * s[1] + s[2] * s[2] + s[3] * s[3]));
                    const auto& e0 = table.entries[std::size_t(g) * dom.valueBins + b0];
                    const auto& e1 = table.entries[std::size_t(g) * dom.valueBins + b1];
                    const std::array<float, 4> e{
                        e0[0] + f * (e1[0] - e0[0]), e0[1] + f * (e1[1] - e0[1]),
                        e0[2] + f * (e1[2] - e0[2]), e0[3] + f * (e1[3] - e0[3])};
                    if (e[3] <= 0.0f) continue;
                    if (attribution) {
                        // The sample's weight on screen, split like its two bins' opacity.
                        float* out =
                            visible->values.data() + (std::size_t(y) * settings.width + x) * stride;
                        const float* a0 = attribution->shares.data() +
                                          (std::size_t(g) * dom.valueBins + b0) * sources;
                        const float* a1 = attribution->shares.data() +
                                          (std::size_t(g) * dom.valueBins + b1) * sources;
                        // e[3] = w0 + w1: each bin's part of the sample's opacity.
                        const float seen = 1.0f - acc.a;
                        const float w0 = (1.0f - f) * e0[3] * seen, w1 = f * e1[3] * seen;
                        float attributed = 0.0f;
                        for (int q = 0; q < sources; ++q) {
                            const float share = w0 * a0[q] + w1 * a1[q];
                            out[q] += share;
                            attributed += share;
                        }
                        out[sources] += (1.0f - acc.a) * e[3] - attributed;
                    }
                    acc.add(e, shade(settings.shading, shadingSample(ray, k, s, weak),
                                     ray.towardEye, weak));
                }
                acc.writeTo(image.pixel(x, y), settings.background);
            }
        }
    });
    return image;
}

}  // namespace

Image render(const PreparedVolume& volume, const Lut& lut, const Camera& camera,
             const RenderSettings& settings) {
    return renderDirect(volume, lut, camera, settings, nullptr, nullptr);
}

Image render(const PreparedVolume& volume, const Lut& lut, const Camera& camera,
             const RenderSettings& settings, const VisibilityAttribution& attribution,
             VisibleWeights& visible) {
    return renderDirect(volume, lut, camera, settings, &attribution, &visible);
}

}  // namespace tfs
