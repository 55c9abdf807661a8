#pragma once
// Pieces shared by the direct and the cached render paths, so that both sample the same
// positions, shade the same way and composite the same way.
#include <array>
#include <cmath>
#include <cstdint>
#include <new>
#include <utility>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "empty_space.h"
#include "tfs/core/camera.h"
#include "tfs/render/renderer.h"

namespace tfs {

namespace render_detail {

/// Memory for the voxel arrays: left default-initialised on resize (they are written in full
/// right after, and zeroing gigabytes first, on one thread, cost seconds) and, from 32 MiB, in
/// transparent huge pages where the system offers them on request (Linux's "madvise" mode):
/// first touching a clinical CT's gradients in 4 KiB pages was most of their computation.
void* allocateVoxels(std::size_t bytes);
void freeVoxels(void* p, std::size_t bytes) noexcept;

template <class T>
struct UninitializedAllocator {
    using value_type = T;
    UninitializedAllocator() = default;
    template <class U>
    UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) { return static_cast<T*>(allocateVoxels(n * sizeof(T))); }
    void deallocate(T* p, std::size_t n) noexcept { freeVoxels(p, n * sizeof(T)); }
    template <class U>
    void construct(U* p) noexcept {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
    friend bool operator==(UninitializedAllocator, UninitializedAllocator) { return true; }
};
template <class T>
using UninitializedVector = std::vector<T, UninitializedAllocator<T>>;

}  // namespace render_detail

struct PreparedVolume::Impl {
    Volume volume;
    /// Exact layout: value, gradient x, y, z (per mm). Empty in the compact layout.
    render_detail::UninitializedVector<std::array<float, 4>> voxels;
    /// Compact layout: a 0 and gradient x, y, z as codes (lanes as in `voxels`), gradient =
    /// code * gradientScale. Empty in the exact layout.
    render_detail::UninitializedVector<std::array<std::int16_t, 4>> codes;
    std::array<float, 4> gradientScale{0.0f, 1.0f, 1.0f, 1.0f};
    float vmin = 0, vmax = 1, gmax = 1;
    std::array<double, 3> centre{};
    double radius = 1;
    render_detail::BlockGrid blocks;  ///< value range per block, for empty-space skipping

    [[nodiscard]] bool compact() const { return !codes.empty(); }
};

namespace render_detail {

using Vec3 = std::array<double, 3>;

/// One ray in voxel-index space: sample k sits at start + k * step (k < count).
struct Ray {
    std::array<float, 3> start{};
    std::array<float, 3> step{};
    std::array<float, 3> towardEye{};  ///< unit, world space (the headlight direction)
    int count = 0;
    /// Clipping with cap: the ray enters through a cut, and its first sample is shaded with
    /// the cut's unit normal (world space) instead of the gradient.
    bool cap = false;
    std::array<float, 3> capNormal{};
};

/// The part of a ray that is sampled: distances (mm) from its origin along its unit direction.
struct RayInterval {
    double tNear = 0.0, tFar = -1.0;
    [[nodiscard]] bool empty() const { return !(tFar > tNear); }
};

/// Maps pixels to rays for one camera and image size.
class RayGenerator {
  public:
    /// Throws InputError on a bad size or camera.
    RayGenerator(const PreparedVolume::Impl& volume, const Camera& camera,
                 const RenderSettings& settings);
    [[nodiscard]] Ray ray(int x, int y) const;
    [[nodiscard]] double stepLength() const { return step_; }  ///< mm
    /// The one place that decides where a ray (origin o, unit direction d, world mm) is
    /// sampled, for every render path: today the box spanned by the voxel centres. Anything
    /// that narrows the interval (a crop box, clip planes) belongs here.
    [[nodiscard]] RayInterval interval(const Vec3& o, const Vec3& d) const;

  private:
    CameraFrame frame_;
    Vec3 origin_, spacing_, boxMax_;
    Clipping clipping_;
    double step_ = 1, pixel_ = 1;
    int width_ = 1, height_ = 1;
};

/// The first of the 8 voxels a trilinear sample at p reads and its weights (voxel-index
/// coordinates; positions outside are clamped into the border cells).
struct Corner {
    std::size_t index;
    float fx, fy, fz;
    std::size_t sy, sz;
};
inline Corner corner(const PreparedVolume::Impl& v, const std::array<float, 3>& p) {
    const int nx = v.volume.dims[0], ny = v.volume.dims[1], nz = v.volume.dims[2];
    int i = static_cast<int>(p[0]), j = static_cast<int>(p[1]), k = static_cast<int>(p[2]);
    i = i < 0 ? 0 : (i > nx - 2 ? nx - 2 : i);
    j = j < 0 ? 0 : (j > ny - 2 ? ny - 2 : j);
    k = k < 0 ? 0 : (k > nz - 2 ? nz - 2 : k);
    const std::size_t sy = static_cast<std::size_t>(nx), sz = sy * ny;
    return {k * sz + j * sy + i, p[0] - i, p[1] - j, p[2] - k, sy, sz};
}

/// Trilinear fetch of (value, gradient) at a voxel-index position inside the volume. The four
/// channels of a voxel are one SSE register: the same products and sums as the scalar loop, in
/// the same order, so both give the same bits.
inline std::array<float, 4> fetchCompact(const PreparedVolume::Impl& v,
                                         const std::array<float, 3>& p);
[[gnu::always_inline]] inline std::array<float, 4> fetch(const PreparedVolume::Impl& v,
                                                         const std::array<float, 3>& p) {
    if (v.compact()) return fetchCompact(v, p);
    const Corner q = corner(v, p);
    const std::array<float, 4>* c = v.voxels.data() + q.index;
    const std::size_t sx = 1, sy = q.sy, sz = q.sz;
    std::array<float, 4> out;
#if defined(__SSE2__)
    const auto at = [&](std::size_t o) { return _mm_loadu_ps(c[o].data()); };
    const auto lerp = [](__m128 a, __m128 b, __m128 t) {
        return _mm_add_ps(a, _mm_mul_ps(t, _mm_sub_ps(b, a)));
    };
    const __m128 tx = _mm_set1_ps(q.fx), ty = _mm_set1_ps(q.fy), tz = _mm_set1_ps(q.fz);
    const __m128 c00 = lerp(at(0), at(sx), tx), c10 = lerp(at(sy), at(sy + sx), tx);
    const __m128 c01 = lerp(at(sz), at(sz + sx), tx), c11 = lerp(at(sz + sy), at(sz + sy + sx), tx);
    _mm_storeu_ps(out.data(), lerp(lerp(c00, c10, ty), lerp(c01, c11, ty), tz));
#else
    for (int ch = 0; ch < 4; ++ch) {
        const float c00 = c[0][ch] + q.fx * (c[sx][ch] - c[0][ch]);
        const float c10 = c[sy][ch] + q.fx * (c[sy + sx][ch] - c[sy][ch]);
        const float c01 = c[sz][ch] + q.fx * (c[sz + sx][ch] - c[sz][ch]);
        const float c11 = c[sz + sy][ch] + q.fx * (c[sz + sy + sx][ch] - c[sz + sy][ch]);
        const float c0 = c00 + q.fy * (c10 - c00), c1 = c01 + q.fy * (c11 - c01);
        out[ch] = c0 + q.fz * (c1 - c0);
    }
#endif
    return out;
}

/// The interpolated value alone at a voxel-index position (what classifies a 1D TF's sample),
/// from the volume's own floats (a quarter of the bytes of `voxels`): the same value, to the
/// bit, as fetch()'s first channel.
inline float fetchValue(const PreparedVolume::Impl& v, const Corner& q) {
    const float* c = v.volume.data.data() + q.index;
    const std::size_t sx = 1, sy = q.sy, sz = q.sz;
    const float c00 = c[0] + q.fx * (c[sx] - c[0]);
    const float c10 = c[sy] + q.fx * (c[sy + sx] - c[sy]);
    const float c01 = c[sz] + q.fx * (c[sz + sx] - c[sz]);
    const float c11 = c[sz + sy] + q.fx * (c[sz + sy + sx] - c[sz + sy]);
    const float c0 = c00 + q.fy * (c10 - c00), c1 = c01 + q.fy * (c11 - c01);
    return c0 + q.fz * (c1 - c0);
}
inline float fetchValue(const PreparedVolume::Impl& v, const std::array<float, 3>& p) {
    return fetchValue(v, corner(v, p));
}

/// A compact voxel's value and decoded gradient (`scale`: Impl::gradientScale), and voxel i's in
/// either layout.
inline std::array<float, 4> decode(float value, const std::array<std::int16_t, 4>& code,
                                   const std::array<float, 4>& scale) {
    return {value, code[1] * scale[1], code[2] * scale[2], code[3] * scale[3]};
}
inline std::array<float, 4> voxelSample(const PreparedVolume::Impl& v, std::size_t i) {
    if (!v.compact()) return v.voxels[i];
    return decode(v.volume.data[i], v.codes[i], v.gradientScale);
}

/// fetch() in the compact layout: the value as fetchValue (the same bits as the exact layout's),
/// the gradient as the trilinear mix of the codes, scaled once.
inline std::array<float, 4> fetchCompact(const PreparedVolume::Impl& v,
                                         const std::array<float, 3>& p) {
    const Corner q = corner(v, p);
    const std::array<std::int16_t, 4>* c = v.codes.data() + q.index;
    const std::size_t sx = 1, sy = q.sy, sz = q.sz;
    std::array<float, 4> out;
#if defined(__SSE2__)
    const auto at = [&](std::size_t o) {
        const __m128i x = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(c[o].data()));
        return _mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpacklo_epi16(x, x), 16));
    };
    const auto lerp = [](__m128 a, __m128 b, __m128 t) {
        return _mm_add_ps(a, _mm_mul_ps(t, _mm_sub_ps(b, a)));
    };
    const __m128 tx = _mm_set1_ps(q.fx), ty = _mm_set1_ps(q.fy), tz = _mm_set1_ps(q.fz);
    const __m128 c00 = lerp(at(0), at(sx), tx), c10 = lerp(at(sy), at(sy + sx), tx);
    const __m128 c01 = lerp(at(sz), at(sz + sx), tx), c11 = lerp(at(sz + sy), at(sz + sy + sx), tx);
    const __m128 g = lerp(lerp(c00, c10, ty), lerp(c01, c11, ty), tz);
    _mm_storeu_ps(out.data(), _mm_mul_ps(g, _mm_loadu_ps(v.gradientScale.data())));
#else
    for (int ch = 1; ch < 4; ++ch) {
        const auto f = [&](std::size_t o) { return float(c[o][ch]); };
        const float c00 = f(0) + q.fx * (f(sx) - f(0));
        const float c10 = f(sy) + q.fx * (f(sy + sx) - f(sy));
        const float c01 = f(sz) + q.fx * (f(sz + sx) - f(sz));
        const float c11 = f(sz + sy) + q.fx * (f(sz + sy + sx) - f(sz + sy));
        const float c0 = c00 + q.fy * (c10 - c00), c1 = c01 + q.fy * (c11 - c01);
        out[ch] = (c0 + q.fz * (c1 - c0)) * v.gradientScale[ch];
    }
#endif
    out[0] = fetchValue(v, q);
    return out;
}

/// Shading factors of one sample: colour' = diffuse * colour + specular (white).
struct ShadeTerms {
    float diffuse;
    float specular;
};

/// x^n by squaring, for n >= 0: a whole specular power costs a few products instead of pow.
inline float powInt(float x, int n) {
    float r = 1.0f;
    while (n > 0) {
        if (n & 1) r *= x;
        x *= x;
        n >>= 1;
    }
    return r;
}

/// The specular power as a small whole number (the usual case), or -1 for std::pow.
inline int wholePower(float p) {
    return p >= 0.0f && p <= 256.0f && p == std::floor(p) ? static_cast<int>(p) : -1;
}

/// Phong with a headlight (light and eye along `towardEye`), two-sided. Where the gradient is
/// too weak to define a normal, fades to unshaded (ambient + diffuse), so homogeneous regions
/// are neither black nor shiny. `power` >= 0 (wholePower) raises by squaring: the direct path's
/// choice; the cached path keeps std::pow so that its cached terms stay as they were.
inline ShadeTerms shade(const Shading& s, const std::array<float, 4>& sample,
                        const std::array<float, 3>& towardEye, float weakGradient, int power = -1) {
    if (!s.enabled) return {1.0f, 0.0f};
    const float g2 = sample[1] * sample[1] + sample[2] * sample[2] + sample[3] * sample[3];
    const float g = std::sqrt(g2);
    const float flat = s.ambient + s.diffuse;
    if (g <= 1e-12f) return {flat, 0.0f};
    float ndotl =
        std::fabs(sample[1] * towardEye[0] + sample[2] * towardEye[1] + sample[3] * towardEye[2]) /
        g;
    ndotl = ndotl > 1.0f ? 1.0f : ndotl;
    const float w = g >= weakGradient ? 1.0f : g / weakGradient;
    const float phong = s.ambient + s.diffuse * ndotl;
    const float highlight = power >= 0 ? powInt(ndotl, power) : std::pow(ndotl, s.specularPower);
    return {w * phong + (1.0f - w) * flat, w * s.specular * highlight};
}

/// The sample to shade: as fetched, or for the first sample of a capped ray the value with
/// the cut's normal as a gradient strong enough to shade fully.
inline std::array<float, 4> shadingSample(const Ray& ray, int k, const std::array<float, 4>& s,
                                          float weakGradient) {
    if (!ray.cap || k != 0) return s;
    const float g = weakGradient > 1.0f ? weakGradient : 1.0f;
    return {s[0], ray.capNormal[0] * g, ray.capNormal[1] * g, ray.capNormal[2] * g};
}

/// A LUT made ready for compositing: opacity corrected to the step, colour premultiplied.
struct CompositeTable {
    LutDomain domain;
    std::vector<std::array<float, 4>> entries;  ///< (a r, a g, a b, a) per cell
};
CompositeTable makeCompositeTable(const Lut& lut, double stepLength, double unitDistance);

/// Unit distance the TF's opacities refer to (settings value, or the smallest spacing).
double unitDistance(const PreparedVolume::Impl& v, const RenderSettings& settings);
/// Gradient magnitude under which normals fade out (a small share of the gradient range).
inline float weakGradient(const PreparedVolume::Impl& v) { return 0.02f * v.gmax; }

/// Front-to-back accumulation of one ray.
struct Accumulator {
    float r = 0, g = 0, b = 0, a = 0;
    void add(const std::array<float, 4>& premultiplied, const ShadeTerms& t) {
        const float w = 1.0f - a;
        r += w * (t.diffuse * premultiplied[0] + t.specular * premultiplied[3]);
        g += w * (t.diffuse * premultiplied[1] + t.specular * premultiplied[3]);
        b += w * (t.diffuse * premultiplied[2] + t.specular * premultiplied[3]);
        a += w * premultiplied[3];
    }
    void writeTo(std::uint8_t* px, const Rgb& background) const {
        const float w = 1.0f - a;
        const float c[3] = {r + w * background[0], g + w * background[1], b + w * background[2]};
        for (int q = 0; q < 3; ++q) {
            const float v = c[q] * 255.0f + 0.5f;
            px[q] = static_cast<std::uint8_t>(v < 0.0f ? 0.0f : (v > 255.0f ? 255.0f : v));
        }
    }
};

/// Image tiles (32 x 32) for the worker threads.
struct Tile {
    int x0, y0, x1, y1;
};
std::vector<Tile> makeTiles(int width, int height);

}  // namespace render_detail
}  // namespace tfs
