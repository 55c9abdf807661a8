// The cached fast path must reproduce the direct path within a stated tolerance.
#include "tfs/render/ray_cache.h"

#include <gtest/gtest.h>

#include "phantoms.h"
#include "render_helpers.h"
#include "tfs/core/error.h"
#include "tfs/render/visibility.h"
#include "tfs/tf/lut.h"

namespace tfs {
namespace {

// Stated tolerance between the paths: mean absolute difference under 0.5 of 255 and no pixel
// off by more than 12 (nearest vs interpolated value bins; 16-bit shading terms).
constexpr double kMeanTol = 0.5;
constexpr int kMaxTol = 12;

TransferFunction2D boneWidgetTf() {
    TransferFunction2D tf = test::triangleTf(1500, 1200, 400, 300, 0.8, {1.0f, 0.9f, 0.8f});
    tf.widgets.push_back(test::triangleTf(500, 500, 400, 150, 0.15, {0.9f, 0.5f, 0.4f}).widgets[0]);
    return tf;
}

class RayCacheTest : public ::testing::Test {
  protected:
    PreparedVolume vol{test::nestedShellCore(48)};
    RenderSettings settings = [] {
        RenderSettings s;
        s.width = s.height = 96;
        return s;
    }();
};

TEST_F(RayCacheTest, MatchesDirectPathFor1DTransferFunctions) {
    Camera c;
    c.azimuth = 30;
    c.elevation = 20;
    const RayCache cache(vol, c, settings, vol.lutDomain(settings, false));
    for (const auto& tf : {test::bandTf(300, 700, 100, 0.2, {0.9f, 0.6f, 0.5f}),
                           test::stepTf(1000, 1400, 1.0, {1, 1, 1}),
                           test::bandTf(100, 1600, 300, 0.05, {0.3f, 0.7f, 1.0f})}) {
        const auto d = compareImages(render(vol, tf, c, settings), cache.render(tf));
        EXPECT_LT(d.meanAbs, kMeanTol);
        EXPECT_LE(d.maxAbs, kMaxTol);
    }
}

TEST_F(RayCacheTest, MatchesDirectPathFor2DTransferFunctions) {
    const TransferFunction tf = boneWidgetTf();
    const RayCache cache(vol, Camera{}, settings, vol.lutDomain(settings, true));
    const auto d = compareImages(render(vol, tf, Camera{}, settings), cache.render(tf));
    EXPECT_LT(d.meanAbs, kMeanTol);
    EXPECT_LE(d.maxAbs, kMaxTol);
}

TEST_F(RayCacheTest, DroppingInvisibleSamplesKeepsTheImage) {
    const LutDomain domain = vol.lutDomain(settings, false);
    const auto skin = test::bandTf(300, 700, 100, 0.3, {0.9f, 0.6f, 0.5f});
    const auto bone = test::stepTf(1000, 1400, 1.0, {1, 1, 1});
    const auto support = opacitySupport({buildLut(skin, domain), buildLut(bone, domain)});
    const RayCache full(vol, Camera{}, settings, domain);
    const RayCache pruned(vol, Camera{}, settings, domain, &support);
    EXPECT_LT(pruned.sampleCount(), full.sampleCount() / 2);
    // Same samples composited, only grouped differently in blocks: equal up to float rounding.
    EXPECT_LE(compareImages(full.render(skin), pruned.render(skin)).maxAbs, 1);
    EXPECT_LE(compareImages(full.render(bone), pruned.render(bone)).maxAbs, 1);
}

TEST_F(RayCacheTest, SingleThreadedRenderEqualsParallelRender) {
    const RayCache cache(vol, Camera{}, settings, vol.lutDomain(settings, false));
    const auto tf = test::bandTf(300, 700, 100, 0.2, {0.9f, 0.6f, 0.5f});
    EXPECT_EQ(cache.render(tf, 1).rgb, cache.render(tf, 2).rgb);
}

// The batch renders every LUT as a render of it alone would, to the bit: the search scores
// populations through it, so a fixed seed's result must not depend on how candidates are
// grouped. Every kernel width this CPU has (1, 4, 8, 16 lanes), batches that fill a pass, leave
// lanes empty or split into passes; the TFs include an opaque one (its rays terminate while the
// others' go on) and a transparent one; 128 x 128 measures visibility on every second ray.
std::vector<Lut> batchLuts(const LutDomain& domain) {
    std::vector<Lut> luts;
    for (int i = 0; i < 11; ++i) {
        const double lo = 100 + 150 * i;
        luts.push_back(buildLut(i == 3   ? test::stepTf(1000, 1400, 1.0, {1, 1, 1})
                                : i == 7 ? test::bandTf(5000, 6000, 100, 0.5, {1, 0, 0})
                                         : test::bandTf(lo, lo + 500, 100, 0.05 + 0.04 * i,
                                                        {0.9f, 0.6f - 0.05f * i, 0.5f}),
                                domain));
    }
    return luts;
}

void expectBatchesEqualSingles(const RayCache& cache, const std::vector<Lut>& luts,
                               const VisibilityAttribution& attribution) {
    for (const int lanes : {1, 4, 8, 16}) {
        for (const std::size_t n : {1u, 3u, 4u, 6u, 11u}) {
            std::vector<const Lut*> batch;
            for (std::size_t i = 0; i < n; ++i) batch.push_back(&luts[i]);
            const VisibilityAttribution none;
            const auto plain = cache.renderBatch(batch, 1, none, nullptr, lanes);
            std::vector<VisibleWeights> visible;
            const auto seen = cache.renderBatch(batch, 2, attribution, &visible, lanes);
            ASSERT_EQ(plain.size(), n);
            ASSERT_EQ(visible.size(), n);
            for (std::size_t i = 0; i < n; ++i) {
                SCOPED_TRACE(std::to_string(lanes) + " lanes, batch of " + std::to_string(n) +
                             ", LUT " + std::to_string(i));
                EXPECT_EQ(plain[i].rgb, cache.render(luts[i], 1).rgb);
                VisibleWeights alone;
                EXPECT_EQ(seen[i].rgb, cache.render(luts[i], 1, attribution, alone).rgb);
                EXPECT_EQ(visible[i].values, alone.values);
                EXPECT_EQ(visible[i].step, alone.step);
            }
        }
    }
}

TEST_F(RayCacheTest, BatchRendersEachLutAsItsOwnRenderDoes) {
    Camera c;
    c.azimuth = 30;
    c.elevation = 20;
    RenderSettings s = settings;
    s.width = s.height = 128;
    const LutDomain domain = vol.lutDomain(s, false);
    const RayCache cache(vol, c, s, domain);
    const std::vector<Lut> luts = batchLuts(domain);
    const VisibilityAttribution attribution = makeAttribution({luts[0], luts[3]});
    expectBatchesEqualSingles(cache, luts, attribution);
    std::vector<VisibleWeights> visible;
    (void)cache.renderBatch(std::vector<const Lut*>{&luts[0]}, 1, attribution, &visible);
    EXPECT_EQ(visible.front().step, 2);
    // The transparent TF's image is the background alone; the opaque one's is not.
    EXPECT_EQ(cache.render(luts[7], 1).rgb, Image(s.width, s.height).rgb);
    EXPECT_NE(cache.render(luts[3], 1).rgb, cache.render(luts[7], 1).rgb);
}

// A stop at 0 ends a ray after its first visible block; in a batch, lanes that see nothing of
// a block another lane sees must not end there.
TEST_F(RayCacheTest, BatchKeepsAStopAtZero) {
    RenderSettings s = settings;
    s.earlyTermination = 0.0f;
    const LutDomain domain = vol.lutDomain(s, false);
    const RayCache cache(vol, Camera{}, s, domain);
    const std::vector<Lut> luts = batchLuts(domain);
    expectBatchesEqualSingles(cache, luts, makeAttribution({luts[0], luts[3]}));
}

// 2D TFs too, on a grid small enough for the wide kernels (a 2D TF's default grid of 65,536
// cells is composited a LUT a pass: its interleaved table would not stay in the cache).
TEST_F(RayCacheTest, BatchRendersTwoDTransferFunctionsAsTheirOwnRendersDo) {
    RenderSettings s = settings;
    s.valueBins = 256;
    s.gradientBins = 4;
    const LutDomain domain = vol.lutDomain(s, true);
    ASSERT_EQ(domain.gradientBins, 4);
    const RayCache cache(vol, Camera{}, s, domain);
    std::vector<Lut> luts;
    for (int i = 0; i < 11; ++i) {
        TransferFunction2D tf = boneWidgetTf();
        tf.widgets[0].maxOpacity = 0.1 + 0.08 * i;
        tf.widgets[1].value = 300 + 40 * i;
        luts.push_back(buildLut(TransferFunction(tf), domain));
    }
    expectBatchesEqualSingles(cache, luts, makeAttribution({luts[0], luts[5]}));
}

TEST_F(RayCacheTest, RejectsANegativeSourceCount) {
    const RayCache cache(vol, Camera{}, settings, vol.lutDomain(settings, false));
    const Lut lut = buildLut(test::stepTf(1000, 1400, 1.0, {1, 1, 1}), cache.domain());
    VisibilityAttribution broken;
    broken.sources = -1;
    VisibleWeights visible;
    EXPECT_THROW((void)cache.render(lut, 1, broken, visible), Error);
}

TEST_F(RayCacheTest, RejectsALutOnAnotherDomain) {
    const RayCache cache(vol, Camera{}, settings, vol.lutDomain(settings, false));
    LutDomain other = vol.lutDomain(settings, false);
    other.valueBins = 1024;
    const Lut lut = buildLut(test::stepTf(0, 1, 1, {1, 1, 1}), other);
    EXPECT_THROW((void)cache.render(lut), Error);
}

}  // namespace
}  // namespace tfs
