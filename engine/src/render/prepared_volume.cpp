#include <algorithm>
#include <cmath>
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

// Central differences (one-sided at the borders), in data units per mm. Each row's interior
// reads its neighbours directly: the same arithmetic as the border case, without its clamps.
void computeGradients(PreparedVolume::Impl& p) {
    const Volume& v = p.volume;
    const int nx = v.dims[0], ny = v.dims[1], nz = v.dims[2];
    p.voxels.resize(v.voxelCount());
    parallelFor(nz, 0, [&](int k) {
        auto border = [&](int i, int j, int axis) {
            int lo[3] = {i, j, k}, hi[3] = {i, j, k};
            lo[axis] = std::max(lo[axis] - 1, 0);
            hi[axis] = std::min(hi[axis] + 1, v.dims[axis] - 1);
            const int span = hi[axis] - lo[axis];
            if (span == 0) return 0.0f;
            return difference(v.at(hi[0], hi[1], hi[2]), v.at(lo[0], lo[1], lo[2]),
                              span * v.spacing[axis]);
        };
        // Signed strides: d[i - sy] with an unsigned stride wraps around (undefined for a pointer).
        const std::ptrdiff_t sy = nx, sz = sy * ny;
        const double dx = 2 * v.spacing[0], dy = 2 * v.spacing[1], dz = 2 * v.spacing[2];
        for (int j = 0; j < ny; ++j) {
            const bool inner = j > 0 && j < ny - 1 && k > 0 && k < nz - 1;
            const std::size_t row = v.index(0, j, k);
            const float* d = v.data.data() + row;
            for (int i = 0; i < nx; ++i) {
                if (inner && i > 0 && i < nx - 1)
                    p.voxels[row + i] = {d[i], difference(d[i + 1], d[i - 1], dx),
                                         difference(d[i + sy], d[i - sy], dy),
                                         difference(d[i + sz], d[i - sz], dz)};
                else
                    p.voxels[row + i] = {d[i], border(i, j, 0), border(i, j, 1), border(i, j, 2)};
            }
        }
    });
}

// The 99.5th percentile: a few extreme gradients (metal, noise) must not squash the 2D TF axis.
// Slabs of voxels in parallel; maxima and counts merge exactly.
float gradientPercentile(const std::vector<std::array<float, 4>>& voxels) {
    constexpr int kSlabs = 64;
    const std::size_t n = voxels.size();
    auto slab = [&](int s) { return std::pair{n * s / kSlabs, n * (s + 1) / kSlabs}; };
    auto magnitude = [](const std::array<float, 4>& s) {
        return std::sqrt(s[1] * s[1] + s[2] * s[2] + s[3] * s[3]);
    };
    std::vector<float> maxima(kSlabs, 0.0f);
    parallelFor(kSlabs, 0, [&](int s) {
        const auto [b, e] = slab(s);
        for (std::size_t i = b; i < e; ++i) maxima[s] = std::max(maxima[s], magnitude(voxels[i]));
    });
    const float maxG = *std::max_element(maxima.begin(), maxima.end());
    if (maxG <= 0.0f) return 1.0f;
    constexpr int kBins = 4096;
    std::vector<std::vector<std::size_t>> counts(kSlabs);
    parallelFor(kSlabs, 0, [&](int s) {
        counts[s].assign(kBins, 0);
        const auto [b, e] = slab(s);
        for (std::size_t i = b; i < e; ++i)
            ++counts[s][std::min(kBins - 1, static_cast<int>(magnitude(voxels[i]) / maxG * kBins))];
    });
    std::vector<std::size_t> histogram(kBins, 0);
    for (const auto& c : counts)
        for (int b = 0; b < kBins; ++b) histogram[b] += c[b];
    const auto target = static_cast<std::size_t>(0.995 * double(voxels.size()));
    std::size_t seen = 0;
    for (int b = 0; b < kBins; ++b) {
        seen += histogram[b];
        if (seen >= target) return std::max(maxG * (b + 1) / kBins, 1e-6f);
    }
    return maxG;
}

}  // namespace

PreparedVolume::PreparedVolume(Volume input) : impl_(std::make_unique<Impl>()) {
    validate(input);
    for (int d : input.dims)
        if (d < 2)
            throw InputError(input.source,
                             "needs at least 2 voxels along each axis to be rendered");
    impl_->volume = std::move(input);  // taken over, not copied, when the caller moves it in
    const Volume& volume = impl_->volume;
    const auto range = valueRange(volume);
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
    computeGradients(*impl_);
    impl_->gmax = gradientPercentile(impl_->voxels);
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
