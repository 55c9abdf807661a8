#include "tfs/core/camera.h"

#include <cmath>
#include <numbers>

#include "tfs/core/error.h"
#include "tfs/core/vec3.h"

namespace tfs {
using Vec = Vec3;

CameraFrame makeFrame(const Camera& camera, const Vec& centre, double radius) {
    if (!std::isfinite(camera.azimuth) || !std::isfinite(camera.elevation) ||
        !std::isfinite(camera.roll) || !std::isfinite(camera.panX) || !std::isfinite(camera.panY))
        throw InputError("camera angles and pan must be finite numbers");
    if (!(camera.zoom > 0.0) || !std::isfinite(camera.zoom))
        throw InputError("camera zoom must be a positive number, got " +
                         std::to_string(camera.zoom));
    if (camera.projection == Projection::Perspective &&
        !(camera.viewAngle > 0.0 && camera.viewAngle < 180.0))
        throw InputError("camera view angle must lie in (0, 180) degrees");

    // VTK's default camera: at +Z looking at the focal point, up +Y. Azimuth rotates the
    // position about view-up; elevation about the right axis, carrying view-up with it.
    Vec toEye{0, 0, 1}, up{0, 1, 0};
    toEye = rotate(toEye, up, camera.azimuth);
    const Vec right = cross(up, toEye);  // unit: up and toEye stay orthonormal
    toEye = rotate(toEye, right, -camera.elevation);
    up = rotate(up, right, -camera.elevation);
    const Vec dir{-toEye[0], -toEye[1], -toEye[2]};
    up = rotate(up, dir, -camera.roll);

    CameraFrame f;
    f.direction = dir;
    f.up = up;
    f.right = cross(dir, up);
    f.projection = camera.projection;
    if (camera.projection == Projection::Orthographic) {
        f.halfHeight = radius / camera.zoom;
        const double back = 2.0 * radius;  // the view plane sits outside the bounding sphere
        f.position = {centre[0] + toEye[0] * back, centre[1] + toEye[1] * back,
                      centre[2] + toEye[2] * back};
    } else {
        // VTK's ResetCamera distance, then Zoom() narrows the view angle.
        const double half = camera.viewAngle * std::numbers::pi / 360.0;
        const double distance = radius / std::sin(half);
        f.halfHeight = std::tan(half) / camera.zoom;
        f.position = {centre[0] + toEye[0] * distance, centre[1] + toEye[1] * distance,
                      centre[2] + toEye[2] * distance};
    }
    for (int q = 0; q < 3; ++q)
        f.position[q] += (camera.panX * f.right[q] + camera.panY * f.up[q]) * radius;
    return f;
}

}  // namespace tfs
