// The direct path: every sample is fetched from the volume, classified and shaded, except where
// a block of the volume holds only values the TF leaves transparent: those are stepped over.
#include <algorithm>
#include <cmath>

#include "render_internal.h"
#include "tfs/core/error.h"
#include "tfs/core/parallel.h"
#include "tfs/render/visibility.h"

namespace tfs {

using namespace render_detail;

namespace {

// What every ray of one render shares. `attribution` and `visible` are both null (a plain
// render) or both set.
class DirectPass {
  public:
    DirectPass(const PreparedVolume::Impl& v, const RenderSettings& settings,
               const CompositeTable& table, const VisibilityAttribution* attribution,
               VisibleWeights* visible)
        : v_(v),
          settings_(settings),
          table_(table),
          dom_(table.domain),
          attribution_(attribution),
          visible_(visible),
          sources_(attribution ? attribution->sources : 0),
          weak_(weakGradient(v)),
          oneD_(dom_.gradientBins <= 1),
          power_(wholePower(settings.shading.specularPower)),
          binScale_((dom_.valueBins - 1) / (dom_.valueMax - dom_.valueMin)) {
        // The reference (skipEmptySpace off) visits every sample; both give the same image.
        // Opacity alone per value bin (any gradient bin), 4 bytes a bin so that it stays in the
        // first-level cache: most samples that get this far are still transparent.
        if (oneD_) {
            alpha_.resize(dom_.valueBins);
            for (int b = 0; b < dom_.valueBins; ++b) alpha_[b] = table.entries[b][3];
        }
        if (settings.skipEmptySpace) {
            fine_ = fineLevel(v.blocks, transparentBlocks(v.blocks, table));
            coarse_ = coarseLevel(fine_, 2);  // 32 cells a block
            box_ = visibleBox(v.blocks, fine_.skipped);
        }
    }

    // Front to back along the ray of pixel (x, y).
    Accumulator cast(const Ray& ray, int x, int y) const {
        Accumulator acc;
        const float stop = settings_.earlyTermination;
        const auto inverse = inverseSteps(ray.step);
        int first = 0, last = ray.count;
        const bool skip = !fine_.skipped.empty();
        if (skip) clipToBox(box_, ray.start, ray.step, first, last);
        for (int k = first; k < last && acc.a < stop;) {
            // Samples [k, end) share a block: one test for all of them.
            int end = last;
            if (skip) {
                const auto p = position(ray, k);
                const std::array<int, 3> cell = cellAt(v_.blocks, p);
                if (coarse_.skipped[coarse_.index(cell)]) {
                    k += 1 + stepsInsideBlock(coarse_, p, inverse, cell);
                    continue;
                }
                const int n = 1 + stepsInsideBlock(fine_, p, inverse, cell);
                if (fine_.skipped[fine_.index(cell)]) {
                    k += n;
                    continue;
                }
                end = std::min(last, k + n);
            }
            if (!oneD_) {
                for (; k < end && acc.a < stop; ++k)
                    sample(ray, k, position(ray, k), 0.0f, x, y, acc);
                continue;
            }
            // Values first, a batch at a time: their fetches do not wait on each other or on
            // the branches of compositing, so the memory accesses overlap.
            while (k < end && acc.a < stop) {
                constexpr int kBatch = 8;
                const int m = std::min(kBatch, end - k);
                float values[kBatch];
                for (int i = 0; i < m; ++i) values[i] = fetchValue(v_, position(ray, k + i));
                for (int i = 0; i < m && acc.a < stop; ++i)
                    sample(ray, k + i, position(ray, k + i), values[i], x, y, acc);
                k += m;
            }
        }
        return acc;
    }

  private:
    // LutDomain::valueToBin with the division taken out of the loop: a bin coordinate can
    // differ from it in the last bit, which the blocks' bin margin covers.
    [[nodiscard]] float valueToBin(float v) const {
        const float t = (v - dom_.valueMin) * binScale_;
        const float top = float(dom_.valueBins - 1);
        return t > 0.0f ? (t < top ? t : top) : 0.0f;
    }

    static std::array<float, 3> position(const Ray& ray, int k) {
        return {ray.start[0] + float(k) * ray.step[0], ray.start[1] + float(k) * ray.step[1],
                ray.start[2] + float(k) * ray.step[2]};
    }

    // Sample `k` of the ray at `p`; `value`: its fetchValue for a 1D TF (unused for 2D TFs,
    // which fetch here).
    [[gnu::always_inline]] void sample(const Ray& ray, int k, const std::array<float, 3>& p,
                                       float value, int x, int y, Accumulator& acc) const {
        // A 1D TF classifies by value alone: the gradient is fetched only for samples it shows,
        // and only when they are shaded.
        std::array<float, 4> s{};
        if (oneD_)
            s[0] = value;
        else
            s = fetch(v_, p);
        // Linear interpolation between value bins; nearest gradient bin.
        const float fb = valueToBin(s[0]);
        const int b0 = static_cast<int>(fb);
        const int b1 = b0 + 1 < dom_.valueBins ? b0 + 1 : b0;
        if (oneD_ && alpha_[b0] <= 0.0f && alpha_[b1] <= 0.0f) return;  // e[3] below is 0
        const float f = fb - b0;
        const int g =
            oneD_ ? 0 : dom_.gradientToBin(std::sqrt(s[1] * s[1] + s[2] * s[2] + s[3] * s[3]));
        const std::size_t c0 = std::size_t(g) * dom_.valueBins + b0;
        const std::size_t c1 = std::size_t(g) * dom_.valueBins + b1;
        const auto& e0 = table_.entries[c0];
        const auto& e1 = table_.entries[c1];
        const std::array<float, 4> e{e0[0] + f * (e1[0] - e0[0]), e0[1] + f * (e1[1] - e0[1]),
                                     e0[2] + f * (e1[2] - e0[2]), e0[3] + f * (e1[3] - e0[3])};
        if (e[3] <= 0.0f) return;
        if (oneD_ && settings_.shading.enabled) s = fetch(v_, p);
        if (attribution_) attribute(x, y, c0, c1, f, e0[3], e1[3], e[3], acc.a);
        acc.add(e, shade(settings_.shading, shadingSample(ray, k, s, weak_), ray.towardEye, weak_,
                         power_));
    }

    // The sample's weight on screen, split like its two bins' opacity (e = w0 + w1).
    void attribute(int x, int y, std::size_t c0, std::size_t c1, float f, float a0, float a1,
                   float e, float seenBefore) const {
        const std::size_t stride = std::size_t(sources_) + 1;
        float* out = visible_->values.data() + (std::size_t(y) * settings_.width + x) * stride;
        const float* s0 = attribution_->shares.data() + c0 * sources_;
        const float* s1 = attribution_->shares.data() + c1 * sources_;
        const float seen = 1.0f - seenBefore;
        const float w0 = (1.0f - f) * a0 * seen, w1 = f * a1 * seen;
        float attributed = 0.0f;
        for (int q = 0; q < sources_; ++q) {
            const float share = w0 * s0[q] + w1 * s1[q];
            out[q] += share;
            attributed += share;
        }
        out[sources_] += seen * e - attributed;
    }

    const PreparedVolume::Impl& v_;
    const RenderSettings& settings_;
    const CompositeTable& table_;
    const LutDomain& dom_;
    const VisibilityAttribution* attribution_;
    VisibleWeights* visible_;
    int sources_;
    float weak_;
    bool oneD_;
    int power_;
    float binScale_;
    std::vector<float> alpha_;  ///< opacity per value bin (1D TFs)
    SkipLevel fine_, coarse_;   ///< blocks the TF leaves transparent; empty = no skipping
    VisibleBox box_;            ///< around the blocks not skipped
};

Image renderDirect(const PreparedVolume& volume, const Lut& lut, const Camera& camera,
                   const RenderSettings& settings, const VisibilityAttribution* attribution,
                   VisibleWeights* visible) {
    const PreparedVolume::Impl& v = volume.impl();
    const RayGenerator rays(v, camera, settings);
    if (lut.rgba.size() != std::size_t(lut.domain.valueBins) * lut.domain.gradientBins)
        throw Error("render: LUT size does not match its domain");
    const CompositeTable table =
        makeCompositeTable(lut, rays.stepLength(), unitDistance(v, settings));
    Image image(settings.width, settings.height);
    const auto tiles = makeTiles(settings.width, settings.height);
    if (attribution) {
        const int sources = attribution->sources;
        if (attribution->shares.size() != table.entries.size() * sources)
            throw Error("render: the visibility attribution is for another LUT domain");
        visible->width = settings.width;
        visible->height = settings.height;
        visible->sources = sources;
        visible->values.assign(std::size_t(settings.width) * settings.height * (sources + 1), 0.0f);
    }
    const DirectPass pass(v, settings, table, attribution, visible);
    parallelFor(static_cast<int>(tiles.size()), settings.threads, [&](int t) {
        const Tile& tile = tiles[t];
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x)
                pass.cast(rays.ray(x, y), x, y).writeTo(image.pixel(x, y), settings.background);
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
