#pragma once
// Camera moves for mouse drags, as in 3D Slicer and ParaView. A turntable keeps a chosen axis
// (the patient's superior) pointing up in the image: horizontal drags turn the eye about that
// axis, vertical drags tilt it toward the axis but never over the pole, so the head never rolls
// or flips. A trackball turns about the image's own axes and may roll the view.
#include <array>

#include "tfs/core/camera.h"

namespace tfs {

/// Closest the turntable's eye comes to the up axis, in degrees of elevation.
inline constexpr double kTurntableMaxElevation = 85.0;

/// The camera after turning the eye by `azimuth` degrees about `up` (renderer frame, need not be
/// unit) and then by `elevation` degrees toward it, elevation clamped to +-kTurntableMaxElevation
/// (a camera already beyond the clamp, such as the superior view, may only come back). The
/// result is upright: `up`'s projection on the image points up (or, for a view that starts
/// upside down, down, so a drag never jumps). Zoom and projection are kept. Does not throw on a
/// valid camera and a non-zero `up`.
Camera turntable(const Camera& camera, const std::array<double, 3>& up, double azimuth,
                 double elevation);

/// The camera after turning the eye by `horizontal` degrees about the image's vertical axis and
/// `vertical` degrees about its horizontal axis (both the view's own, so the view may roll).
Camera trackball(const Camera& camera, double horizontal, double vertical);

}  // namespace tfs
