// The cached path: one pass stores every ray's potentially visible samples as a classification
// cell and two shading terms; each render is then lookups and compositing only.
#include "tfs/render/ray_cache.h"

#include <algorithm>
#include <cmath>

#include "ray_cache_internal.h"
#include "tfs/core/error.h"
#include "tfs/core/parallel.h"
#include "tfs/render/visibility.h"
#include "tfs/tf/lut.h"

namespace tfs {

using namespace render_detail;

namespace {

std::uint8_t quantize(float v, float max) {
    const float q = max > 0.0f ? v / max * 255.0f + 0.5f : 0.0f;
    return static_cast<std::uint8_t>(q < 0.0f ? 0.0f : (q > 255.0f ? 255.0f : q));
}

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

}  // namespace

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

namespace tfs {

struct RayCacheStore::Entry {
    const PreparedVolume* volume;
    Camera camera;
    RenderSettings settings;
    LutDomain domain;
    bool supported;
    std::vector<std::uint8_t> support;
    std::shared_ptr<const RayCache> cache;
};

RayCacheStore::RayCacheStore(std::size_t capacity)
    : capacity_(std::max<std::size_t>(1, capacity)) {}
RayCacheStore::~RayCacheStore() = default;

std::shared_ptr<const RayCache> RayCacheStore::get(const PreparedVolume& volume,
                                                   const Camera& camera,
                                                   const RenderSettings& settings,
                                                   const LutDomain& domain,
                                                   const std::vector<std::uint8_t>* support) {
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
        if (it->volume != &volume || !(it->camera == camera) || !(it->settings == settings) ||
            !(it->domain == domain) || it->supported != (support != nullptr) ||
            (support && it->support != *support))
            continue;
        Entry hit = std::move(*it);
        entries_.erase(it);
        entries_.push_back(std::move(hit));
        return entries_.back().cache;
    }
    auto cache = std::make_shared<const RayCache>(volume, camera, settings, domain, support);
    ++builds_;
    if (entries_.size() >= capacity_) entries_.erase(entries_.begin());
    entries_.push_back({&volume, camera, settings, domain, support != nullptr,
                        support ? *support : std::vector<std::uint8_t>{}, cache});
    return cache;
}

}  // namespace tfs
