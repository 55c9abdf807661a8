#pragma once
// Where world points (mm) land in the rendered image, and the handles of a clipping there: the
// inverse of the ray generator's pixel -> ray mapping (same frame: the volume box's centre, its
// bounding radius; the image square, its height fitting the view), so the handles sit on the
// cuts the renderer makes.
#include <QPointF>
#include <array>
#include <optional>
#include <vector>

#include "tfs/core/camera.h"
#include "tfs/core/volume.h"
#include "tfs/render/clipping.h"

namespace tfs::gui {

using Point3 = std::array<double, 3>;

/// The point in image fractions: (0, 0) the top left corner, (1, 1) the bottom right; nothing
/// for a point at or behind a perspective eye. Throws InputError for a bad camera.
std::optional<QPointF> projectToImage(const Volume& volume, const Camera& camera, const Point3& p);

[[nodiscard]] Point3 volumeCentre(const Volume& volume);

/// The same box, planes and cap, exactly.
[[nodiscard]] bool sameClipping(const Clipping& a, const Clipping& b);

/// A handle of the clipping: crop face (axis 0-2, side 0 = low bound, 1 = high) or plane.
struct ClipHandle {
    enum Kind { Face, Plane } kind = Face;
    int index = 0;  ///< face: 2 * axis + side (the bound it moves); plane: its index
    Point3 at{};    ///< world position: the face's centre, the plane's point nearest the centre
    Point3 axis{};  ///< unit direction the handle moves along (a world axis, the plane normal)
};

[[nodiscard]] std::vector<ClipHandle> clipHandles(const Clipping& clipping, const Volume& volume);

/// The clipping with `handle` moved by `mm` along its axis: a bound (kept at least one voxel
/// from the opposite bound) or a plane's d.
[[nodiscard]] Clipping movedHandle(const Clipping& clipping, const ClipHandle& handle, double mm,
                                   const Volume& volume);

}  // namespace tfs::gui
