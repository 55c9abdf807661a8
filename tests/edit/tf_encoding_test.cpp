#include "tfs/edit/tf_encoding.h"

#include <gtest/gtest.h>

#include "tfs/core/error.h"

namespace tfs {
namespace {

TransferFunction1D ramp(double lo, double hi, double alpha, Rgb rgb) {
    TransferFunction1D tf;
    tf.color = {{lo, rgb}, {hi, rgb}};
    tf.opacity = {{lo, 0.0}, {hi, alpha}};
    return tf;
}

const TransferFunction1D kSkin = ramp(-600, -300, 0.6, {1.0f, 0.7f, 0.6f});
const TransferFunction1D kBone = ramp(150, 700, 0.9, {1.0f, 1.0f, 0.9f});

TEST(TfEncoding1D, PositionsContainEverySourceControlPoint) {
    const auto xs = genomePositions({kSkin, kBone});
    for (double x : {-600.0, -300.0, 150.0, 700.0})
        EXPECT_TRUE(std::find(xs.begin(), xs.end(), x) != xs.end()) << x;
    EXPECT_TRUE(std::is_sorted(xs.begin(), xs.end()));
}

TEST(TfEncoding1D, BoundsAreTheLargestSourceOpacity) {
    const auto enc = makeEncoding({kSkin, kBone});
    const auto& b = enc->bounds();
    ASSERT_EQ(b.lower.size(), enc->size());
    for (std::size_t i = 0; i < b.upper.size(); ++i) {
        EXPECT_EQ(b.lower[i], 0.0);
        EXPECT_LE(b.upper[i], 0.9 + 1e-9);  // the smoothed bone ramp never exceeds its maximum
        EXPECT_GT(b.upper[i], 0.0);         // positions where every source is 0 carry no gene
    }
}

TEST(TfEncoding1D, AdoptedLinearCombinationDecodesExactly) {
    // Weights whose sum stays below opacity 1 (the clamp at 1 is applied at the positions only).
    auto enc = makeEncoding({kSkin, kBone});
    const std::vector<double> w{0.1, 1.0};
    enc->adoptLinear(w);
    const auto decoded = std::get<TransferFunction1D>(enc->decode(enc->linearGenome(w)));
    const auto linear = std::get<TransferFunction1D>(enc->linearTf(w));
    for (double x = -700; x <= 800; x += 7.5) {
        EXPECT_NEAR(decoded.opacityAt(x), linear.opacityAt(x), 1e-12) << x;
        EXPECT_NEAR(decoded.opacityAt(x), 0.1 * kSkin.opacityAt(x) + kBone.opacityAt(x), 1e-9) << x;
        const Rgb a = decoded.colorAt(x), b = linear.colorAt(x);
        for (int q = 0; q < 3; ++q) EXPECT_NEAR(a[q], b[q], 1e-6);
    }
}

TEST(TfEncoding1D, ColoursComeFromTheSourcesWeightedByOpacity) {
    TransferFunction1D skinBand = kSkin;
    skinBand.opacity.push_back({-100, 0.0});  // transparent again above -100
    const auto enc = makeEncoding({skinBand, kBone});
    const auto tf = std::get<TransferFunction1D>(enc->decode(enc->bounds().upper));
    EXPECT_NEAR(tf.colorAt(-400)[1], 0.7f, 1e-6);  // only skin is opaque there
    EXPECT_NEAR(tf.colorAt(600)[1], 1.0f, 1e-6);   // only bone
}

TEST(TfEncoding1D, EncodingASourceDecodesBackToIt) {
    const auto enc = makeEncoding({kSkin, kBone});
    const auto tf = std::get<TransferFunction1D>(enc->decode(enc->encode(kBone)));
    for (double x = -700; x <= 800; x += 10) EXPECT_NEAR(tf.opacityAt(x), kBone.opacityAt(x), 1e-9);
    EXPECT_THROW((void)enc->encode(TransferFunction2D{}), InputError);
}

TEST(TfEncoding2D, OneGenePerWidget) {
    TransferFunction2D a, b;
    TriangleWidget w;
    w.maxOpacity = 0.5;
    a.widgets = {w, w};
    w.value = 10;
    w.maxOpacity = 0.8;
    b.widgets = {w};
    const auto enc = makeEncoding({a, b});
    EXPECT_EQ(enc->size(), 3u);
    const auto g = enc->linearGenome(std::vector<double>{0.5, 1.0});
    EXPECT_DOUBLE_EQ(g[0], 0.25);
    EXPECT_DOUBLE_EQ(g[2], 0.8);
    EXPECT_DOUBLE_EQ(std::get<TransferFunction2D>(enc->decode(g)).widgets[2].maxOpacity, 0.8);
}

TEST(TfEncoding, MixedKindsAndTransparentSourcesAreRejected) {
    EXPECT_THROW(makeEncoding({kSkin, TransferFunction2D{}}), InputError);
    EXPECT_THROW(makeEncoding({}), InputError);
    EXPECT_THROW(makeEncoding({ramp(0, 1, 0.0, {1, 1, 1})}), InputError);
}

}  // namespace
}  // namespace tfs

namespace tfs {
namespace {

TEST(GenomeBands, SplitAtZerosAndValleysNotAtRamps) {
    using Bands = std::vector<std::pair<std::size_t, std::size_t>>;
    // Skin at 0.08, a dip to 0.004, bone ramping to 1: two bands (the dip is under a fifth of
    // the lower peak, 0.08), the ramp 0.2 -> 1 stays one band.
    const std::vector<double> skinBone{0.08, 0.08, 0.055, 0.015, 0.004, 0.04, 0.2, 0.6, 1.0};
    EXPECT_EQ(genomeBands(skinBone), (Bands{{0, 3}, {5, 9}}));
    const std::vector<double> zeros{0.0, 0.5, 0.5, 0.0, 0.0, 0.3, 0.0, 0.9};
    EXPECT_EQ(genomeBands(zeros), (Bands{{1, 3}, {5, 6}, {7, 8}}));
    const std::vector<double> one{0.0, 0.2, 0.6, 1.0, 0.6, 0.0};
    EXPECT_TRUE(genomeBands(one).empty());
    EXPECT_TRUE(genomeBands(std::vector<double>{}).empty());
}

}  // namespace
}  // namespace tfs
