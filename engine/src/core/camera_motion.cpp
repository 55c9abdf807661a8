#include "tfs/core/camera_motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tfs/core/vec3.h"
#include "tfs/core/views.h"

namespace tfs {
namespace {

using Vec = Vec3;
constexpr double kDegrees = 180.0 / std::numbers::pi;

}  // namespace

Camera turntable(const Camera& camera, const Vec& upIn, double azimuth, double elevation) {
    const Vec axis = normalised(upIn);
    const CameraFrame f = makeFrame(camera, {0, 0, 0}, 1.0);
    Vec eye{-f.direction[0], -f.direction[1], -f.direction[2]};
    Vec up = f.up;
    // Upright first: the image's up becomes the axis's projection (or its opposite, whichever
    // is nearer, so a face-up superior view does not flip on the first pixel of a drag).
    const Vec projected =
        normalised({axis[0] - dot(axis, eye) * eye[0], axis[1] - dot(axis, eye) * eye[1],
                    axis[2] - dot(axis, eye) * eye[2]});
    const bool onAxis = std::abs(dot(axis, eye)) > 1.0 - 1e-9;
    if (!onAxis)
        up = dot(projected, up) >= 0 ? projected : Vec{-projected[0], -projected[1], -projected[2]};
    eye = rotate(eye, axis, azimuth);
    up = rotate(up, axis, azimuth);
    // Upright, the image's right axis is horizontal: turning about it changes the elevation
    // by the angle turned (its sign given by whether the head is up or down in the image).
    const Vec right = normalised(cross(up, eye));
    const double now = std::asin(std::clamp(dot(eye, axis), -1.0, 1.0)) * kDegrees;
    const double sign = dot(up, axis) >= 0 ? 1.0 : -1.0;
    const double lo = std::min(-kTurntableMaxElevation, now),
                 hi = std::max(kTurntableMaxElevation, now);
    const double turn = (std::clamp(now + sign * elevation, lo, hi) - now) * sign;
    eye = rotate(eye, right, -turn);
    up = rotate(up, right, -turn);
    return cameraFromDirections(eye, up, camera);
}

Camera trackball(const Camera& camera, double horizontal, double vertical) {
    const CameraFrame f = makeFrame(camera, {0, 0, 0}, 1.0);
    Vec eye{-f.direction[0], -f.direction[1], -f.direction[2]};
    Vec up = f.up;
    eye = rotate(eye, up, horizontal);
    const Vec right = normalised(cross(up, eye));
    eye = rotate(eye, right, -vertical);
    up = rotate(up, right, -vertical);
    return cameraFromDirections(eye, up, camera);
}

}  // namespace tfs
