#include "tfs/tf/lut.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tfs/core/error.h"

namespace tfs {
namespace {

// The LUT stores floats; direct evaluation is double rounded to float, so both should agree to
// float rounding of values in [0, 1].
constexpr float kTol = 1e-6f;

TransferFunction1D random1D(std::mt19937& rng, double lo, double hi, int n) {
    std::uniform_real_distribution<double> x(lo, hi);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<double> xs(n);
    for (double& v : xs) v = x(rng);
    xs.push_back(xs[2]);  // a repeated x: a step
    std::sort(xs.begin(), xs.end());
    TransferFunction1D tf;
    for (double v : xs) {
        tf.color.push_back({v, {u(rng), u(rng), u(rng)}});
        tf.opacity.push_back({v, u(rng)});
    }
    return tf;
}

void expectMatches(const Lut& lut, const TransferFunction1D& tf, int row) {
    const LutDomain& d = lut.domain;
    for (int v = 0; v < d.valueBins; ++v) {
        const double x = d.binValue(v);
        const Rgb c = tf.colorAt(x);
        const auto& e = lut.at(v, row);
        for (int k = 0; k < 3; ++k) ASSERT_NEAR(e[k], c[k], kTol) << "bin " << v;
        ASSERT_NEAR(e[3], tf.opacityAt(x), kTol) << "bin " << v;
    }
}

TEST(Lut, LinearRampHitsKnownValues) {
    TransferFunction1D tf;
    tf.color = {{0.0, {0, 0, 0}}, {1.0, {1, 1, 1}}};
    tf.opacity = {{0.0, 0.0}, {1.0, 1.0}};
    const Lut lut = buildLut(tf, LutDomain{.valueMin = 0, .valueMax = 1, .valueBins = 5});
    ASSERT_EQ(lut.rgba.size(), 5u);
    for (int v = 0; v < 5; ++v) {
        EXPECT_NEAR(lut.at(v, 0)[3], 0.25 * v, kTol);
        EXPECT_NEAR(lut.at(v, 0)[1], 0.25 * v, kTol);
    }
}

TEST(Lut, OneDMatchesDirectEvaluation) {
    std::mt19937 rng(1234);
    // Points both inside and beyond the domain, so clamping at each end is exercised.
    const TransferFunction1D tf = random1D(rng, -150.0, 350.0, 20);
    const LutDomain d{.valueMin = -100.0f, .valueMax = 300.0f, .valueBins = 4096};
    expectMatches(buildLut(tf, d), tf, 0);
}

TEST(Lut, OneDPointsOnBinCentresAndASinglePoint) {
    TransferFunction1D tf;
    const LutDomain d{.valueMin = 0.0f, .valueMax = 10.0f, .valueBins = 11};
    tf.color = {{d.binValue(3), {1, 0, 0}}, {d.binValue(3), {0, 1, 0}}, {d.binValue(7), {0, 0, 1}}};
    tf.opacity = {{d.binValue(5), 0.5}};
    const Lut lut = buildLut(tf, d);
    expectMatches(lut, tf, 0);
    EXPECT_NEAR(lut.at(3, 0)[1], 1.0f, kTol);  // the later of two points at one x wins
    EXPECT_NEAR(lut.at(0, 0)[3], 0.5f, kTol);
}

TEST(Lut, OneDRepeatsEveryGradientRow) {
    std::mt19937 rng(99);
    const TransferFunction1D tf = random1D(rng, 0.0, 1.0, 8);
    const LutDomain d{.valueBins = 256, .gradientMax = 2.0f, .gradientBins = 8};
    const Lut lut = buildLut(tf, d);
    ASSERT_EQ(lut.rgba.size(), 256u * 8u);
    for (int g = 0; g < 8; ++g) expectMatches(lut, tf, g);
}

TEST(Lut, TwoDMatchesDirectEvaluation) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    TransferFunction2D tf;
    for (int i = 0; i < 6; ++i) {
        TriangleWidget w;
        w.value = -20.0 + 140.0 * u(rng);  // some stick out of the domain [0, 100]
        w.width = 5.0 + 40.0 * u(rng);
        w.height = 0.5 + 3.0 * u(rng);  // some reach beyond gradientMax
        w.baseWidth = w.width * u(rng) * (i % 2);
        w.rgb = {float(u(rng)), float(u(rng)), float(u(rng))};
        w.maxOpacity = u(rng);
        tf.widgets.push_back(w);
    }
    const LutDomain d{
        .valueMin = 0, .valueMax = 100, .valueBins = 1024, .gradientMax = 3, .gradientBins = 64};
    const Lut lut = buildLut(tf, d);
    ASSERT_EQ(lut.rgba.size(), 1024u * 64u);
    int nonZero = 0;
    for (int g = 0; g < d.gradientBins; ++g)
        for (int v = 0; v < d.valueBins; ++v) {
            const auto want = tf.rgbaAt(d.binValue(v), d.binGradient(g));
            const auto& got = lut.at(v, g);
            for (int k = 0; k < 4; ++k) ASSERT_NEAR(got[k], want[k], kTol) << v << "," << g;
            nonZero += want[3] > 0.0f;
        }
    EXPECT_GT(nonZero, 1000);  // the comparison covered widget interiors, not just empty space
}

TEST(Lut, ReusedStorageGivesTheSameTable) {
    std::mt19937 rng(5);
    const TransferFunction1D tf1 = random1D(rng, 0.0, 1.0, 10);
    TransferFunction2D tf2;
    tf2.widgets = {{.value = 0.5, .width = 0.3, .height = 0.8, .rgb = {1, 0, 0}}};
    const LutDomain big{.valueBins = 512, .gradientMax = 1, .gradientBins = 16};
    const LutDomain small{.valueBins = 128, .gradientMax = 1, .gradientBins = 4};
    Lut lut;
    buildLut(tf2, big, lut);  // stale, larger content to overwrite
    buildLut(tf1, small, lut);
    const Lut fresh = buildLut(tf1, small);
    ASSERT_EQ(lut.rgba.size(), fresh.rgba.size());
    EXPECT_EQ(lut.rgba, fresh.rgba);
    EXPECT_EQ(lut.domain.valueBins, 128);
    buildLut(tf2, big, lut);
    EXPECT_EQ(lut.rgba, buildLut(tf2, big).rgba);
}

TEST(Lut, OneBinSamplesValueMin) {
    TransferFunction1D tf;
    tf.color = {{0.0, {0, 0, 0}}, {1.0, {1, 1, 1}}};
    tf.opacity = {{0.0, 0.0}, {1.0, 1.0}};
    const Lut lut = buildLut(tf, LutDomain{.valueMin = 0.25f, .valueMax = 1, .valueBins = 1});
    ASSERT_EQ(lut.rgba.size(), 1u);
    EXPECT_NEAR(lut.rgba[0][3], 0.25f, kTol);
}

TEST(Lut, RejectsABadDomain) {
    TransferFunction1D tf;
    tf.color = {{0.0, {0, 0, 0}}};
    tf.opacity = {{0.0, 1.0}};
    const LutDomain bad[] = {
        {.valueBins = 0},
        {.gradientBins = 0},
        {.valueMin = 2.0f, .valueMax = 1.0f},
        {.valueMax = std::numeric_limits<float>::quiet_NaN()},
        {.gradientMax = 0.0f, .gradientBins = 4},
        {.valueBins = 1 << 20, .gradientBins = 1 << 10},
    };
    for (const LutDomain& d : bad) EXPECT_THROW((void)buildLut(tf, d), InputError);
}

}  // namespace
}  // namespace tfs
