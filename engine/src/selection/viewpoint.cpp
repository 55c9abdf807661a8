#include "tfs/selection/viewpoint.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "tfs/core/error.h"
#include "tfs/core/parallel.h"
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

/// Where a world point lands in a view of width x height pixels (the renderer's ray layout).
std::array<double, 2> project(const CameraFrame& f, const std::array<double, 3>& p, int width,
                              int height) {
    const std::array<double, 3> rel{p[0] - f.position[0], p[1] - f.position[1],
                                    p[2] - f.position[2]};
    const auto dot = [&](const std::array<double, 3>& a) {
        return rel[0] * a[0] + rel[1] * a[1] + rel[2] * a[2];
    };
    double u = dot(f.right), w = dot(f.up);
    if (f.projection == Projection::Perspective) {
        const double depth = dot(f.direction);
        u /= depth;
        w /= depth;
    }
    const double pixel = 2.0 * f.halfHeight / height;
    return {u / pixel + width / 2.0 - 0.5, height / 2.0 - 0.5 - w / pixel};
}

/// Per coarse voxel, how much of it the user saw inside the feature's mask: its transmittance
/// from the feature's camera where it projects into the mask (scaled by the mask's grey level),
/// 0 elsewhere and where that transmittance is below kSeen.
std::vector<float> featureWeights(const OpacityGrid& grid, const Volume& volume,
                                  const SelectedFeature& feature) {
    constexpr float kSeen = 0.05f;
    const auto e = volume.extent();
    const std::array<double, 3> centre{volume.origin[0] + e[0] / 2, volume.origin[1] + e[1] / 2,
                                       volume.origin[2] + e[2] / 2};
    const double radius = 0.5 * std::hypot(e[0], e[1], e[2]);
    const CameraFrame frame = makeFrame(feature.camera, centre, radius);
    // Perspective views are treated as parallel along the central ray (a coarse grid's worth).
    const std::vector<float> seen = transmittance(grid, frame.direction);
    const Mask& m = feature.mask;
    std::vector<float> weight(grid.importance.size(), 0.0f);
    for (int k = 0; k < grid.dims[2]; ++k)
        for (int j = 0; j < grid.dims[1]; ++j)
            for (int i = 0; i < grid.dims[0]; ++i) {
                const std::size_t v = grid.index(i, j, k);
                if (grid.importance[v] <= 0.0f || seen[v] < kSeen) continue;
                const std::array<double, 3> p{grid.origin[0] + i * grid.spacing[0],
                                              grid.origin[1] + j * grid.spacing[1],
                                              grid.origin[2] + k * grid.spacing[2]};
                const auto [x, y] = project(frame, p, m.width, m.height);
                const int px = static_cast<int>(std::lround(x)),
                          py = static_cast<int>(std::lround(y));
                if (px < 0 || py < 0 || px >= m.width || py >= m.height) continue;
                weight[v] = seen[v] * m.values[std::size_t(py) * m.width + px] / 255.0f;
            }
    return weight;
}

ViewpointResult rank(const PreparedVolume& volume, const Lut& lut,
                     const std::vector<SelectedFeature>& features,
                     const ViewpointOptions& options) {
    validate(options.settings.clipping, volume.volume(), "viewpoint: clipping");
    OpacityGrid grid =
        buildOpacityGrid(volume, lut, unitDistance(volume, options.settings), options.gridSize,
                         options.settings.threads, options.settings.clipping);
    const auto anyImportant = [&] {
        return std::any_of(grid.importance.begin(), grid.importance.end(),
                           [](float w) { return w > 0.0f; });
    };
    if (!anyImportant())
        throw InputError(volume.volume().source,
                         options.settings.clipping.active()
                             ? "nothing the clipping keeps is visible under this transfer "
                               "function: no view to rank"
                             : "the transfer function leaves every voxel transparent: no view to "
                               "rank");
    if (!features.empty()) {
        std::vector<float> weight(grid.importance.size(), 0.0f);
        for (std::size_t f = 0; f < features.size(); ++f) {
            const auto w = featureWeights(grid, volume.volume(), features[f]);
            if (std::none_of(w.begin(), w.end(), [](float x) { return x > 0.0f; }))
                throw InputError("feature " + std::to_string(f + 1) +
                                 ": nothing visible inside its mask");
            for (std::size_t v = 0; v < weight.size(); ++v) weight[v] = std::max(weight[v], w[v]);
        }
        for (std::size_t v = 0; v < weight.size(); ++v) grid.importance[v] *= weight[v];
    }
    ViewpointResult result;
    // The lattice's cameras have VTK's up (the renderer's Y); shown as found they would roll the
    // head and report angles about the wrong axis. Same direction, so the same score.
    for (const Camera& c : sphereCandidates(options.candidates, options.zoom)) {
        const auto dir = makeFrame(c, {0, 0, 0}, 1.0).direction;
        const Camera upright = uprightCamera(volume.volume(), {-dir[0], -dir[1], -dir[2]}, c);
        result.ranked.push_back({upright, patientAngles(volume.volume(), upright), 0.0});
    }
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
    for (std::size_t f = 0; f < features.size(); ++f) {
        const Mask& m = features[f].mask;
        if (m.empty() || m.count() == 0)
            throw InputError("feature " + std::to_string(f + 1) + ": the mask selects nothing");
        (void)makeFrame(features[f].camera, {0, 0, 0}, 1.0);  // throws on a bad camera
    }
    return rank(volume, lut, features, options);
}

}  // namespace tfs
