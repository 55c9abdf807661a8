// Clipping: a crop box and half-space planes narrow every ray (direct and cached paths), and
// the cap shades the cut surface with the cut's normal. Known answers on a sphere phantom.
#include "tfs/render/clipping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "phantoms.h"
#include "render_helpers.h"
#include "tfs/core/error.h"
#include "tfs/render/ray_cache.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/lut.h"

namespace tfs {
namespace {

constexpr int kSize = 64;
constexpr double kCentre = 31.5;  // the 64^3 phantom's centre (mm, spacing 1, origin 0)

RenderSettings settings(const Clipping& clipping = {}) {
    RenderSettings s;
    s.width = s.height = kSize;
    s.threads = 1;
    s.clipping = clipping;
    return s;
}

// Opaque grey wherever the sphere (value 1000) is.
TransferFunction opaqueGrey() { return test::stepTf(400, 600, 1.0, {0.5f, 0.5f, 0.5f}); }

bool isBackground(const Image& image, int x, int y) {
    const auto* p = image.pixel(x, y);
    return p[0] == 0 && p[1] == 0 && p[2] == 0;
}

class ClippingRender : public ::testing::Test {
  protected:
    PreparedVolume vol{test::sphere(64, 20.0)};
};

TEST_F(ClippingRender, PlaneAlongTheViewKeepsExactlyTheHalfItFaces) {
    // The camera looks down -z with +x to the right: pixel column x's rays sit at world
    // x = centre + (x + 0.5 - 32) * pixel, so the plane x >= centre keeps columns 32.. whole
    // (their rays never meet the plane) and removes columns 0..31.
    const Image full = render(vol, opaqueGrey(), Camera{}, settings());
    Clipping c;
    c.planes.push_back(makePlane({1, 0, 0}, kCentre, "test"));
    const Image cut = render(vol, opaqueGrey(), Camera{}, settings(c));
    int kept = 0, expectedKept = 0, leftLit = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            if (x < kSize / 2) {
                leftLit += isBackground(cut, x, y) ? 0 : 1;
            } else {
                expectedKept += isBackground(full, x, y) ? 0 : 1;
                kept += isBackground(cut, x, y) ? 0 : 1;
                for (int q = 0; q < 3; ++q) ASSERT_EQ(full.pixel(x, y)[q], cut.pixel(x, y)[q]);
            }
        }
    EXPECT_EQ(0, leftLit);
    EXPECT_EQ(expectedKept, kept);
    // The kept half-disc: pi r^2 / 2 of a sphere of radius ~20.5 mm (the one-voxel ramp)
    // in pixels of 2 * radius_bound / 64 mm.
    const double pixel = 2.0 * std::sqrt(3.0) * kCentre / kSize;
    const double expectedArea = 0.5 * M_PI * 20.5 * 20.5 / (pixel * pixel);
    EXPECT_NEAR(expectedArea, kept, 0.08 * expectedArea);
}

TEST_F(ClippingRender, CropBoxKeepsTheSameHalfAsThePlane) {
    Clipping plane, box;
    plane.planes.push_back(makePlane({1, 0, 0}, kCentre, "test"));
    box.box = CropBox{{kCentre, 100, -5, 100, -5, 100}};  // reaching past the volume is fine
    const Image a = render(vol, opaqueGrey(), Camera{}, settings(plane));
    const Image b = render(vol, opaqueGrey(), Camera{}, settings(box));
    const auto d = compareImages(a, b);
    EXPECT_EQ(0, d.maxAbs);
}

TEST_F(ClippingRender, CapShadesTheCutWithThePlaneNormal) {
    // Keep z <= centre: the front half goes and the rays enter through the cut, facing the
    // eye. The first sample lies in the homogeneous interior (gradient 0), so without the cap
    // it is unshaded: (ambient + diffuse) * 0.5 = 0.45 -> 115. With the cap its normal faces
    // the headlight: 0.9 * 0.5 + specular 0.25 = 0.70 -> 179.
    Clipping c;
    c.planes.push_back(makePlane({0, 0, -1}, -kCentre, "test"));
    const Image plain = render(vol, opaqueGrey(), Camera{}, settings(c));
    c.cap = true;
    const Image capped = render(vol, opaqueGrey(), Camera{}, settings(c));
    const RayCache cache(vol, Camera{}, settings(c), vol.lutDomain(settings(c), false));
    const Image cached = cache.render(opaqueGrey());
    const double pixel = 2.0 * std::sqrt(3.0) * kCentre / kSize;
    int checked = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const double r = std::hypot(x + 0.5 - 32, y + 0.5 - 32) * pixel;
            if (r > 17.0) continue;  // well inside the cut disc
            ++checked;
            EXPECT_NEAR(115, plain.pixel(x, y)[0], 1) << x << "," << y;
            EXPECT_NEAR(179, capped.pixel(x, y)[0], 1) << x << "," << y;
            EXPECT_NEAR(179, cached.pixel(x, y)[0], 1) << x << "," << y;
        }
    EXPECT_GT(checked, 200);
}

TEST_F(ClippingRender, CapWorksOnTheCropBoxFaceToo) {
    Clipping c;
    c.box = CropBox{{0, 63, 0, 63, 0, kCentre}};
    c.cap = true;
    const Image capped = render(vol, opaqueGrey(), Camera{}, settings(c));
    EXPECT_NEAR(179, capped.pixel(32, 32)[0], 1);
    EXPECT_NEAR(179, capped.pixel(28, 36)[0], 1);
}

TEST(ClippingCache, CachedPathMatchesDirectUnderClipping) {
    // An oblique view of the shell phantom through a box, two planes and a cap: the cached
    // samples lie inside the clipped interval, within the paths' stated tolerance.
    const PreparedVolume vol(test::nestedShellCore(48));
    TransferFunction1D tf = test::bandTf(300, 700, 60, 0.3, {0.9f, 0.6f, 0.5f});
    tf.color.push_back({1500, {1.0f, 1.0f, 0.9f}});
    tf.opacity.push_back({1200, 0.0});
    tf.opacity.push_back({1400, 0.9});
    Clipping c;
    c.box = CropBox{{4, 40, 2, 45, 0, 47}};
    c.planes.push_back(makePlane({1, 1, 0}, 40, "test"));
    c.planes.push_back(makePlane({0, -0.3, 1}, 5, "test"));
    c.cap = true;
    Camera cam;
    cam.azimuth = 35;
    cam.elevation = 20;
    RenderSettings s = settings(c);
    const Image direct = render(vol, TransferFunction(tf), cam, s);
    const RayCache cache(vol, cam, s, vol.lutDomain(s, false));
    const Image cached = cache.render(TransferFunction(tf));
    const auto d = compareImages(direct, cached);
    EXPECT_LT(d.meanAbs, 0.5);
    EXPECT_LE(d.maxAbs, 12);
    // And the clipping did something: the unclipped image differs.
    const Image unclipped = render(vol, TransferFunction(tf), cam, settings());
    EXPECT_GT(compareImages(direct, unclipped).meanAbs, 2.0);
}

TEST(ClipInterval, NarrowsARayToTheKeptSlab) {
    Clipping c;
    c.planes.push_back(makePlane({2, 0, 0}, 10, "test"));   // x >= 5
    c.planes.push_back(makePlane({-1, 0, 0}, -8, "test"));  // x <= 8
    double t0 = 0, t1 = 100;
    bool cut = false;
    std::array<double, 3> n{};
    ASSERT_TRUE(clipInterval(c, {0, 0, 0}, {1, 0, 0}, t0, t1, cut, &n));
    EXPECT_NEAR(5.0, t0, 1e-12);
    EXPECT_NEAR(8.0, t1, 1e-12);
    EXPECT_TRUE(cut);
    EXPECT_NEAR(1.0, n[0], 1e-12);
    // A ray starting inside the kept slab enters through nothing.
    t0 = 0;
    t1 = 100;
    ASSERT_TRUE(clipInterval(c, {6, 0, 0}, {1, 0, 0}, t0, t1, cut, &n));
    EXPECT_FALSE(cut);
    EXPECT_NEAR(2.0, t1, 1e-12);
    // Parallel to the planes and outside: nothing left.
    t0 = 0;
    t1 = 100;
    EXPECT_FALSE(clipInterval(c, {2, 0, 0}, {0, 1, 0}, t0, t1, cut, &n));
    EXPECT_TRUE(keeps(c, {6, 3, -1}));
    EXPECT_FALSE(keeps(c, {4.9, 0, 0}));
}

TEST(ClipLerp, MidpointOfTwoPlaneKeysAndTwoBoxes) {
    Clipping a, b;
    a.planes.push_back(makePlane({1, 0, 0}, 10, "a"));
    b.planes.push_back(makePlane({0, 1, 0}, 20, "b"));
    a.box = CropBox{{0, 10, 0, 10, 0, 10}};
    b.box = CropBox{{2, 30, 4, 20, 6, 10}};
    const Clipping m = lerp(a, b, 0.5);
    ASSERT_EQ(1u, m.planes.size());
    EXPECT_NEAR(1 / std::sqrt(2.0), m.planes[0].normal[0], 1e-12);
    EXPECT_NEAR(1 / std::sqrt(2.0), m.planes[0].normal[1], 1e-12);
    EXPECT_NEAR(0.0, m.planes[0].normal[2], 1e-12);
    EXPECT_NEAR(15.0, m.planes[0].d, 1e-12);
    const std::array<double, 6> expected{1, 20, 2, 15, 3, 10};
    for (int q = 0; q < 6; ++q) EXPECT_NEAR(expected[q], m.box->bounds[q], 1e-12);
    Clipping noBox = b;
    noBox.box.reset();
    EXPECT_THROW(lerp(a, noBox, 0.5), InputError);
    Clipping opposite;
    opposite.planes.push_back(makePlane({-1, 0, 0}, 0, "o"));
    opposite.box = a.box;
    EXPECT_THROW(lerp(a, opposite, 0.5), InputError);
}

TEST(ClippingInput, BadPlanesAndBoxesAreRefused) {
    const Volume v = test::sphere(16, 5.0);  // bounds 0..15 mm
    EXPECT_THROW(makePlane({0, 0, 0}, 1, "p"), InputError);
    EXPECT_THROW(makePlane({std::nan(""), 0, 1}, 1, "p"), InputError);
    EXPECT_THROW(makePlane({0, 0, 1}, std::numeric_limits<double>::infinity(), "p"), InputError);
    EXPECT_THROW(makeClipping(std::array<double, 6>{5, 2, 0, 15, 0, 15}, {}, false, "c"),
                 InputError);
    EXPECT_THROW(
        makeClipping(std::nullopt, std::vector<std::array<double, 4>>(7, {0, 0, 1, 0}), false, "c"),
        InputError);
    Clipping outside;
    outside.box = CropBox{{20, 30, 0, 15, 0, 15}};
    EXPECT_THROW(validate(outside, v, "c"), InputError);
    Clipping inside;
    inside.box = CropBox{{-5, 8, 0, 15, 0, 15}};
    EXPECT_NO_THROW(validate(inside, v, "c"));
    // The renderer checks too.
    const PreparedVolume pv(v);
    RenderSettings s;
    s.width = s.height = 16;
    s.clipping = outside;
    EXPECT_THROW(render(pv, opaqueGrey(), Camera{}, s), InputError);
}

TEST(ClippingText, EmptyWithoutClippingAndDistinctOtherwise) {
    EXPECT_EQ("", clippingText(Clipping{}));
    Clipping a, b;
    a.planes.push_back(makePlane({0, 0, 1}, 1, "a"));
    b = a;
    b.cap = true;
    EXPECT_NE(clippingText(a), clippingText(b));
    EXPECT_NE("", clippingText(a));
}

}  // namespace
}  // namespace tfs
