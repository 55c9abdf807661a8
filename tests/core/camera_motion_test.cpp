// Turntable and trackball drags: the turntable keeps the patient's head upright whatever the
// drags, stops short of the poles and turns about the superior axis.
#include "tfs/core/camera_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tfs/core/vec3.h"
#include "tfs/core/views.h"

namespace tfs {
namespace {

using Vec = std::array<double, 3>;

Vec eyeOf(const Camera& c) {
    const auto d = makeFrame(c, {0, 0, 0}, 1.0).direction;
    return {-d[0], -d[1], -d[2]};
}
double elevationAbove(const Camera& c, const Vec& axis) {
    return std::asin(std::clamp(dot(eyeOf(c), axis), -1.0, 1.0)) * 180.0 / 3.141592653589793;
}

// Voxel axes turned 30 degrees about superior and tilted: the superior axis is no voxel axis.
Volume obliqueVolume() {
    Volume v;
    v.orientationKnown = true;
    const double c = std::cos(0.5236), s = std::sin(0.5236);
    v.axes = {{{c, s, 0}, {-s * 0.8, c * 0.8, 0.6}, {s * 0.6, -c * 0.6, 0.8}}};
    return v;
}

TEST(CameraMotion, TurntableKeepsTheHeadUprightThroughAnyDrags) {
    const Volume v = obliqueVolume();
    const Vec up = superiorAxis(v);
    Camera c = viewCamera(v, NamedView::Anterior);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> step(-40.0, 40.0);
    for (int i = 0; i < 200; ++i) {
        c = turntable(c, up, step(rng), step(rng));
        const CameraFrame f = makeFrame(c, {0, 0, 0}, 1.0);
        // Upright: the image's horizontal axis is level, and superior points up the image.
        EXPECT_NEAR(dot(f.right, up), 0.0, 1e-9) << "drag " << i;
        EXPECT_GT(dot(f.up, up), 0.0) << "drag " << i;
        EXPECT_LE(std::abs(elevationAbove(c, up)), kTurntableMaxElevation + 1e-6) << "drag " << i;
    }
}

TEST(CameraMotion, TurntableTurnsAboutTheSuperiorAxisAndStopsShortOfThePole) {
    const Volume v = obliqueVolume();
    const Vec up = superiorAxis(v);
    const Camera front = viewCamera(v, NamedView::Anterior);
    // A horizontal drag of 90 degrees: from the front to a side, at the same height.
    const Camera side = turntable(front, up, 90.0, 0.0);
    EXPECT_NEAR(std::abs(patientAngles(v, side).azimuth), 90.0, 1e-6);
    EXPECT_NEAR(patientAngles(v, side).elevation, 0.0, 1e-6);
    // The two signs turn opposite ways.
    EXPECT_NEAR(patientAngles(v, turntable(front, up, -90.0, 0.0)).azimuth,
                -patientAngles(v, side).azimuth, 1e-6);
    // A vertical drag raises the eye by the angle, then stops at the clamp.
    EXPECT_NEAR(patientAngles(v, turntable(front, up, 0.0, 30.0)).elevation, 30.0, 1e-6);
    EXPECT_NEAR(patientAngles(v, turntable(front, up, 0.0, 400.0)).elevation,
                kTurntableMaxElevation, 1e-6);
    EXPECT_NEAR(patientAngles(v, turntable(front, up, 0.0, -400.0)).elevation,
                -kTurntableMaxElevation, 1e-6);
    // From the superior view (beyond the clamp) a drag may come back, never go further.
    const Camera top = viewCamera(v, NamedView::Superior);
    EXPECT_NEAR(patientAngles(v, turntable(top, up, 0.0, -20.0)).elevation, 70.0, 1e-6);
    EXPECT_NEAR(patientAngles(v, turntable(top, up, 0.0, 20.0)).elevation, 90.0, 1e-6);
    // Zoom and projection ride along.
    Camera zoomed = front;
    zoomed.zoom = 2.5;
    zoomed.projection = Projection::Perspective;
    const Camera turned = turntable(zoomed, up, 10.0, 10.0);
    EXPECT_EQ(turned.zoom, 2.5);
    EXPECT_EQ(turned.projection, Projection::Perspective);
}

TEST(CameraMotion, TrackballTurnsAboutTheImageAxesAndMayPassThePole) {
    const Volume v = obliqueVolume();
    const Camera front = viewCamera(v, NamedView::Anterior);
    const Camera over = trackball(front, 0.0, 120.0);
    // Over the top: the eye is behind the head, upside down.
    EXPECT_NEAR(patientAngles(v, over).elevation, 60.0, 1e-6);
    EXPECT_LT(dot(makeFrame(over, {0, 0, 0}, 1.0).up, superiorAxis(v)), 0.0);
    const Camera side = trackball(front, 90.0, 0.0);
    EXPECT_NEAR(std::abs(patientAngles(v, side).azimuth), 90.0, 1e-6);
}

}  // namespace
}  // namespace tfs
