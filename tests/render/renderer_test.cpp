// Renders of synthetic phantoms whose images are known analytically.
#include "tfs/render/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "phantoms.h"
#include "render_helpers.h"
#include "tfs/core/error.h"

namespace tfs {
namespace {

using test::measure;

RenderSettings unshaded(int size) {
    RenderSettings s;
    s.width = s.height = size;
    s.shading.enabled = false;
    return s;
}

TEST(Renderer, OpaqueSphereProjectsToDiskOfKnownArea) {
    const int n = 48;
    const double r = 12.0;
    const PreparedVolume vol(test::sphere(n, r));
    const Image img = render(vol, test::stepTf(400, 600, 1.0, {1, 1, 1}), Camera{}, unshaded(128));
    // The view height spans the bounding sphere's diameter sqrt(3) (n - 1).
    const double pixelsPerVoxel = 128.0 / (std::sqrt(3.0) * (n - 1));
    const double expected = std::numbers::pi * std::pow(r * pixelsPerVoxel, 2);
    const auto blob = measure(img);
    EXPECT_NEAR(blob.area, expected, 0.04 * expected);
    EXPECT_NEAR(blob.cx, 64.0, 0.5);
    EXPECT_NEAR(blob.cy, 64.0, 0.5);
}

TEST(Renderer, ZoomTwoDoublesTheDiskRadius) {
    const PreparedVolume vol(test::sphere(40, 8.0));
    const auto tf = test::stepTf(400, 600, 1.0, {1, 1, 1});
    Camera zoomed;
    zoomed.zoom = 2.0;
    const double a1 = measure(render(vol, tf, Camera{}, unshaded(128))).area;
    const double a2 = measure(render(vol, tf, zoomed, unshaded(128))).area;
    EXPECT_NEAR(a2 / a1, 4.0, 0.2);
}

TEST(Renderer, OpacityCorrectionMakesSlabTransmittanceIndependentOfSampling) {
    // A cube of constant value viewed face-on: every central ray crosses n-1 mm of material with
    // opacity a per 1 mm, so the transmitted share is (1 - a)^(n-1), whatever the step.
    const int n = 21;
    Volume v = test::sphere(n, 100.0);  // radius far beyond the box: all voxels inside
    const PreparedVolume vol(v);
    const double a = 0.05;
    const auto tf = test::stepTf(-1, 0, a, {0, 0, 0});  // black material, everything >= 0
    for (double spv : {1.0, 2.0, 4.0}) {
        RenderSettings s = unshaded(64);
        s.background = {1, 1, 1};
        s.samplesPerVoxel = spv;
        s.earlyTermination = 1.0f;
        const Image img = render(vol, tf, Camera{}, s);
        const double expected = 255.0 * std::pow(1.0 - a, n - 1);
        EXPECT_NEAR(img.pixel(32, 32)[0], expected, 2.0) << "samples per voxel " << spv;
    }
}

TEST(Renderer, EmptyTransferFunctionShowsTheBackground) {
    const PreparedVolume vol(test::sphere(24, 6.0));
    RenderSettings s = unshaded(32);
    s.background = {0.2f, 0.4f, 0.6f};
    const Image img = render(vol, test::stepTf(5000, 6000, 1.0, {1, 0, 0}), Camera{}, s);
    for (int y = 0; y < 32; y += 7)
        for (int x = 0; x < 32; x += 5) {
            EXPECT_EQ(img.pixel(x, y)[0], 51);
            EXPECT_EQ(img.pixel(x, y)[1], 102);
            EXPECT_EQ(img.pixel(x, y)[2], 153);
        }
}

TEST(Renderer, AzimuthTurnsTheSceneAboutViewUp) {
    // Material B (the only one above 1000) sits at +X. Seen from +Z (azimuth 0) it is right of
    // centre; from -Z (azimuth 180) left of centre; from +X (azimuth 90) in front, i.e. centred.
    const PreparedVolume vol(test::twoMaterial(48));
    const auto onlyB = test::stepTf(1000, 1200, 1.0, {1, 1, 1});
    Camera c;
    const auto front = measure(render(vol, onlyB, c, unshaded(96)));
    c.azimuth = 180;
    const auto back = measure(render(vol, onlyB, c, unshaded(96)));
    c.azimuth = 90;
    const auto side = measure(render(vol, onlyB, c, unshaded(96)));
    EXPECT_GT(front.cx, 56.0);
    EXPECT_LT(back.cx, 40.0);
    EXPECT_NEAR(side.cx, 48.0, 1.0);
}

TEST(Renderer, PanMovesTheSceneAcrossTheImage) {
    // The view height spans the bounding sphere's diameter: a pan of 0.5 radii to the right
    // moves the scene a quarter of the image to the left, 0.5 up moves it a quarter down.
    const PreparedVolume vol(test::sphere(40, 8.0));
    const auto tf = test::stepTf(400, 600, 1.0, {1, 1, 1});
    const auto centred = measure(render(vol, tf, Camera{}, unshaded(96)));
    Camera panned;
    panned.panX = 0.5;
    panned.panY = 0.5;
    const auto moved = measure(render(vol, tf, panned, unshaded(96)));
    EXPECT_NEAR(moved.cx, centred.cx - 24.0, 1.0);
    EXPECT_NEAR(moved.cy, centred.cy + 24.0, 1.0);
    EXPECT_NEAR(moved.area, centred.area, centred.area * 0.02);  // moved, not scaled
}

TEST(Renderer, AnisotropicSpacingKeepsPhysicalAspect) {
    // A voxel sphere with 2 mm slices is a 2:1 ellipsoid in space; seen from the side (azimuth
    // 90: +Z runs horizontally) its silhouette is twice as wide as tall.
    const PreparedVolume vol(test::sphere(40, 8.0, 1000, 0, {1.0, 1.0, 2.0}));
    Camera side;
    side.azimuth = 90;
    const auto blob =
        measure(render(vol, test::stepTf(400, 600, 1.0, {1, 1, 1}), side, unshaded(160)));
    const double w = blob.maxX - blob.minX + 1, h = blob.maxY - blob.minY + 1;
    EXPECT_NEAR(w / h, 2.0, 0.12);
}

TEST(Renderer, HeadlightShadingOfSphereCentreIsAmbientPlusDiffusePlusSpecular) {
    const PreparedVolume vol(test::sphere(48, 14.0));
    RenderSettings s;
    s.width = s.height = 96;
    const Rgb grey{0.5f, 0.5f, 0.5f};
    const Image img = render(vol, test::stepTf(400, 600, 1.0, grey), Camera{}, s);
    const double expected =
        255.0 * ((s.shading.ambient + s.shading.diffuse) * 0.5 + s.shading.specular);
    EXPECT_NEAR(img.pixel(48, 48)[0], expected, 4.0);
    // Near the silhouette the normal turns away from the light: darker than the centre.
    const auto blob = measure(img);
    EXPECT_LT(img.pixel(blob.minX + 1, 48)[0], img.pixel(48, 48)[0] - 40);
}

TEST(Renderer, PerspectiveDiskMatchesTheSilhouetteAngle) {
    const int n = 48;
    const double r = 12.0;
    const PreparedVolume vol(test::sphere(n, r));
    Camera c;
    c.projection = Projection::Perspective;
    const Image img = render(vol, test::stepTf(400, 600, 1.0, {1, 1, 1}), c, unshaded(128));
    const double R = 0.5 * std::sqrt(3.0) * (n - 1);
    const double d = R / std::sin(15.0 * std::numbers::pi / 180.0);
    const double tanSilhouette = std::tan(std::asin(r / d));
    const double radiusPx = tanSilhouette / std::tan(15.0 * std::numbers::pi / 180.0) * 64.0;
    const double expected = std::numbers::pi * radiusPx * radiusPx;
    EXPECT_NEAR(measure(img).area, expected, 0.05 * expected);
}

TEST(Renderer, ThreadCountDoesNotChangeTheImage) {
    const PreparedVolume vol(test::nestedShellCore(40));
    const auto tf = test::bandTf(300, 700, 100, 0.3, {1, 0.8f, 0.6f});
    RenderSettings s;
    s.width = s.height = 64;
    s.threads = 1;
    const Image a = render(vol, tf, Camera{}, s);
    s.threads = 2;
    const Image b = render(vol, tf, Camera{}, s);
    EXPECT_EQ(a.rgb, b.rgb);
}

TEST(Renderer, BadSizeIsRejected) {
    const PreparedVolume vol(test::sphere(16, 4.0));
    RenderSettings s;
    s.width = 0;
    EXPECT_THROW(render(vol, test::stepTf(0, 1, 1, {1, 1, 1}), Camera{}, s), InputError);
}

TEST(Renderer, TooThinVolumeIsRejected) {
    Volume v;
    v.dims = {4, 4, 1};
    v.data.assign(16, 1.0f);
    v.source = "thin.nrrd";
    EXPECT_THROW(PreparedVolume{v}, InputError);
}

}  // namespace
}  // namespace tfs
