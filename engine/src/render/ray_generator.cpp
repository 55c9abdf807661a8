#include <algorithm>
#include <cmath>
#include <limits>

#include "render_internal.h"
#include "tfs/core/error.h"

namespace tfs::render_detail {

RayGenerator::RayGenerator(const PreparedVolume::Impl& v, const Camera& camera,
                           const RenderSettings& settings) {
    if (settings.width < 1 || settings.height < 1 || settings.width > 16384 ||
        settings.height > 16384)
        throw InputError("image size must be between 1x1 and 16384x16384, got " +
                         std::to_string(settings.width) + "x" + std::to_string(settings.height));
    if (!(settings.samplesPerVoxel > 0.0) || settings.samplesPerVoxel > 64.0)
        throw InputError("samples per voxel must lie in (0, 64]");
    validate(settings.clipping, v.volume, "clipping");
    clipping_ = settings.clipping;
    frame_ = makeFrame(camera, v.centre, v.radius);
    origin_ = v.volume.origin;
    spacing_ = v.volume.spacing;
    const auto e = v.volume.extent();
    boxMax_ = {origin_[0] + e[0], origin_[1] + e[1], origin_[2] + e[2]};
    step_ = *std::min_element(spacing_.begin(), spacing_.end()) / settings.samplesPerVoxel;
    width_ = settings.width;
    height_ = settings.height;
    pixel_ = 2.0 * frame_.halfHeight / height_;  // square pixels; the height fits the view
}

Ray RayGenerator::ray(int x, int y) const {
    const double u = (x + 0.5 - width_ / 2.0) * pixel_;
    const double w = (height_ / 2.0 - y - 0.5) * pixel_;
    Vec3 o, d;
    for (int q = 0; q < 3; ++q) {
        if (frame_.projection == Projection::Orthographic) {
            o[q] = frame_.position[q] + u * frame_.right[q] + w * frame_.up[q];
            d[q] = frame_.direction[q];
        } else {
            o[q] = frame_.position[q];
            d[q] = frame_.direction[q] + u * frame_.right[q] + w * frame_.up[q];
        }
    }
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (double& c : d) c /= len;

    Ray r;
    r.towardEye = {float(-d[0]), float(-d[1]), float(-d[2])};
    const RayInterval span = interval(o, d);
    if (span.empty()) return r;
    double t0 = span.tNear, t1 = span.tFar;
    if (clipping_.active()) {
        bool cut = false;
        Vec3 normal{};
        if (!clipInterval(clipping_, o, d, t0, t1, cut, &normal)) return r;
        r.cap = cut && clipping_.cap;
        r.capNormal = {float(normal[0]), float(normal[1]), float(normal[2])};
    }
    // Samples on planes at multiples of the step from the eye/view plane: no ring artifacts
    // from rays starting at different depths.
    const double first = std::ceil(t0 / step_) * step_;
    if (first > t1) return r;
    r.count = static_cast<int>(std::floor((t1 - first) / step_)) + 1;
    for (int q = 0; q < 3; ++q) {
        r.start[q] = static_cast<float>((o[q] + first * d[q] - origin_[q]) / spacing_[q]);
        r.step[q] = static_cast<float>(step_ * d[q] / spacing_[q]);
    }
    return r;
}

RayInterval RayGenerator::interval(const Vec3& o, const Vec3& d) const {
    // Slab intersection with the box spanned by the voxel centres, in front of the origin.
    RayInterval r{0.0, std::numeric_limits<double>::infinity()};
    for (int q = 0; q < 3; ++q) {
        if (std::fabs(d[q]) < 1e-12) {
            if (o[q] < origin_[q] || o[q] > boxMax_[q]) return {};
            continue;
        }
        double a = (origin_[q] - o[q]) / d[q], b = (boxMax_[q] - o[q]) / d[q];
        if (a > b) std::swap(a, b);
        r.tNear = std::max(r.tNear, a);
        r.tFar = std::min(r.tFar, b);
    }
    return r;
}

CompositeTable makeCompositeTable(const Lut& lut, double stepLength, double unitDistance) {
    CompositeTable t;
    t.domain = lut.domain;
    t.entries.resize(lut.rgba.size());
    const double exponent = stepLength / unitDistance;
    for (std::size_t i = 0; i < lut.rgba.size(); ++i) {
        const auto& c = lut.rgba[i];
        const float a = c[3] <= 0.0f ? 0.0f
                        : c[3] >= 1.0f
                            ? 1.0f
                            : static_cast<float>(1.0 - std::pow(1.0 - double(c[3]), exponent));
        t.entries[i] = {a * c[0], a * c[1], a * c[2], a};
    }
    return t;
}

double unitDistance(const PreparedVolume::Impl& v, const RenderSettings& settings) {
    if (settings.opacityUnitDistance > 0.0) return settings.opacityUnitDistance;
    return *std::min_element(v.volume.spacing.begin(), v.volume.spacing.end());
}

std::vector<Tile> makeTiles(int width, int height) {
    constexpr int kTile = 32;
    std::vector<Tile> tiles;
    for (int y = 0; y < height; y += kTile)
        for (int x = 0; x < width; x += kTile)
            tiles.push_back({x, y, std::min(x + kTile, width), std::min(y + kTile, height)});
    return tiles;
}

}  // namespace tfs::render_detail
