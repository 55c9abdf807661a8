// The cached path's compositing: per ray, its cached samples looked up in the LUT's composite
// table and blended front to back. One kernel serves one LUT (W = 1, scalar) and batches of LUTs
// (W = 4, 8 or 16 lanes, one LUT a lane): the search scores populations of candidates on one cache,
// and a render of a translucent candidate streams all 20-odd MiB of it, so streaming it once for
// several candidates is most of the saving. Every lane does the scalar kernel's operations in
// the scalar kernel's order, so a batched image is bit for bit the single one.
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

#include "ray_cache_internal.h"
#include "tfs/core/error.h"
#include "tfs/core/parallel.h"
#include "tfs/render/visibility.h"
#include "tfs/tf/lut.h"

// The 8-lane type is passed and returned by value between inlined helpers of this file only;
// GCC warns that its ABI would differ with AVX on, which no caller outside sees.
#pragma GCC diagnostic ignored "-Wpsabi"

// The 8-lane kernel is compiled for AVX2 (chosen at run time) by inlining everything below into
// one function with that target; what is not inlined would run 8 lanes in the generic ISA.
#define TFS_INLINE [[gnu::always_inline]] inline
#if defined(__x86_64__) || defined(__i386__)
#define TFS_TARGET(isa) __attribute__((target(isa)))
#define TFS_CPU_HAS(isa) __builtin_cpu_supports(isa)
#else  // elsewhere the wide kernels are the generic ones, and never chosen
#define TFS_TARGET(isa)
#define TFS_CPU_HAS(isa) false
#endif

namespace tfs::render_detail {
namespace {

// Lanes: F holds one float per LUT, M a mask of finished lanes (GCC/Clang vector extensions; on
// plain x86-64 an 8-lane vector is two SSE registers).
typedef float Float4 __attribute__((vector_size(16)));
typedef float Float8 __attribute__((vector_size(32)));
typedef float Float16 __attribute__((vector_size(64)));
typedef std::int32_t Mask4 __attribute__((vector_size(16)));
typedef std::int32_t Mask8 __attribute__((vector_size(32)));
typedef std::int32_t Mask16 __attribute__((vector_size(64)));

template <class FloatLanes, class MaskLanes, int W>
struct VectorLanes {
    using F = FloatLanes;
    using M = MaskLanes;
    TFS_INLINE static bool all(M m) {
        std::int32_t a = -1;
        for (int i = 0; i < W; ++i) a &= m[i];
        return a != 0;
    }
    TFS_INLINE static float lane(F v, int i) { return v[i]; }
    /// Lanes from `count` on set: lanes without a LUT count as terminated from the start.
    TFS_INLINE static M from(int count) {
        M m{};
        for (int i = count; i < W; ++i) m[i] = -1;
        return m;
    }
};

template <int W>
struct Lanes;
template <>
struct Lanes<1> {
    using F = float;
    using M = bool;
    TFS_INLINE static bool all(M m) { return m; }
    TFS_INLINE static float lane(F v, int) { return v; }
    TFS_INLINE static M from(int) { return false; }
};
template <>
struct Lanes<4> : VectorLanes<Float4, Mask4, 4> {};
template <>
struct Lanes<8> : VectorLanes<Float8, Mask8, 8> {};
template <>
struct Lanes<16> : VectorLanes<Float16, Mask16, 16> {};

// Lane-wise select (a plain one for W = 1).
template <class F, class M>
TFS_INLINE F keep(M done, F old, F fresh) {
    return done ? old : fresh;
}

// The 8-bit shading terms as floats, so a sample's two terms are two loads, not two conversions
// and products: the same products, made once.
struct Shades {
    std::array<float, 256> diffuse, specular;
    Shades(float dScale, float sScale) {
        for (int i = 0; i < 256; ++i) {
            diffuse[i] = std::uint8_t(i) * dScale;
            specular[i] = std::uint8_t(i) * sScale;
        }
    }
};

// A run of composited samples: premultiplied colour and transmittance, joinable front to back.
// With K > 0 it also carries what each of K sources' samples put on screen (visibility.h).
// `e` points at a cell's four channels (a r, a g, a b, a), each holding W lanes.
template <int K, int W>
struct Segment {
    using F = typename Lanes<W>::F;
    F r{}, g{}, b{}, t = F{} + 1.0f;
    std::array<F, K> seen{};
    TFS_INLINE void add(const F* e, const CachedSample& s, const Shades& shades,
                        const float* attribution) {
        const float d = shades.diffuse[s.diffuse];
        const F sp = shades.specular[s.specular] * e[3];
        r += t * (d * e[0] + sp);
        g += t * (d * e[1] + sp);
        b += t * (d * e[2] + sp);
        if constexpr (K > 0) {
            const F w = t * e[3];
            const float* a = attribution + std::size_t(s.cell) * K;
            for (int k = 0; k < K; ++k) seen[k] += w * a[k];
        }
        t *= 1.0f - e[3];
    }
    TFS_INLINE void append(const Segment& back) {
        r += t * back.r;
        g += t * back.g;
        b += t * back.b;
        if constexpr (K > 0)
            for (int k = 0; k < K; ++k) seen[k] += t * back.seen[k];
        t *= back.t;
    }
    /// Takes `fresh`'s lanes except those `done`.
    TFS_INLINE void update(typename Lanes<W>::M done, const Segment& fresh) {
        r = keep(done, r, fresh.r);
        g = keep(done, g, fresh.g);
        b = keep(done, b, fresh.b);
        t = keep(done, t, fresh.t);
        for (int k = 0; k < K; ++k) seen[k] = keep(done, seen[k], fresh.seen[k]);
    }
};

// One ray of the cached render against W LUTs. A block no lane can see is skipped; a block only
// some lanes see is composited in all of them, which leaves the others unchanged to the bit
// (their entries there are all zero). A lane whose ray has terminated keeps its value.
template <int K, int W>
TFS_INLINE Segment<K, W> compositeRay(const TileCache& tc, std::size_t pixel,
                                      const typename Lanes<W>::F* table,
                                      const std::vector<std::int32_t>& visibleUpTo, float stop,
                                      const Shades& shades, const float* attribution,
                                      typename Lanes<W>::M unused) {
    using L = Lanes<W>;
    const CachedSample* base = tc.samples.data();
    const std::uint32_t end = tc.begin[pixel + 1];
    std::uint32_t b = tc.blockBegin[pixel];
    const typename L::F limit = typename L::F{} + (1.0f - stop);
    Segment<K, W> ray;
    typename L::M done = unused;
    for (std::uint32_t first = tc.begin[pixel]; first < end; first += kBlock, ++b) {
        // A block is one cache line; the stream is memory bound, so ask ahead.
        __builtin_prefetch(base + first + 4 * kBlock);
        const BlockRange r = tc.blocks[b];
        if (visibleUpTo[r.maxBin + 1] == visibleUpTo[r.minBin]) continue;
        const CachedSample* s = base + first;
        Segment<K, W> next = ray;
        if (end - first >= kBlock) {
            // Compositing is associative: the block's two halves are composited as independent
            // chains and then joined, doubling the work in flight.
            Segment<K, W> lo, hi;
            for (int i = 0; i < kBlock / 2; ++i) {
                const CachedSample& u = s[i];
                const CachedSample& v = s[i + kBlock / 2];
                lo.add(table + std::size_t(u.cell) * 4, u, shades, attribution);
                hi.add(table + std::size_t(v.cell) * 4, v, shades, attribution);
            }
            next.append(lo);
            next.append(hi);
        } else {
            Segment<K, W> tail;
            for (const CachedSample* e = base + end; s != e; ++s)  // the ray's last, short block
                tail.add(table + std::size_t(s->cell) * 4, *s, shades, attribution);
            next.append(tail);
        }
        ray.update(done, next);
        done = done | (ray.t <= limit);
        if (L::all(done)) break;
    }
    return ray;
}

struct Pass {
    const RayCacheData& cache;
    const std::vector<std::int32_t>& visibleUpTo;
    const Shades& shades;
    int threads;
    const float* attribution;  ///< padded to K columns per cell; null without visibility
    int sources;
    int count;  ///< lanes in use
    Image* images;
    VisibleWeights* visible;  ///< one per lane in use; null without visibility
};

template <int K, int W>
TFS_INLINE void writeRay(const Pass& pass, const Segment<K, W>& ray, int x, int y) {
    using L = Lanes<W>;
    const RenderSettings& settings = pass.cache.settings;
    const std::size_t stride = std::size_t(pass.sources) + 1;
    for (int c = 0; c < pass.count; ++c) {
        const Accumulator acc{L::lane(ray.r, c), L::lane(ray.g, c), L::lane(ray.b, c),
                              1.0f - L::lane(ray.t, c)};
        acc.writeTo(pass.images[c].pixel(x, y), settings.background);
        if constexpr (K > 0) {
            float* out =
                pass.visible[c].values.data() + (std::size_t(y) * settings.width + x) * stride;
            float attributed = 0.0f;
            for (int k = 0; k < pass.sources; ++k) attributed += out[k] = L::lane(ray.seen[k], c);
            out[pass.sources] = std::max(0.0f, acc.a - attributed);
        }
    }
}

// One tile of the cached render of `pass.count` LUTs; with K > 0 also their visible weights from
// the attribution on the pixels visible->step samples.
template <int K, int W>
TFS_INLINE void compositeTile(const Pass& pass, const typename Lanes<W>::F* table, int t) {
    const RayCacheData& cache = pass.cache;
    const float stop = cache.settings.earlyTermination;
    const int step = K > 0 ? pass.visible[0].step : 1;
    const TileCache& tc = cache.tiles[t];
    const Tile& tile = tc.tile;
    const typename Lanes<W>::M unused = Lanes<W>::from(pass.count);
    std::size_t pixel = 0;
    for (int y = tile.y0; y < tile.y1; ++y) {
        for (int x = tile.x0; x < tile.x1; ++x, ++pixel) {
            if (K == 0 || x % step != 0 || y % step != 0)
                writeRay(pass,
                         compositeRay<0, W>(tc, pixel, table, pass.visibleUpTo, stop, pass.shades,
                                            nullptr, unused),
                         x, y);
            else
                writeRay(pass,
                         compositeRay<K, W>(tc, pixel, table, pass.visibleUpTo, stop, pass.shades,
                                            pass.attribution, unused),
                         x, y);
        }
    }
}

template <int K, int W>
void compositeTileGeneric(const Pass& pass, const typename Lanes<W>::F* table, int t) {
    compositeTile<K, W>(pass, table, t);
}

template <int K>
TFS_TARGET("avx2")
void compositeTileAvx2(const Pass& pass, const typename Lanes<8>::F* table, int t) {
    compositeTile<K, 8>(pass, table, t);
}

template <int K>
TFS_TARGET("avx512f")
void compositeTileAvx512(const Pass& pass, const typename Lanes<16>::F* table, int t) {
    compositeTile<K, 16>(pass, table, t);
}

template <int K, int W>
void composite(const Pass& pass, const typename Lanes<W>::F* table) {
    parallelFor(static_cast<int>(pass.cache.tiles.size()), pass.threads, [&](int t) {
        if constexpr (W == 16)
            compositeTileAvx512<K>(pass, table, t);
        else if constexpr (W == 8)
            compositeTileAvx2<K>(pass, table, t);
        else
            compositeTileGeneric<K, W>(pass, table, t);
    });
}

template <int W>
void compositeWith(const Pass& pass, int columns, const typename Lanes<W>::F* table) {
    switch (columns) {
        case 0:
            return composite<0, W>(pass, table);
        case 2:
            return composite<2, W>(pass, table);
        case 4:
            return composite<4, W>(pass, table);
        default:
            return composite<8, W>(pass, table);
    }
}

// The tables' lanes interleaved per cell and channel; lanes without a LUT stay zero
// (transparent). A struct, because std::vector ignores a vector type's alignment attribute and
// the default target aligns an 8-lane type to 16 bytes only.
template <int W>
struct alignas(sizeof(float) * W) CellLanes {
    typename Lanes<W>::F channel[4];
};
template <int W>
std::vector<CellLanes<W>> interleave(const std::vector<CompositeTable>& tables) {
    std::vector<CellLanes<W>> out(tables.front().entries.size(), CellLanes<W>{});
    for (std::size_t c = 0; c < out.size(); ++c)
        for (int q = 0; q < 4; ++q)
            for (std::size_t l = 0; l < tables.size(); ++l)
                out[c].channel[q][l] = tables[l].entries[c][q];
    return out;
}

}  // namespace

int widestLanes() {
    // Eight lanes want AVX2's registers, sixteen AVX-512's; without them a batch is split into
    // passes the CPU has registers for (measured: an 8-lane pass in SSE registers took 37 ms,
    // a 4-lane one 8).
    static const int widest = TFS_CPU_HAS("avx512f") ? 16 : (TFS_CPU_HAS("avx2") ? 8 : 4);
    return widest;
}

void compositeLuts(const RayCacheData& cache, const Lut* const* luts, int count, int threads,
                   const VisibilityAttribution& attribution, Image* images, VisibleWeights* visible,
                   int maxLanes) {
    if (count < 1) return;
    if (attribution.sources < 0)
        throw Error("RayCache::render: a visibility attribution with a negative source count");
    // A lane is tested for termination after blocks only other lanes see, where its
    // transmittance is still 1: with a stop at or below 0 (1 - stop >= 1) that would end it
    // before its first sample, where its own render ends after its first visible block.
    const bool stopsAtOnce = 1.0f - cache.settings.earlyTermination >= 1.0f;
    // The interleaved table holds 16 bytes a cell and lane; past 2 MiB its lookups leave the
    // second-level cache (a 2D TF's 65,536 cells take 1 MiB a lane).
    const std::size_t cells = std::size_t(cache.domain.valueBins) * cache.domain.gradientBins;
    if (cells == 0) throw Error("RayCache::render: a LUT domain without cells");
    const int fits = int(std::clamp<std::size_t>((std::size_t(2) << 20) / (cells * 16), 1, 16));
    const int widest =
        stopsAtOnce ? 1 : std::clamp(std::min({maxLanes, widestLanes(), fits}), 1, 16);
    if (count > widest) {
        // Passes of the widths the kernels have (1, 4, 8, 16).
        const int width = widest >= 16 ? 16 : (widest >= 8 ? 8 : (widest >= 4 ? 4 : 1));
        for (int first = 0; first < count; first += width)
            compositeLuts(cache, luts + first, std::min(width, count - first), threads, attribution,
                          images + first, visible ? visible + first : nullptr, width);
        return;
    }
    const LutDomain& d = cache.domain;
    const RenderSettings& settings = cache.settings;
    std::vector<CompositeTable> tables;
    for (int l = 0; l < count; ++l) {
        const LutDomain& ld = luts[l]->domain;
        if (ld.valueBins != d.valueBins || ld.gradientBins != d.gradientBins ||
            ld.valueMin != d.valueMin || ld.valueMax != d.valueMax ||
            (d.gradientBins > 1 && ld.gradientMax != d.gradientMax))
            throw Error("RayCache::render: the LUT's domain differs from the cache's");
        tables.push_back(makeCompositeTable(*luts[l], cache.stepLength, cache.unitDistance));
    }
    const int sources = attribution.sources;
    if (sources > 0 && attribution.shares.size() != cells * sources)
        throw Error("RayCache::render: the visibility attribution is for another LUT domain");
    if (sources > RayCache::kMaxVisibilitySources)
        throw Error("RayCache::render: visibility for more than " +
                    std::to_string(RayCache::kMaxVisibilitySources) + " sources");

    // visibleUpTo[v + 1] - visibleUpTo[lo] = value bins in [lo, v] with opacity in any row of any
    // of the tables.
    const int nv = d.valueBins;
    std::vector<std::int32_t> visibleUpTo(nv + 1, 0);
    for (int v = 0; v < nv; ++v) {
        bool any = false;
        for (const CompositeTable& table : tables)
            for (int g = 0; g < d.gradientBins && !any; ++g)
                any = table.entries[std::size_t(g) * nv + v][3] > 0.0f;
        visibleUpTo[v + 1] = visibleUpTo[v] + (any ? 1 : 0);
    }

    for (int l = 0; l < count; ++l) images[l] = Image(settings.width, settings.height);
    // Columns padded to a power of two, so the kernel's loops have a fixed length.
    const int columns = sources == 0 ? 0 : (sources <= 2 ? 2 : (sources <= 4 ? 4 : 8));
    std::vector<float> padded(cells * columns, 0.0f);
    for (std::size_t c = 0; c < cells; ++c)
        for (int q = 0; q < sources; ++q)
            padded[c * columns + q] = attribution.shares[c * sources + q];
    for (int l = 0; l < count && sources > 0; ++l) {
        VisibleWeights& v = visible[l];
        v.width = settings.width;
        v.height = settings.height;
        v.sources = sources;
        // A share over tens of thousands of pixels needs no more than a quarter of them; the
        // search renders thousands of candidates, so only every second ray in x and y carries
        // visibility.
        v.step = std::int64_t(settings.width) * settings.height >= 128 * 128 ? 2 : 1;
        v.values.assign(std::size_t(settings.width) * settings.height * (sources + 1), 0.0f);
    }
    const Shades shades(cache.diffuseMax / 255.0f, cache.specularMax / 255.0f);
    const Pass pass{cache,
                    visibleUpTo,
                    shades,
                    threads,
                    sources > 0 ? padded.data() : nullptr,
                    sources,
                    count,
                    images,
                    sources > 0 ? visible : nullptr};
    if (count == 1)
        compositeWith<1>(pass, columns, tables.front().entries.front().data());
    else if (count <= 4)
        compositeWith<4>(pass, columns, interleave<4>(tables).data()->channel);
    else if (count <= 8)
        compositeWith<8>(pass, columns, interleave<8>(tables).data()->channel);
    else
        compositeWith<16>(pass, columns, interleave<16>(tables).data()->channel);
}

}  // namespace tfs::render_detail

namespace tfs {

Image RayCache::render(const Lut& lut, int threads) const {
    const VisibilityAttribution none;
    VisibleWeights unused;
    return render(lut, threads, none, unused);
}

Image RayCache::render(const Lut& lut, int threads, const VisibilityAttribution& attribution,
                       VisibleWeights& visible) const {
    const Lut* luts[] = {&lut};
    Image image;
    render_detail::compositeLuts(*impl_, luts, 1, threads > 0 ? threads : impl_->settings.threads,
                                 attribution, &image, &visible, 1);
    return image;
}

std::vector<Image> RayCache::renderBatch(std::span<const Lut* const> luts, int threads,
                                         const VisibilityAttribution& attribution,
                                         std::vector<VisibleWeights>* visible, int maxLanes) const {
    std::vector<Image> images(luts.size());
    if (attribution.sources > 0) {
        if (!visible) throw Error("RayCache::renderBatch: visibility asked for without weights");
        visible->resize(luts.size());
    }
    render_detail::compositeLuts(*impl_, luts.data(), static_cast<int>(luts.size()),
                                 threads > 0 ? threads : impl_->settings.threads, attribution,
                                 images.data(), attribution.sources > 0 ? visible->data() : nullptr,
                                 maxLanes);
    return images;
}

}  // namespace tfs
