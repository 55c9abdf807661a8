// The cached path: one pass stores every ray's potentially visible samples as a classification
// cell and two shading terms; each render is then lookups and compositing only.
#include "tfs/render/ray_cache.h"

#include <algorithm>
#include <cmath>

#include "render_internal.h"
#include "tfs/core/error.h"
#include "tfs/core/parallel.h"
#include "tfs/render/visibility.h"
#include "tfs/tf/lut.h"

namespace tfs {

using namespace render_detail;

namespace {

// Four bytes a sample: a render of a semi-transparent TF streams every cached sample, so the
// cache's size is what a frame costs (memory bandwidth bound).
struct CachedSample {
    std::uint16_t cell;     ///< gradientBin * valueBins + valueBin
    std::uint8_t diffuse;   ///< ShadeTerms::diffuse / diffuseMax * 255
    std::uint8_t specular;  ///< ShadeTerms::specular / specularMax * 255
};
static_assert(sizeof(CachedSample) == 4);

std::uint8_t quantize(float v, float max) {
    const float q = max > 0.0f ? v / max * 255.0f + 0.5f : 0.0f;
    return static_cast<std::uint8_t>(q < 0.0f ? 0.0f : (q > 255.0f ? 255.0f : q));
}

// Consecutive samples of a ray are grouped in blocks with their value-bin range, so a render
// skips in one test every block the TF leaves transparent (e.g. soft tissue under a bone TF).
constexpr int kBlock = 16;
struct BlockRange {
    std::uint16_t minBin, maxBin;
};

struct TileCache {
    Tile tile;
    std::vector<std::uint32_t> begin;       ///< per pixel (row-major in the tile), plus an end
    std::vector<std::uint32_t> blockBegin;  ///< per pixel, into blocks, plus an end
    std::vector<CachedSample> samples;
    std::vector<BlockRange> blocks;
};

// Ranges of the blocks of samples [first, samples.size()).
void addBlocks(TileCache& tc, std::size_t first, int valueBins) {
    for (std::size_t b = first; b < tc.samples.size(); b += kBlock) {
        BlockRange r{0xffff, 0};
        const std::size_t e = std::min(tc.samples.size(), b + kBlock);
        for (std::size_t i = b; i < e; ++i) {
            const auto v = static_cast<std::uint16_t>(tc.samples[i].cell % valueBins);
            r.minBin = std::min(r.minBin, v);
            r.maxBin = std::max(r.maxBin, v);
        }
        tc.blocks.push_back(r);
    }
}

// A run of composited samples: premultiplied colour and transmittance, joinable front to back.
// With K > 0 it also carries what each of K sources' samples put on screen (visibility.h).
template <int K>
struct Segment {
    float r = 0, g = 0, b = 0, t = 1;
    std::array<float, K> seen{};
    void add(const std::array<float, 4>& e, const CachedSample& s, float dScale, float sScale,
             const float* attribution) {
        const float d = s.diffuse * dScale, sp = s.specular * sScale * e[3];
        r += t * (d * e[0] + sp);
        g += t * (d * e[1] + sp);
        b += t * (d * e[2] + sp);
        if constexpr (K > 0) {
            const float w = t * e[3];
            const float* a = attribution + std::size_t(s.cell) * K;
            for (int k = 0; k < K; ++k) seen[k] += w * a[k];
        }
        t *= 1.0f - e[3];
    }
    void append(const Segment& back) {
        r += t * back.r;
        g += t * back.g;
        b += t * back.b;
        if constexpr (K > 0)
            for (int k = 0; k < K; ++k) seen[k] += t * back.seen[k];
        t *= back.t;
    }
};

}  // namespace

struct RayCache::Impl {
    LutDomain domain;
    RenderSettings settings;
    double stepLength = 1, unitDistance = 1;
    float diffuseMax = 1, specularMax = 1;  ///< what the 8-bit shading terms span
    std::vector<TileCache> tiles;
};

RayCache::RayCache(const PreparedVolume& volume, const Camera& camera,
                   const RenderSettings& settings, const LutDomain& domain,
                   const std::vector<std::uint8_t>* support)
    : impl_(std::make_unique<Impl>()) {
    const PreparedVolume::Impl& v = volume.impl();
    const RayGenerator rays(v, camera, settings);
    const std::size_t cells = std::size_t(domain.valueBins) * domain.gradientBins;
    if (support && support->size() != cells)
        throw Error("RayCache: support mask size does not match the LUT domain");
    if (cells > 65536)
        throw Error("RayCache: a LUT domain of " + std::to_string(cells) +
                    " cells exceeds the cache's 16-bit cell index");
    impl_->domain = domain;
    impl_->settings = settings;
    impl_->stepLength = rays.stepLength();
    impl_->unitDistance = unitDistance(v, settings);
    const float weak = weakGradient(v);
    const Shading& sh = settings.shading;
    const float dMax = sh.enabled ? std::max(sh.ambient + sh.diffuse, 1e-6f) : 1.0f;
    const float sMax = sh.enabled ? std::max(sh.specular, 1e-6f) : 1.0f;
    impl_->diffuseMax = dMax;
    impl_->specularMax = sMax;
    const auto tiles = makeTiles(settings.width, settings.height);
    impl_->tiles.resize(tiles.size());
    // Samples in blocks the support leaves out would be dropped: their fetch is skipped. The
    // positions still advance one step at a time, so the cache holds what it did without this.
    const bool skip = support && settings.skipEmptySpace;
    const std::vector<std::uint8_t> unsupported =
        skip ? unsupportedBlocks(v.blocks, domain, *support) : std::vector<std::uint8_t>{};

    parallelFor(static_cast<int>(tiles.size()), settings.threads, [&](int t) {
        TileCache& tc = impl_->tiles[t];
        tc.tile = tiles[t];
        const Tile& tile = tc.tile;
        tc.begin.reserve(std::size_t(tile.x1 - tile.x0) * (tile.y1 - tile.y0) + 1);
        for (int y = tile.y0; y < tile.y1; ++y) {
            for (int x = tile.x0; x < tile.x1; ++x) {
                const std::size_t first = tc.samples.size();
                tc.begin.push_back(static_cast<std::uint32_t>(first));
                tc.blockBegin.push_back(static_cast<std::uint32_t>(tc.blocks.size()));
                const Ray ray = rays.ray(x, y);
                std::array<float, 3> p = ray.start;
                std::array<int, 3> cell;
                for (int k = 0; k < ray.count; ++k) {
                    if (skip && unsupported[blockAt(v.blocks, p, cell)]) {
                        for (int q = 0; q < 3; ++q) p[q] += ray.step[q];
                        continue;
                    }
                    const auto s = fetch(v, p);
                    for (int q = 0; q < 3; ++q) p[q] += ray.step[q];
                    if (s[0] < domain.valueMin || s[0] > domain.valueMax) continue;
                    const int vb = static_cast<int>(domain.valueToBin(s[0]) + 0.5f);
                    const int gb =
                        domain.gradientToBin(std::sqrt(s[1] * s[1] + s[2] * s[2] + s[3] * s[3]));
                    const auto cell = static_cast<std::uint16_t>(gb * domain.valueBins + vb);
                    if (support && !(*support)[cell]) continue;
                    const ShadeTerms st = shade(settings.shading, shadingSample(ray, k, s, weak),
                                                ray.towardEye, weak);
                    tc.samples.push_back(
                        {cell, quantize(st.diffuse, dMax), quantize(st.specular, sMax)});
                }
                addBlocks(tc, first, domain.valueBins);
            }
        }
        tc.begin.push_back(static_cast<std::uint32_t>(tc.samples.size()));
        tc.blockBegin.push_back(static_cast<std::uint32_t>(tc.blocks.size()));
        tc.samples.shrink_to_fit();
        tc.blocks.shrink_to_fit();
    });
}

RayCache::~RayCache() = default;
RayCache::RayCache(RayCache&&) noexcept = default;
RayCache& RayCache::operator=(RayCache&&) noexcept = default;

const LutDomain& RayCache::domain() const { return impl_->domain; }

std::size_t RayCache::sampleCount() const {
    std::size_t n = 0;
    for (const auto& t : impl_->tiles) n += t.samples.size();
    return n;
}

std::size_t RayCache::bytes() const {
    std::size_t n = 0;
    for (const auto& t : impl_->tiles)
        n += t.samples.capacity() * sizeof(CachedSample) +
             t.blocks.capacity() * sizeof(BlockRange) +
             (t.begin.capacity() + t.blockBegin.capacity()) * sizeof(std::uint32_t);
    return n;
}

namespace {

// One ray of the cached render: with K > 0 it also carries what each of K sources put on screen.
template <int K>
Segment<K> compositeRay(const TileCache& tc, std::size_t pixel, const std::array<float, 4>* entries,
                        const std::vector<std::int32_t>& visibleUpTo, float stop, float dScale,
                        float sScale, const float* attribution) {
    const CachedSample* base = tc.samples.data();
    const std::uint32_t end = tc.begin[pixel + 1];
    std::uint32_t b = tc.blockBegin[pixel];
    Segment<K> ray;
    for (std::uint32_t first = tc.begin[pixel]; first < end; first += kBlock, ++b) {
        // A block is one cache line; the stream is memory bound, so ask ahead.
        __builtin_prefetch(base + first + 4 * kBlock);
        const BlockRange r = tc.blocks[b];
        if (visibleUpTo[r.maxBin + 1] == visibleUpTo[r.minBin]) continue;
        const CachedSample* s = base + first;
        if (end - first >= kBlock) {
            // Compositing is associative: the block's two halves are composited as independent
            // chains and then joined, doubling the work in flight.
            Segment<K> lo, hi;
            for (int i = 0; i < kBlock / 2; ++i) {
                lo.add(entries[s[i].cell], s[i], dScale, sScale, attribution);
                hi.add(entries[s[i + kBlock / 2].cell], s[i + kBlock / 2], dScale, sScale,
                       attribution);
            }
            ray.append(lo);
            ray.append(hi);
        } else {
            Segment<K> tail;
            for (const CachedSample* e = base + end; s != e; ++s)  // the ray's last, short block
                tail.add(entries[s->cell], *s, dScale, sScale, attribution);
            ray.append(tail);
        }
        if (ray.t <= 1.0f - stop) break;
    }
    return ray;
}

// The cached render, with K = 0 a plain image; with K > 0 also `visible` from `attribution`
// (padded to K columns per cell) on the pixels visible->step samples.
template <int K>
void composite(const std::vector<TileCache>& tiles, const CompositeTable& table, const LutDomain& d,
               const RenderSettings& settings, float diffuseMax, float specularMax, int threads,
               const float* attribution, int sources, Image& image, VisibleWeights* visible) {
    const float stop = settings.earlyTermination;
    const float dScale = diffuseMax / 255.0f, sScale = specularMax / 255.0f;
    // visibleUpTo[v + 1] - visibleUpTo[lo] = value bins in [lo, v] with opacity in any row.
    const int nv = d.valueBins;
    std::vector<std::int32_t> visibleUpTo(nv + 1, 0);
    for (int v = 0; v < nv; ++v) {
        bool any = false;
        for (int g = 0; g < d.gradientBins && !any; ++g)
            any = table.entries[std::size_t(g) * nv + v][3] > 0.0f;
        visibleUpTo[v + 1] = visibleUpTo[v] + (any ? 1 : 0);
    }
    const std::size_t stride = std::size_t(sources) + 1;
    const int step = visible ? visible->step : 1;

    parallelFor(static_cast<int>(tiles.size()), threads, [&](int t) {
        const TileCache& tc = tiles[t];
        const Tile& tile = tc.tile;
        const auto* entries = table.entries.data();
        std::size_t pixel = 0;
        for (int y = tile.y0; y < tile.y1; ++y) {
            for (int x = tile.x0; x < tile.x1; ++x, ++pixel) {
                if (K == 0 || x % step != 0 || y % step != 0) {
                    const Segment<0> ray = compositeRay<0>(tc, pixel, entries, visibleUpTo, stop,
                                                           dScale, sScale, nullptr);
                    Accumulator{ray.r, ray.g, ray.b, 1.0f - ray.t}.writeTo(image.pixel(x, y),
                                                                           settings.background);
                    continue;
                }
                const Segment<K> ray = compositeRay<K>(tc, pixel, entries, visibleUpTo, stop,
                                                       dScale, sScale, attribution);
                const Accumulator acc{ray.r, ray.g, ray.b, 1.0f - ray.t};
                acc.writeTo(image.pixel(x, y), settings.background);
                if constexpr (K > 0) {
                    float* out =
                        visible->values.data() + (std::size_t(y) * settings.width + x) * stride;
                    float attributed = 0.0f;
                    for (int k = 0; k < sources; ++k) attributed += out[k] = ray.seen[k];
                    out[sources] = std::max(0.0f, acc.a - attributed);
                }
            }
        }
    });
}

}  // namespace

Image RayCache::render(const Lut& lut, int threads) const {
    const VisibilityAttribution none;
    VisibleWeights unused;
    return render(lut, threads, none, unused);
}

Image RayCache::render(const Lut& lut, int threads, const VisibilityAttribution& attribution,
                       VisibleWeights& visible) const {
    const LutDomain& d = impl_->domain;
    if (lut.domain.valueBins != d.valueBins || lut.domain.gradientBins != d.gradientBins ||
        lut.domain.valueMin != d.valueMin || lut.domain.valueMax != d.valueMax ||
        (d.gradientBins > 1 && lut.domain.gradientMax != d.gradientMax))
        throw Error("RayCache::render: the LUT's domain differs from the cache's");
    const CompositeTable table = makeCompositeTable(lut, impl_->stepLength, impl_->unitDistance);
    const RenderSettings& settings = impl_->settings;
    Image image(settings.width, settings.height);
    const int n = threads > 0 ? threads : settings.threads;
    const int sources = attribution.sources;
    if (sources == 0) {
        composite<0>(impl_->tiles, table, d, settings, impl_->diffuseMax, impl_->specularMax, n,
                     nullptr, 0, image, nullptr);
        return image;
    }
    const std::size_t cells = table.entries.size();
    if (attribution.shares.size() != cells * sources)
        throw Error("RayCache::render: the visibility attribution is for another LUT domain");
    if (sources > kMaxVisibilitySources)
        throw Error("RayCache::render: visibility for more than " +
                    std::to_string(kMaxVisibilitySources) + " sources");
    visible.width = settings.width;
    visible.height = settings.height;
    visible.sources = sources;
    // A share over tens of thousands of pixels needs no more than a quarter of them; the search
    // renders thousands of candidates, so only every second ray in x and y carries visibility.
    visible.step = std::int64_t(settings.width) * settings.height >= 128 * 128 ? 2 : 1;
    visible.values.assign(std::size_t(settings.width) * settings.height * (sources + 1), 0.0f);
    // Columns padded to a power of two, so the kernel's loops have a fixed length.
    const int k = sources <= 2 ? 2 : (sources <= 4 ? 4 : 8);
    std::vector<float> padded(cells * k, 0.0f);
    for (std::size_t c = 0; c < cells; ++c)
        for (int q = 0; q < sources; ++q) padded[c * k + q] = attribution.shares[c * sources + q];
    const auto run = [&](auto kernel) {
        kernel(impl_->tiles, table, d, settings, impl_->diffuseMax, impl_->specularMax, n,
               padded.data(), sources, image, &visible);
    };
    if (k == 2)
        run(composite<2>);
    else if (k == 4)
        run(composite<4>);
    else
        run(composite<8>);
    return image;
}

Image RayCache::render(const TransferFunction& tf, int threads) const {
    return render(buildLut(tf, impl_->domain), threads);
}

std::vector<std::uint8_t> opacitySupport(const std::vector<Lut>& luts) {
    if (luts.empty()) return {};
    std::vector<std::uint8_t> support(luts.front().rgba.size(), 0);
    for (const Lut& lut : luts) {
        if (lut.rgba.size() != support.size())
            throw Error("opacitySupport: LUTs on different domains");
        for (std::size_t i = 0; i < support.size(); ++i)
            if (lut.rgba[i][3] > 0.0f) support[i] = 1;
    }
    return support;
}

Image render(const PreparedVolume& volume, const TransferFunction& tf, const Camera& camera,
             const RenderSettings& settings) {
    return render(volume, buildLut(tf, volume.lutDomain(settings, is2D(tf))), camera, settings);
}

}  // namespace tfs
