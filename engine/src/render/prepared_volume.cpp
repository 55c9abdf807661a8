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

// Central differences (one-sided at the borders), in data units per mm.
void computeGradients(PreparedVolume::Impl& p) {
    const Volume& v = p.volume;
    const int nx = v.dims[0], ny = v.dims[1], nz = v.dims[2];
    p.voxels.resize(v.voxelCount());
    parallelFor(nz, 0, [&](int k) {
        for (int j = 0; j < ny; ++j) {
            for (int i = 0; i < nx; ++i) {
                auto diff = [&](int axis) {
                    int lo[3] = {i, j, k}, hi[3] = {i, j, k};
                    lo[axis] = std::max(lo[axis] - 1, 0);
                    hi[axis] = std::min(hi[axis] + 1, v.dims[axis] - 1);
                    const int span = hi[axis] - lo[axis];
                    if (span == 0) return 0.0f;
                    // In double and clamped, so that extreme (finite) values still give a finite
                    // gradient magnitude in float (1e18 squared, three times, fits).
                    const double g =
                        (double(v.at(hi[0], hi[1], hi[2])) - double(v.at(lo[0], lo[1], lo[2]))) /
                        (span * v.spacing[axis]);
                    return static_cast<float>(std::clamp(g, -kMaxGradient, kMaxGradient));
                };
                p.voxels[v.index(i, j, k)] = {v.at(i, j, k), diff(0), diff(1), diff(2)};
            }
        }
    });
}

// The 99.5th percentile: a few extreme gradients (metal, noise) must not squash the 2D TF axis.
float gradientPercentile(const std::vector<std::array<float, 4>>& voxels) {
    float maxG = 0.0f;
    for (const auto& s : voxels)
        maxG = std::max(maxG, std::sqrt(s[1] * s[1] + s[2] * s[2] + s[3] * s[3]));
    if (maxG <= 0.0f) return 1.0f;
    constexpr int kBins = 4096;
    std::vector<std::size_t> histogram(kBins, 0);
    for (const auto& s : voxels) {
        const float g = std::sqrt(s[1] * s[1] + s[2] * s[2] + s[3] * s[3]);
        ++histogram[std::min(kBins - 1, static_cast<int>(g / maxG * kBins))];
    }
    const auto target = static_cast<std::size_t>(0.995 * double(voxels.size()));
    std::size_t seen = 0;
    for (int b = 0; b < kBins; ++b) {
        seen += histogram[b];
        if (seen >= target) return std::max(maxG * (b + 1) / kBins, 1e-6f);
    }
    return maxG;
}

}  // namespace

PreparedVolume::PreparedVolume(const Volume& volume) : impl_(std::make_unique<Impl>()) {
    validate(volume);
    for (int d : volume.dims)
        if (d < 2)
            throw InputError(volume.source,
                             "needs at least 2 voxels along each axis to be rendered");
    impl_->volume = volume;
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
    const auto e = volume.extent();
    impl_->centre = {volume.origin[0] + e[0] / 2, volume.origin[1] + e[1] / 2,
                     volume.origin[2] + e[2] / 2};
    impl_->radius = 0.5 * std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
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
