// The direct path: every sample is fetched from the volume, classified and shaded.
#include <algorithm>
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

    // Blocks the TF leaves transparent are stepped over; the reference (skipEmptySpace off)
    // visits every sample, and both give the same image.
    const bool skip = settings.skipEmptySpace;
    const std::vector<std::uint8_t> transparent =
        skip ? transparentBlocks(v.blocks, table) : std::vector<std::uint8_t>{};
    const BlockGrid& grid = v.blocks;
    // A 1D TF classifies by value alone: the gradient is fetched only for samples it shows,
    // and only when they are shaded.
    const bool oneD = dom.gradientBins <= 1;
    const bool shaded = settings.shading.enabled;
    const int power = wholePower(settings.shading.specularPower);

    parallelFor(static_cast<int>(tiles.size()), settings.threads, [&](int t) {
        const Tile& tile = tiles[t];
        for (int y = tile.y0; y < tile.y1; ++y) {
            for (int x = tile.x0; x < tile.x1; ++x) {
                const Ray ray = rays.ray(x, y);
                Accumulator acc;
                for (int k = 0; k < ray.count && acc.a < stop;) {
                    const std::array<float, 3> p{ray.start[0] + float(k) * ray.step[0],
                                                 ray.start[1] + float(k) * ray.step[1],
                                                 ray.start[2] + float(k) * ray.step[2]};
                    if (skip) {
                        std::array<int, 3> cell;
                        if (transparent[blockAt(grid, p, cell)]) {
                            k += 1 + stepsInsideBlock(grid, p, ray.step, cell);
                            continue;
                        }
                    }
                    ++k;
                    std::array<float, 4> s{};
                    if (oneD)
                        s[0] = fetchValue(v, p);
                    else
                        s = fetch(v, p);
                    // Linear interpolation between value bins; nearest gradient bin.
                    const float fb = dom.valueToBin(s[0]);
                    const int b0 = static_cast<int>(fb);
                    const int b1 = b0 + 1 < dom.valueBins ? b0 + 1 : b0;
                    const float f = fb - b0;
                    const int g =
                        oneD
                            ? 0
                            : dom.gradientToBin(std::sqrt(s[1] * s[1] + s[2] * s[2] + s[3] * s[3]));
                    const auto& e0 = table.entries[std::size_t(g) * dom.valueBins + b0];
                    const auto& e1 = table.entries[std::size_t(g) * dom.valueBins + b1];
                    const std::array<float, 4> e{
                        e0[0] + f * (e1[0] - e0[0]), e0[1] + f * (e1[1] - e0[1]),
                        e0[2] + f * (e1[2] - e0[2]), e0[3] + f * (e1[3] - e0[3])};
                    if (e[3] <= 0.0f) continue;
                    if (oneD && shaded) s = fetch(v, p);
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
                    acc.add(e, shade(settings.shading, s, ray.towardEye, weak, power));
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
