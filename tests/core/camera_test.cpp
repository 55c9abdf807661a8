#include "tfs/core/camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tfs/core/error.h"

namespace tfs {
namespace {

constexpr double kTol = 1e-12;

TEST(Camera, DefaultLooksDownMinusZWithUpY) {
    const CameraFrame f = makeFrame(Camera{}, {0, 0, 0}, 10.0);
    EXPECT_NEAR(f.direction[2], -1.0, kTol);
    EXPECT_NEAR(f.up[1], 1.0, kTol);
    EXPECT_NEAR(f.right[0], 1.0, kTol);
    EXPECT_NEAR(f.halfHeight, 10.0, kTol);
    EXPECT_GT(f.position[2], 10.0);  // outside the bounding sphere
}

TEST(Camera, PanShiftsTheViewAlongItsOwnAxes) {
    Camera c;
    c.azimuth = 30;
    c.elevation = 20;
    const CameraFrame f = makeFrame(c, {1, 2, 3}, 10.0);
    c.panX = 0.5;
    c.panY = -0.25;
    const CameraFrame p = makeFrame(c, {1, 2, 3}, 10.0);
    for (int q = 0; q < 3; ++q) {
        EXPECT_NEAR(p.direction[q], f.direction[q], kTol);
        EXPECT_NEAR(p.position[q], f.position[q] + 5.0 * f.right[q] - 2.5 * f.up[q], 1e-9);
    }
    EXPECT_FALSE(c == Camera{});  // equality sees the pan
    c.panY = std::nan("");
    EXPECT_THROW(makeFrame(c, {0, 0, 0}, 1.0), InputError);
}

TEST(Camera, AzimuthNinetyMovesCameraToPlusX) {
    Camera c;
    c.azimuth = 90;
    const CameraFrame f = makeFrame(c, {0, 0, 0}, 1.0);
    EXPECT_NEAR(f.direction[0], -1.0, kTol);  // VTK: Azimuth(90) puts the camera on +X
    EXPECT_NEAR(f.up[1], 1.0, kTol);
}

TEST(Camera, ElevationNinetyLooksDownFromPlusY) {
    Camera c;
    c.elevation = 90;
    const CameraFrame f = makeFrame(c, {0, 0, 0}, 1.0);
    EXPECT_NEAR(f.direction[1], -1.0, kTol);
    EXPECT_NEAR(f.up[2], -1.0, kTol);  // view-up carried along, as OrthogonalizeViewUp gives
}

TEST(Camera, FrameIsOrthonormalForAnyAngles) {
    Camera c;
    c.azimuth = 37;
    c.elevation = -61;
    c.roll = 12;
    const CameraFrame f = makeFrame(c, {1, 2, 3}, 5.0);
    auto dot = [](auto a, auto b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    EXPECT_NEAR(dot(f.direction, f.up), 0.0, 1e-12);
    EXPECT_NEAR(dot(f.direction, f.right), 0.0, 1e-12);
    EXPECT_NEAR(dot(f.up, f.up), 1.0, 1e-12);
}

TEST(Camera, ZoomShrinksViewAndBadZoomIsRejected) {
    Camera c;
    c.zoom = 2.0;
    EXPECT_NEAR(makeFrame(c, {0, 0, 0}, 10.0).halfHeight, 5.0, kTol);
    c.zoom = 0.0;
    EXPECT_THROW(makeFrame(c, {0, 0, 0}, 10.0), InputError);
}

}  // namespace
}  // namespace tfs
