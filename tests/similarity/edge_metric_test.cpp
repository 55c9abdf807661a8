// The edge metric on images with known answers: identity, blank and noise, shifts within the
// tolerance, contrast scaling, chance correction and the appearance fallback.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "tfs/similarity/metric.h"

namespace tfs {
namespace {

constexpr int kSize = 256;

// A shaded disc and a bar on black: contours of two shapes, grey level `level` at most.
Image shapes(double level, int dx = 0, int dy = 0) {
    Image image(kSize, kSize);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const double u = x - dx - 100.0, v = y - dy - 120.0;
            double g = 0;
            if (u * u + v * v < 60.0 * 60.0)
                g = level * (0.6 + 0.4 * (1.0 - (u * u + v * v) / 3600.0));
            if (x - dx > 180 && x - dx < 220 && y - dy > 40 && y - dy < 220) g = level * 0.8;
            std::uint8_t* p = image.pixel(x, y);
            p[0] = p[1] = p[2] = static_cast<std::uint8_t>(std::lround(g));
        }
    return image;
}

Image noise(std::uint64_t seed) {
    Image image(kSize, kSize);
    std::mt19937_64 rng(seed);
    for (auto& v : image.rgb) v = static_cast<std::uint8_t>(rng() & 0xff);
    return image;
}

double edge(const Image& source, const Image& target, const Mask* mask = nullptr) {
    return makeMetric("edge")->similarity(source, mask, target);
}

TEST(EdgeMetric, TheSourceItselfScoresOne) {
    const Image s = shapes(220);
    EXPECT_DOUBLE_EQ(edge(s, s), 1.0);
}

TEST(EdgeMetric, BlankAndNoiseScoreNearZero) {
    const Image s = shapes(220);
    EXPECT_EQ(edge(s, Image(kSize, kSize)), 0.0);
    for (std::uint64_t seed : {1u, 2u, 3u}) EXPECT_LT(edge(s, noise(seed)), 0.05) << seed;
}

TEST(EdgeMetric, OnePixelShiftsStillMatch) {
    const Image s = shapes(220);
    for (auto [dx, dy] : {std::pair{1, 0}, {0, 1}, {1, 1}, {-1, 0}})
        EXPECT_GT(edge(s, shapes(220, dx, dy)), 0.95) << dx << "," << dy;
    // Far beyond the tolerance the contours no longer match.
    EXPECT_LT(edge(s, shapes(220, 8, 0)), 0.5);
}

TEST(EdgeMetric, CreditFollowsContrast) {
    // The same contours at a fraction k of the contrast earn about k (a little less: the chance
    // level c falls with the contrast too, and kappa gives k (1 - c) / (1 - k c)): an edge seen
    // through a translucent layer counts in proportion to how much of it shows.
    const Image s = shapes(220);
    const double half = edge(s, shapes(110)), quarter = edge(s, shapes(55));
    EXPECT_NEAR(0.45, half, 0.06);
    EXPECT_NEAR(0.22, quarter, 0.06);
    EXPECT_GT(half, quarter);
    EXPECT_GT(edge(s, shapes(165)), half);
}

TEST(EdgeMetric, ChanceCorrectionDiscountsADenseTarget) {
    // The shapes drawn over noise: every source edge still has a strong gradient nearby, but so
    // does every displaced one, and the contours themselves are drowned.
    const Image s = shapes(220);
    Image busy = shapes(220);
    const Image n = noise(7);
    for (std::size_t i = 0; i < busy.rgb.size(); ++i)
        busy.rgb[i] = static_cast<std::uint8_t>(std::min(255, busy.rgb[i] / 2 + n.rgb[i] / 2));
    EXPECT_LT(edge(s, busy), 0.5);
}

TEST(EdgeMetric, MaskRestrictsTheSourceEdges) {
    // Only the bar is selected: a target with the bar alone matches fully, the disc alone not.
    const Image s = shapes(220);
    Mask bar(kSize, kSize);
    for (int y = 30; y < 230; ++y)
        for (int x = 170; x < 230; ++x) bar.values[std::size_t(y) * kSize + x] = 255;
    Image barOnly = shapes(220), discOnly = shapes(220);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            Image& img = x > 165 ? discOnly : barOnly;
            std::fill_n(img.pixel(x, y), 3, std::uint8_t{0});
        }
    EXPECT_GT(edge(s, barOnly, &bar), 0.95);
    EXPECT_LT(edge(s, discOnly, &bar), 0.05);
}

TEST(EdgeMetric, FeatureWithoutContoursIsJudgedByAppearance) {
    // A Gaussian glow has no Canny edges: the appearance term decides, so the glow itself
    // scores 1, a blank image 0 and the glow at half brightness about half.
    auto glow = [](double level) {
        Image image(kSize, kSize);
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const double r2 = (x - 128.0) * (x - 128.0) + (y - 128.0) * (y - 128.0);
                const auto g =
                    static_cast<std::uint8_t>(std::lround(level * std::exp(-r2 / 5000.0)));
                std::fill_n(image.pixel(x, y), 3, g);
            }
        return image;
    };
    const auto metric = makeMetric("edge");
    const auto source = metric->prepareSource(glow(200), nullptr);
    ASSERT_TRUE(source->scorable());
    EXPECT_LT(source->edgePixels(), 16u);
    EXPECT_NEAR(1.0, metric->score(*source, *metric->prepareTarget(glow(200))), 1e-9);
    EXPECT_EQ(0.0, metric->score(*source, *metric->prepareTarget(Image(kSize, kSize))));
    EXPECT_NEAR(0.5, metric->score(*source, *metric->prepareTarget(glow(100))), 0.05);
}

TEST(EdgeMetric, ABlankSourceIsRefusedWithAReason) {
    const auto metric = makeMetric("edge");
    const auto source = metric->prepareSource(Image(kSize, kSize), nullptr);
    EXPECT_FALSE(source->scorable());
    EXPECT_NE(source->problem().find("blank"), std::string::npos);
    EXPECT_THROW((void)metric->score(*source, *metric->prepareTarget(shapes(200))), InputError);
}

}  // namespace
}  // namespace tfs
