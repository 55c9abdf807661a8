#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "render_internal.h"
#include "tfs/core/error.h"
#include "tfs/core/parallel.h"

namespace tfs {
namespace {

constexpr double kMaxGradient = 1e18;

std::string compactValue(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// In double and clamped, so that extreme (finite) values still give a finite gradient magnitude
// in float (1e18 squared, three times, fits).
float difference(float hi, float lo, double distance) {
    const double g = (double(hi) - double(lo)) / distance;
    return static_cast<float>(std::clamp(g, -kMaxGradient, kMaxGradient));
}

// The largest code of the compact layout: symmetric, so that -g and g have opposite codes.
constexpr float kMaxCode = 32767.0f;

float magnitude(const std::array<float, 4>& s) {
    return std::sqrt(s[1] * s[1] + s[2] * s[2] + s[3] * s[3]);
}

// Voxel (i, j, k)'s value and gradient with the differences clamped to the volume: central,
// one-sided at the borders.
std::array<float, 4> borderSample(const Volume& v, int i, int j, int k) {
    std::array<float, 4> s{v.at(i, j, k), 0.0f, 0.0f, 0.0f};
    for (int axis = 0; axis < 3; ++axis) {
        int lo[3] = {i, j, k}, hi[3] = {i, j, k};
        lo[axis] = std::max(lo[axis] - 1, 0);
        hi[axis] = std::min(hi[axis] + 1, v.dims[axis] - 1);
        const int span = hi[axis] - lo[axis];
        if (span > 0)
            s[axis + 1] = difference(v.at(hi[0], hi[1], hi[2]), v.at(lo[0], lo[1], lo[2]),
                                     span * v.spacing[axis]);
    }
    return s;
}

// Central differences (one-sided at the borders), in data units per mm, handed to
// store(index, sample) per voxel, which returns the sample as stored. Each row's interior reads
// its neighbours directly: the same arithmetic as the border case, without its clamps. Returns
// the largest stored gradient magnitude (as magnitude() computes it), so that the percentile
// needs one pass less.
template <class Store>
float computeGradients(const Volume& v, const Store& store) {
    const int nx = v.dims[0], ny = v.dims[1], nz = v.dims[2];
    std::vector<float> sliceMax(nz, 0.0f);
    parallelFor(nz, 0, [&](int k) {
        // Signed strides: d[i - sy] with an unsigned stride wraps around (undefined for a pointer).
        const std::ptrdiff_t sy = nx, sz = sy * ny;
        const double dx = 2 * v.spacing[0], dy = 2 * v.spacing[1], dz = 2 * v.spacing[2];
        float top = 0.0f;
        for (int j = 0; j < ny; ++j) {
            const bool inner = j > 0 && j < ny - 1 && k > 0 && k < nz - 1;
            const std::size_t row = v.index(0, j, k);
            const float* d = v.data.data() + row;
            for (int i = 0; i < nx; ++i) {
                const std::array<float, 4> s =
                    inner && i > 0 && i < nx - 1
                        ? std::array<float, 4>{d[i], difference(d[i + 1], d[i - 1], dx),
                                               difference(d[i + sy], d[i - sy], dy),
                                               difference(d[i + sz], d[i - sz], dz)}
                        : borderSample(v, i, j, k);
                top = std::max(top, magnitude(store(row + i, s)));
            }
        }
        sliceMax[k] = top;
    });
    return *std::max_element(sliceMax.begin(), sliceMax.end());
}

// The compact layout's scale per axis: the largest gradient a component can have (a one-sided
// difference across the whole value range over one spacing) maps to the largest code.
std::array<float, 4> compactScale(const Volume& v, float vmin, float vmax) {
    std::array<float, 4> scale{0.0f, 1.0f, 1.0f, 1.0f};
    for (int q = 0; q < 3; ++q) {
        const double top = std::min((double(vmax) - double(vmin)) / v.spacing[q], kMaxGradient);
        if (top > 0) scale[q + 1] = static_cast<float>(top / kMaxCode);
    }
    return scale;
}

// Clamped, rounded half away from zero by hand: std::round is a library call per component.
std::int16_t toCode(float c) {
    c = std::clamp(c, -kMaxCode, kMaxCode);
    return static_cast<std::int16_t>(c + (c >= 0.0f ? 0.5f : -0.5f));
}
std::int16_t code(float g, float scale) { return toCode(g / scale); }

// The 99.5th percentile of a histogram of `voxels` magnitudes over [0, top] (bins of equal
// width): the upper edge of the bin it falls in.
float percentileOf(const std::vector<std::size_t>& histogram, std::size_t voxels, float top) {
    const auto target = static_cast<std::size_t>(0.995 * double(voxels));
    const auto bins = static_cast<int>(histogram.size());
    std::size_t seen = 0;
    for (int b = 0; b < bins; ++b) {
        seen += histogram[b];
        if (seen >= target) return std::max(top * float(b + 1) / float(bins), 1e-6f);
    }
    return top;
}

// The 99.5th percentile: a few extreme gradients (metal, noise) must not squash the 2D TF axis.
// Slabs of voxels in parallel; counts merge exactly. `maxG`: the largest magnitude. The exact
// layout's (the compact one bins while it codes: computeCodes).
float gradientPercentile(const render_detail::UninitializedVector<std::array<float, 4>>& voxels,
                         float maxG) {
    constexpr int kSlabs = 64;
    const std::size_t n = voxels.size();
    auto slab = [&](int s) { return std::pair{n * s / kSlabs, n * (s + 1) / kSlabs}; };
    if (maxG <= 0.0f) return 1.0f;
    constexpr int kBins = 4096;
    std::vector<std::vector<std::size_t>> counts(kSlabs);
    parallelFor(kSlabs, 0, [&](int s) {
        counts[s].assign(kBins, 0);
        const auto [b, e] = slab(s);
        for (std::size_t i = b; i < e; ++i) {
            ++counts[s][std::min(kBins - 1, static_cast<int>(magnitude(voxels[i]) / maxG * kBins))];
        }
    });
    std::vector<std::size_t> histogram(kBins, 0);
    for (const auto& c : counts)
        for (int b = 0; b < kBins; ++b) histogram[b] += c[b];
    return percentileOf(histogram, n, maxG);
}

// The compact layout's codes and the percentile of their decoded magnitudes, in one pass. The
// interior's central differences go straight to codes, a product per component (the codes
// quantise far more than float rounding, and the exact layout's division made this the
// slowest pass on a clinical CT); the borders go through the exact layout's differences. The
// magnitudes are binned finely over all that codes can hold, and the fine bins regrouped into
// the exact layout's 4096 bins up to the largest magnitude, so both layouts' gradient axes
// agree to within a fine bin, without a pass that first finds the largest magnitude.
float computeCodes(PreparedVolume::Impl& p) {
    const Volume& v = p.volume;
    const int nx = v.dims[0], ny = v.dims[1], nz = v.dims[2];
    const auto scale = p.gradientScale;
    const std::array<float, 3> perCode{float(1.0 / (2 * v.spacing[0] * scale[1])),
                                       float(1.0 / (2 * v.spacing[1] * scale[2])),
                                       float(1.0 / (2 * v.spacing[2] * scale[3]))};
    const float top =
        kMaxCode * std::sqrt(scale[1] * scale[1] + scale[2] * scale[2] + scale[3] * scale[3]);
    constexpr int kFine = 65536;
    const float perBin = float(kFine) / top;
    // Slabs of slices, one histogram each (a histogram per slice would be gigabytes).
    constexpr int kSlabs = 16;
    std::vector<std::vector<std::size_t>> counts(kSlabs);
    std::vector<float> slabMax(kSlabs, 0.0f);
    parallelFor(kSlabs, 0, [&](int slab) {
        std::vector<std::size_t>& h = counts[slab];
        h.assign(kFine, 0);
        float largest = 0.0f;
        const auto bin = [&](const std::array<std::int16_t, 4>& c) {
            const float g = magnitude(render_detail::decode(0.0f, c, scale));
            largest = std::max(largest, g);
            const float at = g * perBin;
            ++h[at < float(kFine - 1) ? static_cast<int>(at) : kFine - 1];
            return c;
        };
        const std::ptrdiff_t sy = nx, sz = sy * ny;
        for (int k = nz * slab / kSlabs; k < nz * (slab + 1) / kSlabs; ++k)
            for (int j = 0; j < ny; ++j) {
                const auto atBorder = [&](int i) {
                    const std::array<float, 4> s = borderSample(v, i, j, k);
                    return bin(
                        {0, code(s[1], scale[1]), code(s[2], scale[2]), code(s[3], scale[3])});
                };
                const std::size_t row = v.index(0, j, k);
                std::array<std::int16_t, 4>* out = p.codes.data() + row;
                if (j == 0 || j == ny - 1 || k == 0 || k == nz - 1) {
                    for (int i = 0; i < nx; ++i) out[i] = atBorder(i);
                    continue;
                }
                const float* d = v.data.data() + row;
                out[0] = atBorder(0);
                out[nx - 1] = atBorder(nx - 1);
                for (int i = 1; i < nx - 1; ++i)
                    out[i] = bin({0, toCode((d[i + 1] - d[i - 1]) * perCode[0]),
                                  toCode((d[i + sy] - d[i - sy]) * perCode[1]),
                                  toCode((d[i + sz] - d[i - sz]) * perCode[2])});
            }
        slabMax[slab] = largest;
    });
    const float maxG = *std::max_element(slabMax.begin(), slabMax.end());
    if (maxG <= 0.0f) return 1.0f;  // a constant volume: the exact layout's answer
    constexpr int kBins = 4096;
    std::vector<std::size_t> histogram(kBins, 0);
    for (int f = 0; f < kFine; ++f) {
        std::size_t n = 0;
        for (const auto& c : counts) n += c[f];
        if (n == 0) continue;
        const float centre = (float(f) + 0.5f) / perBin;
        histogram[std::min(kBins - 1, static_cast<int>(centre / maxG * kBins))] += n;
    }
    return percentileOf(histogram, v.voxelCount(), maxG);
}

// Fills the layout's array; returns the 99.5th percentile of the gradient magnitude.
float storeGradients(PreparedVolume::Impl& p, VoxelLayout layout) {
    const Volume& v = p.volume;
    if (layout == VoxelLayout::exact) {
        p.voxels.resize(v.voxelCount());
        const float maxG = computeGradients(v, [&](std::size_t i, const std::array<float, 4>& s) {
            p.voxels[i] = s;
            return s;
        });
        return gradientPercentile(p.voxels, maxG);
    }
    p.gradientScale = compactScale(v, p.vmin, p.vmax);
    p.codes.resize(v.voxelCount());
    return computeCodes(p);
}

}  // namespace

PreparedVolume::PreparedVolume(Volume input, VoxelLayout layout) : impl_(std::make_unique<Impl>()) {
    const auto range = validate(input);
    for (int d : input.dims)
        if (d < 2)
            throw InputError(input.source,
                             "needs at least 2 voxels along each axis to be rendered");
    impl_->volume = std::move(input);  // taken over, not copied, when the caller moves it in
    const Volume& volume = impl_->volume;
    // The classification grid spans the values in float: a wider span is not a number there.
    if (double(range[1]) - double(range[0]) > 1e37)
        throw InputError(volume.source, "values span " + compactValue(range[0]) + " .. " +
                                            compactValue(range[1]) +
                                            ", too wide to classify (at most 1e37)");
    impl_->vmin = range[0];
    // A constant volume still needs a grid of non-zero width, one that float can tell from 0
    // at the volume's magnitude (1e8 + 1 is 1e8 in float).
    const float width = std::max(1.0f, std::fabs(range[0]) * 1e-5f);
    impl_->vmax = range[1] > range[0] ? range[1] : range[0] + width;
    impl_->gmax = storeGradients(*impl_, resolveLayout(layout, double(volume.voxelCount())));
    impl_->blocks = render_detail::makeBlockGrid(
        volume.dims, [&](int i, int j, int k) { return volume.at(i, j, k); });
    const auto e = volume.extent();
    impl_->centre = {volume.origin[0] + e[0] / 2, volume.origin[1] + e[1] / 2,
                     volume.origin[2] + e[2] / 2};
    impl_->radius = volume.boundingRadius();
}

PreparedVolume::~PreparedVolume() = default;
PreparedVolume::PreparedVolume(PreparedVolume&&) noexcept = default;
PreparedVolume& PreparedVolume::operator=(PreparedVolume&&) noexcept = default;

const Volume& PreparedVolume::volume() const { return impl_->volume; }
float PreparedVolume::valueMin() const { return impl_->vmin; }
float PreparedVolume::valueMax() const { return impl_->vmax; }
float PreparedVolume::gradientMax() const { return impl_->gmax; }
VoxelLayout PreparedVolume::layout() const {
    return impl_->compact() ? VoxelLayout::compact : VoxelLayout::exact;
}

LutDomain PreparedVolume::lutDomain(const RenderSettings& settings, bool twoD) const {
    LutDomain d;
    d.valueMin = impl_->vmin;
    d.valueMax = impl_->vmax;
    d.gradientMax = impl_->gmax;
    d.gradientBins = twoD ? std::clamp(settings.gradientBins, 2, 256) : 1;
    // The cached path indexes cells with 16 bits: a 2D grid trades value bins for gradient bins.
    d.valueBins = std::clamp(settings.valueBins, 2, 65536 / d.gradientBins);
    return d;
}

}  // namespace tfs
