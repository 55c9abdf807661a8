// Visibility shares (what each source TF's samples put on screen) against analytic compositing
// on slabs seen face-on, and the cached path against the direct one.
#include "tfs/render/visibility.h"

#include <gtest/gtest.h>

#include <cmath>

#include "phantoms.h"
#include "tfs/core/error.h"
#include "tfs/render/ray_cache.h"
#include "tfs/tf/lut.h"

namespace tfs {
namespace {

constexpr int kN = 32;

// Opacity `alpha` (per mm) on [lo, hi), 0 elsewhere: a step TF, so a sample is one material's
// or the other's and the compositing has a closed form.
TransferFunction1D slabTf(double lo, double hi, double alpha) {
    TransferFunction1D tf;
    tf.color = {{lo, {1, 1, 1}}, {hi, {1, 1, 1}}};
    tf.opacity = {{lo, 0.0}, {lo, alpha}, {hi, alpha}, {hi, 0.0}};
    return tf;
}

// A front-to-back ray through n samples of per-step opacity a: what they put on screen.
double layer(double alphaPerMm, int samples, double step = 0.5) {
    const double a = 1.0 - std::pow(1.0 - alphaPerMm, step);
    return 1.0 - std::pow(1.0 - a, samples);
}

struct Slabs : ::testing::Test {
    PreparedVolume volume{test::slabs(kN)};
    RenderSettings settings = [] {
        RenderSettings s;
        s.width = s.height = 64;
        return s;
    }();
    LutDomain domain = volume.lutDomain(settings, false);

    // Front slab values 250..1000 (its ramps included), back 1000..2000.
    std::vector<double> shares(double front, double back, bool cached) {
        const Lut f = buildLut(slabTf(250, 1000, front), domain);
        const Lut b = buildLut(slabTf(1000, 2000, back), domain);
        const VisibilityAttribution attribution = makeAttribution({f, b});
        Lut both = f;
        for (std::size_t i = 0; i < both.rgba.size(); ++i)
            if (b.rgba[i][3] > 0) both.rgba[i] = b.rgba[i];
        VisibleWeights visible;
        if (cached) {
            const RayCache cache(volume, Camera{}, settings, domain);
            (void)cache.render(both, 0, attribution, visible);
        } else {
            (void)render(volume, both, Camera{}, settings, attribution, visible);
        }
        EXPECT_EQ(visible.sources, 2);
        return visible.shares();
    }
};

TEST_F(Slabs, AnOpaqueFrontLayerTakesEverything) {
    for (bool cached : {false, true}) {
        const auto s = shares(1.0, 1.0, cached);
        EXPECT_NEAR(1.0, s[0], 1e-6) << cached;
        EXPECT_NEAR(0.0, s[1], 1e-6) << cached;
    }
}

TEST_F(Slabs, ATranslucentFrontLayerSplitsAsCompositingSays) {
    // The front material spans z in (15.5, 23.5] (values 250..1000 between the slabs' voxel
    // layers): 8 mm, 16 samples at 2 per voxel; behind it the opaque back slab takes what is
    // left. Share of the front = its accumulated opacity.
    const double expected = layer(0.05, 16);
    for (bool cached : {false, true}) {
        const auto s = shares(0.05, 1.0, cached);
        EXPECT_NEAR(expected, s[0], 0.02) << cached;
        EXPECT_NEAR(1.0 - expected, s[1], 0.02) << cached;
    }
    // Both translucent: the back layer's part is attenuated by the front's transmittance.
    const double front = layer(0.05, 16), back = (1.0 - front) * layer(0.1, 16);
    const auto s = shares(0.05, 0.1, false);
    EXPECT_NEAR(front / (front + back), s[0], 0.02);
}

TEST_F(Slabs, CachedAndDirectPathsAgree) {
    const auto direct = shares(0.08, 0.3, false), cached = shares(0.08, 0.3, true);
    EXPECT_NEAR(direct[0], cached[0], 0.01);
    EXPECT_NEAR(direct[1], cached[1], 0.01);
}

TEST(Attribution, ACellSeveralSourcesClassifyIsSplitByTheirOpacity) {
    LutDomain d;
    d.valueBins = 4;
    Lut a, b;
    a.domain = b.domain = d;
    a.rgba = {{1, 1, 1, 0.2f}, {1, 1, 1, 0.0f}, {1, 1, 1, 0.5f}, {1, 1, 1, 0.0f}};
    b.rgba = {{1, 1, 1, 0.6f}, {1, 1, 1, 0.3f}, {1, 1, 1, 0.0f}, {1, 1, 1, 0.0f}};
    const VisibilityAttribution at = makeAttribution({a, b});
    ASSERT_EQ(at.sources, 2);
    const std::vector<float> expected{0.25f, 0.75f, 0.0f, 1.0f, 1.0f, 0.0f, 0.0f, 0.0f};
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(expected[i], at.shares[i], 1e-6);
    Lut other = a;
    other.rgba.pop_back();
    EXPECT_THROW((void)makeAttribution({a, other}), Error);
}

TEST(VisibleWeightsTest, SumsAndSharesOverAMask) {
    VisibleWeights w;
    w.width = 2;
    w.height = 1;
    w.sources = 2;
    w.values = {0.3f, 0.1f, 0.0f, /* pixel 2: */ 0.0f, 0.2f, 0.2f};
    EXPECT_NEAR(0.3, w.sum(0), 1e-6);
    EXPECT_NEAR(0.3, w.sum(1), 1e-6);
    const auto all = w.shares();
    EXPECT_NEAR(0.375, all[0], 1e-6);  // 0.3 of 0.8 composited
    Mask second(2, 1);
    second.values[1] = 255;
    const auto s = w.shares(&second);
    EXPECT_NEAR(0.0, s[0], 1e-6);
    EXPECT_NEAR(0.5, s[1], 1e-6);  // the unattributed 0.2 counts in the total
    EXPECT_THROW((void)w.sum(3), Error);
}

}  // namespace
}  // namespace tfs
