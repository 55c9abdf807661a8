#include "clip_geometry.h"

#include <algorithm>

namespace tfs::gui {
namespace {

double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

bool sameClipping(const Clipping& a, const Clipping& b) {
    if (a.box.has_value() != b.box.has_value() || (a.box && a.box->bounds != b.box->bounds) ||
        a.cap != b.cap || a.planes.size() != b.planes.size())
        return false;
    for (std::size_t i = 0; i < a.planes.size(); ++i)
        if (a.planes[i].normal != b.planes[i].normal || a.planes[i].d != b.planes[i].d)
            return false;
    return true;
}

Point3 volumeCentre(const Volume& volume) {
    const auto e = volume.extent();
    return {volume.origin[0] + e[0] / 2, volume.origin[1] + e[1] / 2, volume.origin[2] + e[2] / 2};
}

std::optional<QPointF> projectToImage(const Volume& volume, const Camera& camera, const Point3& p) {
    const double radius = volume.boundingRadius();
    const CameraFrame f = makeFrame(camera, volumeCentre(volume), radius > 0 ? radius : 0.5);
    const Point3 d{p[0] - f.position[0], p[1] - f.position[1], p[2] - f.position[2]};
    double u = dot(d, f.right), w = dot(d, f.up);
    if (f.projection == Projection::Perspective) {
        const double depth = dot(d, f.direction);
        if (depth <= 1e-9) return std::nullopt;
        u /= depth;
        w /= depth;
    }
    // The ray generator: u = (x - 1/2) * 2 halfHeight on an image of unit height.
    const double scale = 2.0 * f.halfHeight;
    return QPointF(0.5 + u / scale, 0.5 - w / scale);
}

std::vector<ClipHandle> clipHandles(const Clipping& clipping, const Volume& volume) {
    std::vector<ClipHandle> out;
    if (clipping.box) {
        const auto& b = clipping.box->bounds;
        const Point3 mid{(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2};
        for (int a = 0; a < 3; ++a)
            for (int side = 0; side < 2; ++side) {
                ClipHandle h;
                h.kind = ClipHandle::Face;
                h.index = 2 * a + side;
                h.at = mid;
                h.at[a] = b[2 * a + side];
                h.axis[a] = 1.0;
                out.push_back(h);
            }
    }
    const Point3 c = volumeCentre(volume);
    for (int i = 0; i < int(clipping.planes.size()); ++i) {
        const ClipPlane& plane = clipping.planes[i];
        const double off = dot(plane.normal, c) - plane.d;
        ClipHandle h;
        h.kind = ClipHandle::Plane;
        h.index = i;
        for (int k = 0; k < 3; ++k) h.at[k] = c[k] - off * plane.normal[k];
        h.axis = plane.normal;
        out.push_back(h);
    }
    return out;
}

Clipping movedHandle(const Clipping& clipping, const ClipHandle& handle, double mm,
                     const Volume& volume) {
    Clipping out = clipping;
    if (handle.kind == ClipHandle::Plane) {
        if (handle.index < int(out.planes.size())) out.planes[handle.index].d += mm;
        return out;
    }
    if (!out.box) return out;
    auto& b = out.box->bounds;
    const int axis = handle.index / 2;
    const double gap = volume.spacing[axis];
    const double moved = b[handle.index] + mm;
    b[handle.index] = handle.index % 2 == 0 ? std::min(moved, b[handle.index + 1] - gap)
                                            : std::max(moved, b[handle.index - 1] + gap);
    return out;
}

}  // namespace tfs::gui
