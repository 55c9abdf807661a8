// Empty-space skipping on the direct path: the same image as visiting every sample, bit for bit,
// whatever the TF, camera or thread count; and the sample CT renders as it did before skipping.
#include <gtest/gtest.h>

#include <filesystem>

#include "phantoms.h"
#include "render_helpers.h"
#include "test_paths.h"
#include "tfs/io/volume_io.h"
#include "tfs/render/ray_cache.h"
#include "tfs/render/renderer.h"
#include "tfs/render/visibility.h"
#include "tfs/tf/lut.h"
#include "tfs/tf/tf_io.h"

namespace tfs {
namespace {

Image renderWith(const PreparedVolume& vol, const TransferFunction& tf, const Camera& camera,
                 RenderSettings s, bool skip) {
    s.skipEmptySpace = skip;
    return render(vol, tf, camera, s);
}

void expectSameWithAndWithoutSkipping(const PreparedVolume& vol, const TransferFunction& tf,
                                      const Camera& camera, const RenderSettings& s) {
    const Image fast = renderWith(vol, tf, camera, s, true);
    const Image reference = renderWith(vol, tf, camera, s, false);
    ASSERT_EQ(fast.rgb.size(), reference.rgb.size());
    EXPECT_EQ(fast.rgb, reference.rgb);
    // Not a blank image: the comparison saw the feature.
    EXPECT_GT(test::measure(reference).area, 50.0);
}

Camera view(double azimuth, double elevation, Projection projection = Projection::Orthographic) {
    Camera c;
    c.azimuth = azimuth;
    c.elevation = elevation;
    c.projection = projection;
    return c;
}

TEST(EmptySpace, NarrowBandSameImageFromEveryView) {
    // Only the shell's values are opaque: the core and the air are skipped.
    const PreparedVolume vol(test::nestedShellCore(50));
    const auto tf = test::bandTf(400, 600, 50, 0.4, {0.9f, 0.6f, 0.5f});
    RenderSettings s;
    s.width = s.height = 72;
    // Axis-aligned views have step components of 0; oblique ones cross block faces everywhere.
    for (const Camera& c : {view(0, 0), view(90, 0), view(0, 90), view(33, 21), view(-140, -65),
                            view(20, 10, Projection::Perspective)})
        expectSameWithAndWithoutSkipping(vol, tf, c, s);
}

TEST(EmptySpace, SameImageUnshadedWithLowEarlyTerminationAndOneThread) {
    const PreparedVolume vol(test::headLike(56));
    const auto tf = test::stepTf(1100, 1400, 0.9, {1, 1, 0.9f});
    RenderSettings s;
    s.width = 80;
    s.height = 60;
    s.shading.enabled = false;
    s.earlyTermination = 0.5f;
    s.threads = 1;
    s.samplesPerVoxel = 1.3;
    expectSameWithAndWithoutSkipping(vol, tf, view(25, 40), s);
}

TEST(EmptySpace, SameImageForATwoDimensionalTf) {
    const PreparedVolume vol(test::nestedShellCore(48));
    const TransferFunction2D tf = test::triangleTf(1500, 900, 400, 200, 0.8, {1.0f, 0.9f, 0.8f});
    RenderSettings s;
    s.width = s.height = 64;
    expectSameWithAndWithoutSkipping(vol, tf, view(50, -30), s);
}

TEST(EmptySpace, SameVisibleWeights) {
    const PreparedVolume vol(test::nestedShellCore(48));
    RenderSettings s;
    s.width = s.height = 64;
    const LutDomain dom = vol.lutDomain(s, false);
    const Lut skin = buildLut(test::bandTf(300, 700, 100, 0.3, {0.9f, 0.6f, 0.5f}), dom);
    const Lut bone = buildLut(test::stepTf(1100, 1400, 1.0, {1, 1, 0.9f}), dom);
    Lut both = skin;
    for (std::size_t i = 0; i < both.rgba.size(); ++i)
        both.rgba[i][3] = std::max(skin.rgba[i][3], bone.rgba[i][3]);
    const VisibilityAttribution attribution = makeAttribution({skin, bone});
    VisibleWeights fast, reference;
    const Image a = render(vol, both, view(30, 20), s, attribution, fast);
    s.skipEmptySpace = false;
    const Image b = render(vol, both, view(30, 20), s, attribution, reference);
    EXPECT_EQ(a.rgb, b.rgb);
    EXPECT_EQ(fast.values, reference.values);
    EXPECT_GT(reference.sum(0), 0.0);
    EXPECT_GT(reference.sum(1), 0.0);
}

TEST(EmptySpace, RayCacheBuildSkipsUnsupportedBlocksAndKeepsTheSameSamples) {
    const PreparedVolume vol(test::nestedShellCore(48));
    RenderSettings s;
    s.width = s.height = 64;
    const LutDomain dom = vol.lutDomain(s, false);
    const Lut bone = buildLut(test::stepTf(1100, 1400, 1.0, {1, 1, 0.9f}), dom);
    const Lut band = buildLut(test::bandTf(400, 600, 50, 0.4, {0.9f, 0.6f, 0.5f}), dom);
    const auto support = opacitySupport({bone, band});
    const RayCache fast(vol, view(40, 15), s, dom, &support);
    s.skipEmptySpace = false;
    const RayCache reference(vol, view(40, 15), s, dom, &support);
    EXPECT_EQ(fast.sampleCount(), reference.sampleCount());
    EXPECT_GT(reference.sampleCount(), 1000u);
    for (const Lut* lut : {&bone, &band})
        EXPECT_EQ(fast.render(*lut).rgb, reference.render(*lut).rgb);
}

// The sample CT with the bone TF as the render benchmark draws it, against the image the direct
// path made before empty-space skipping (tests/baselines/ct-head-bone-direct.png, written by
// that build's tfs-bench-render --size 128 --frames 1): within the baseline tolerance.
TEST(EmptySpace, SampleCtLooksAsBeforeSkipping) {
    const auto ct = test::sourceDir() / "samples/data/ct-head.nhdr";
    ASSERT_TRUE(std::filesystem::exists(ct)) << ct << " missing (./tfs.sh samples makes it)";
    const PreparedVolume vol(loadVolume(ct));
    const TransferFunction bone =
        loadTransferFunction(test::sourceDir() / "samples/tf/ct-bone.json");
    RenderSettings s;
    s.width = s.height = 128;
    s.opacityUnitDistance = 0.95703125;
    const Camera c = view(0, -90);
    const Image fast = render(vol, bone, c, s);
    const Image before = readPng(test::sourceDir() / "tests/baselines/ct-head-bone-direct.png");
    writePng(test::scratchDir() / "ct-head-bone-direct.png", fast);
    const auto d = compareImages(before, fast);
    EXPECT_LT(d.meanAbs, 0.5);
    EXPECT_LE(d.maxAbs, 12);
    s.skipEmptySpace = false;
    EXPECT_EQ(render(vol, bone, c, s).rgb, fast.rgb);
}

}  // namespace
}  // namespace tfs
