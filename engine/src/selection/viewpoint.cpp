#include "tfs/selection/viewpoint.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "tfs/core/error.h"
#include "tfs/core/parallel.h"
#include "tfs/render/visibility.h"
#include "viewpoint_internal.h"

namespace tfs {

using namespace selection_detail;

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

void checkOptions(const ViewpointOptions& o) {
    if (o.candidates < 1)
        throw InputError("viewpoint: candidates must be at least 1, got " +
                         std::to_string(o.candidates));
    if (o.gridSize < 4 || o.gridSize > 256)
        throw InputError("viewpoint: grid size must lie in 4..256, got " +
                         std::to_string(o.gridSize));
    if (!(o.zoom > 0.0) || !std::isfinite(o.zoom))
        throw InputError("viewpoint: zoom must be a positive number");
}

void checkDomain(const PreparedVolume& volume, const Lut& lut, const RenderSettings& settings) {
    const LutDomain want = volume.lutDomain(settings, lut.domain.gradientBins > 1);
    const LutDomain& got = lut.domain;
    if (got.valueBins != want.valueBins || got.gradientBins != want.gradientBins ||
        got.valueMin != want.valueMin || got.valueMax != want.valueMax ||
        lut.rgba.size() != std::size_t(got.valueBins) * got.gradientBins)
        throw Error("viewpoint: the LUT was not built on the volume's domain for these settings");
}

double unitDistance(const PreparedVolume& volume, const RenderSettings& settings) {
    if (settings.opacityUnitDistance > 0.0) return settings.opacityUnitDistance;
    const auto& s = volume.volume().spacing;
    return std::min({s[0], s[1], s[2]});
}

ViewpointResult rank(const PreparedVolume& volume, const Lut& lut,
                     const std::vector<float>& membership, const ViewpointOptions& options) {
    const OpacityGrid grid =
        buildOpacityGrid(volume, lut, membership, unitDistance(volume, options.settings),
                         options.gridSize, options.settings.threads);
    if (std::none_of(grid.importance.begin(), grid.importance.end(),
                     [](float w) { return w > 0.0f; }))
        throw InputError(volume.volume().source,
                         "the transfer function leaves every voxel transparent: no view to rank");
    ViewpointResult result;
    for (const Camera& c : sphereCandidates(options.candidates, options.zoom))
        result.ranked.push_back({c, 0.0});
    parallelFor(static_cast<int>(result.ranked.size()), options.settings.threads, [&](int i) {
        ViewScore& v = result.ranked[i];
        const auto dir = makeFrame(v.camera, {0, 0, 0}, 1.0).direction;
        v.score = viewEntropy(grid, transmittance(grid, dir));
    });
    std::stable_sort(result.ranked.begin(), result.ranked.end(),
                     [](const ViewScore& a, const ViewScore& b) { return a.score > b.score; });
    return result;
}

}  // namespace

std::vector<Camera> sphereCandidates(int count, double zoom) {
    if (count < 1)
        throw InputError("viewpoint: candidates must be at least 1, got " + std::to_string(count));
    // Fibonacci lattice: equal-area bands in height, successive points a golden angle apart.
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    std::vector<Camera> cameras;
    for (int i = 0; i < count; ++i) {
        const double y = 1.0 - 2.0 * (i + 0.5) / count;
        const double r = std::sqrt(std::max(0.0, 1.0 - y * y));
        const double phi = golden * i;
        cameras.push_back(cameraFromDirection({r * std::cos(phi), y, r * std::sin(phi)}, zoom));
    }
    return cameras;
}

Camera cameraFromDirection(const std::array<double, 3>& towardCamera, double zoom) {
    const double n = std::hypot(towardCamera[0], towardCamera[1], towardCamera[2]);
    if (!(n > 0.0) || !std::isfinite(n))
        throw InputError("viewpoint: a camera direction must be a non-zero vector");
    const double x = towardCamera[0] / n, y = towardCamera[1] / n, z = towardCamera[2] / n;
    // makeFrame's eye direction is (sin az cos el, sin el, cos az cos el).
    Camera c;
    c.elevation = std::asin(std::clamp(y, -1.0, 1.0)) * kDegrees;
    c.azimuth = std::hypot(x, z) < 1e-12 ? 0.0 : std::atan2(x, z) * kDegrees;
    c.zoom = zoom;
    return c;
}

ViewpointResult findBestViewpoint(const PreparedVolume& volume, const Lut& lut,
                                  const ViewpointOptions& options) {
    checkOptions(options);
    checkDomain(volume, lut, options.settings);
    return rank(volume, lut, {}, options);
}

ViewpointResult findBestViewpoint(const PreparedVolume& volume, const Lut& lut,
                                  const std::vector<SelectedFeature>& features,
                                  const ViewpointOptions& options) {
    checkOptions(options);
    checkDomain(volume, lut, options.settings);
    if (features.empty()) throw InputError("viewpoint: no features selected");
    std::vector<float> membership(lut.rgba.size(), 0.0f);
    for (std::size_t f = 0; f < features.size(); ++f) {
        const std::string what = "feature " + std::to_string(f + 1);
        const Mask& mask = features[f].mask;
        if (mask.empty() || mask.count() == 0) throw InputError(what + ": the mask selects nothing");
        RenderSettings s = options.settings;
        s.width = mask.width;
        s.height = mask.height;
        const auto contribution = visibleContribution(volume, lut, features[f].camera, s, &mask);
        const Lut feature = restrictToVisible(lut, contribution);
        bool any = false;
        for (std::size_t c = 0; c < membership.size(); ++c)
            if (feature.rgba[c][3] > 0.0f) membership[c] = 1.0f, any = true;
        if (!any) throw InputError(what + ": nothing visible inside its mask");
    }
    return rank(volume, lut, membership, options);
}

}  // namespace tfs
