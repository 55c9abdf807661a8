#pragma once
// The ray cache's layout, shared by its construction (ray_cache.cpp) and its compositing kernels
// (ray_cache_composite.cpp).
#include <cstdint>
#include <vector>

#include "render_internal.h"
#include "tfs/render/ray_cache.h"

namespace tfs {

namespace render_detail {

// Four bytes a sample: a render of a semi-transparent TF streams every cached sample, so the
// cache's size is what a frame costs (memory bandwidth bound).
struct CachedSample {
    std::uint16_t cell;     ///< gradientBin * valueBins + valueBin
    std::uint8_t diffuse;   ///< ShadeTerms::diffuse / diffuseMax * 255
    std::uint8_t specular;  ///< ShadeTerms::specular / specularMax * 255
};
static_assert(sizeof(CachedSample) == 4);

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

struct RayCacheData {
    LutDomain domain;
    RenderSettings settings;
    double stepLength = 1, unitDistance = 1;
    float diffuseMax = 1, specularMax = 1;  ///< what the 8-bit shading terms span
    std::vector<TileCache> tiles;
};

/// Renders `count` LUTs into images[0, count) and, with an
/// attribution of sources > 0, visible[0, count), in passes of at most `maxLanes` LUTs (and at
/// most what the CPU has registers for). Each image is bit for bit the one a pass for its LUT
/// alone gives. Throws Error as RayCache::render.
void compositeLuts(const RayCacheData& cache, const Lut* const* luts, int count, int threads,
                   const VisibilityAttribution& attribution, Image* images, VisibleWeights* visible,
                   int maxLanes);
/// The most LUTs this CPU composites in one pass: 16 with AVX-512, 8 with AVX2, else 4.
int widestLanes();

}  // namespace render_detail

struct RayCache::Impl : render_detail::RayCacheData {};

}  // namespace tfs
