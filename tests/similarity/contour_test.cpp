// The contour metrics on shapes drawn in code: identical, blank, shifted, masked, edge-free.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "tfs/similarity/grey.h"
#include "tfs/similarity/metric.h"
#include "tfs/similarity/source_report.h"

namespace tfs {
namespace {

void fillRect(Image& image, int x0, int y0, int w, int h, std::uint8_t v = 255) {
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = p[1] = p[2] = v;
        }
}

// Sub-pixel centre so the outline is ragged, not symmetric; integer offsets translate it exactly.
Image disc(int n, int dx, int dy) {
    Image image(n, n);
    const double cx = n / 2.0 + 0.3 + dx, cy = n / 2.0 - 0.2 + dy, r = 0.3 * n;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) fillRect(image, x, y, 1, 1);
    return image;
}

Image square(int n, int dx, int dy) {
    Image image(n, n);
    fillRect(image, n / 4 + dx, n / 4 + dy, n / 2, n / 2);
    return image;
}

// Seeded 2x2-block grey noise: many short, ragged Canny fragments, like a noisy CT rendering.
Image noise(int n) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> value(0, 255);
    Image image(n, n);
    for (int y = 0; y < n; y += 2)
        for (int x = 0; x < n; x += 2) fillRect(image, x, y, 2, 2, value(rng));
    return image;
}

double score(const SimilarityMetric& metric, const Image& source, const Image& target,
             const Mask* mask = nullptr) {
    return metric.similarity(source, mask, target);
}

TEST(ToleranceWindow, ScalesItsRadiusWithTheImage) {
    EXPECT_EQ(toleranceWindow(64, 64), 3);
    EXPECT_EQ(toleranceWindow(128, 128), 3);
    EXPECT_EQ(toleranceWindow(256, 256), 3);
    EXPECT_EQ(toleranceWindow(384, 384), 5);
    EXPECT_EQ(toleranceWindow(512, 512), 5);
    EXPECT_EQ(toleranceWindow(1024, 1024), 9);
    EXPECT_EQ(toleranceWindow(512, 256), 3);  // the smaller side decides
    MetricOptions options;
    EXPECT_EQ(windowFor(options, 512, 512), 5);
    options.windowOverride = 7;
    EXPECT_EQ(windowFor(options, 256, 256), 7);
}

TEST(CannyEdges, AStepGivesAOnePixelLine) {
    Image image(64, 64);
    fillRect(image, 32, 0, 32, 64);
    const GreyImage edges = cannyEdges(toGrey(image));
    std::size_t count = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) count += edges.values[y * 64 + x] != 0 ? 1 : 0;
    EXPECT_EQ(count, 64u);
}

TEST(Contour, IdenticalScoresOneAndBlankZero) {
    const auto metric = makeMetric("contour");
    for (int n : {256, 512}) {
        EXPECT_DOUBLE_EQ(score(*metric, disc(n, 0, 0), disc(n, 0, 0)), 1.0);
        EXPECT_DOUBLE_EQ(score(*metric, noise(n), noise(n)), 1.0);
        EXPECT_DOUBLE_EQ(score(*metric, disc(n, 0, 0), Image(n, n)), 0.0);
        EXPECT_DOUBLE_EQ(score(*metric, noise(n), Image(n, n)), 0.0);
    }
}

TEST(Contour, ToleratesShiftsUpToTheWindowRadius) {
    const auto metric = makeMetric("contour");
    for (auto [dx, dy] : {std::pair{1, 0}, {0, -1}, {-1, 1}}) {
        EXPECT_DOUBLE_EQ(score(*metric, disc(256, 0, 0), disc(256, dx, dy)), 1.0);
        EXPECT_DOUBLE_EQ(score(*metric, square(256, 0, 0), square(256, dx, dy)), 1.0);
    }
    for (auto [dx, dy] : {std::pair{1, 0}, {2, 0}, {2, -2}, {0, 2}}) {
        EXPECT_DOUBLE_EQ(score(*metric, disc(512, 0, 0), disc(512, dx, dy)), 1.0);
        EXPECT_DOUBLE_EQ(score(*metric, square(512, 0, 0), square(512, dx, dy)), 1.0);
    }
}

TEST(Contour, OneShiftPastTheRadiusLosesThePerpendicularEdges) {
    // Shifted along x, a square keeps its horizontal edges (half of its outline) within reach.
    const auto metric = makeMetric("contour");
    EXPECT_NEAR(score(*metric, square(256, 0, 0), square(256, 2, 0)), 0.5, 0.02);
    EXPECT_NEAR(score(*metric, square(512, 0, 0), square(512, 3, 0)), 0.5, 0.02);
}

TEST(Contour, MaskRestrictsTheSourceEdges) {
    const int n = 256;
    Image both(n, n), left(n, n), right(n, n);
    fillRect(both, 20, 80, 80, 80);
    fillRect(both, 156, 80, 80, 80);
    fillRect(left, 20, 80, 80, 80);
    fillRect(right, 156, 80, 80, 80);
    Mask leftHalf(n, n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n / 2; ++x) leftHalf.values[y * n + x] = 255;
    const auto metric = makeMetric("contour");
    EXPECT_DOUBLE_EQ(score(*metric, both, left, &leftHalf), 1.0);
    EXPECT_DOUBLE_EQ(score(*metric, both, right, &leftHalf), 0.0);
    EXPECT_NEAR(score(*metric, both, left), 0.5, 1e-9);  // two equal squares, one found
}

TEST(Contour, EdgeFreeSourceIsReportedNotDivided) {
    const auto metric = makeMetric("contour");
    Image flat(64, 64);
    fillRect(flat, 0, 0, 64, 64, 90);
    const auto source = metric->prepareSource(flat, nullptr);
    EXPECT_EQ(source->edgePixels(), 0u);
    EXPECT_FALSE(source->scorable());
    EXPECT_EQ(source->problem(), "source image has no edges inside its mask");
    const auto target = metric->prepareTarget(flat);
    EXPECT_THROW((void)metric->score(*source, *target), InputError);

    // Edges exist, but not where the mask looks.
    Image image(64, 64);
    fillRect(image, 40, 0, 24, 64);
    Mask corner(64, 64);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) corner.values[y * 64 + x] = 1;
    const auto masked = metric->prepareSource(image, &corner);
    EXPECT_EQ(masked->edgePixels(), 0u);
    EXPECT_EQ(masked->maskPixels(), 256u);
    EXPECT_FALSE(masked->scorable());
}

TEST(ContourPaper, IdenticalScoresOne) {
    const auto metric = makeMetric("contour-paper");
    EXPECT_DOUBLE_EQ(score(*metric, disc(256, 0, 0), disc(256, 0, 0)), 1.0);
    EXPECT_DOUBLE_EQ(score(*metric, noise(512), noise(512)), 1.0);
    EXPECT_DOUBLE_EQ(score(*metric, square(256, 0, 0), square(256, 1, 0)), 1.0);
}

TEST(ContourPaper, StraightContoursHaveNoFloorRaggedOnesDo) {
    // 3x3 blur of a straight one-pixel edge: 0.5 * 255 = 128 >= 80 (the square's corners: 96 and
    // up), so a blank target matches none of a square's edge pixels; an isolated pixel keeps
    // 0.25 * 255 = 64 < 80 and matches.
    const auto paper = makeMetric("contour-paper");
    const auto contour = makeMetric("contour");
    const auto squareSource = paper->prepareSource(square(256, 0, 0), nullptr);
    EXPECT_DOUBLE_EQ(floorOf(*paper, *squareSource, 256, 256, {0, 0, 0}), 0.0);
    // Measured on this seeded pattern: 0.0273 at 256 (3x3), 0.2158 at 512 (5x5).
    for (int n : {256, 512}) {
        const auto noisy = paper->prepareSource(noise(n), nullptr);
        EXPECT_GT(floorOf(*paper, *noisy, n, n, {0, 0, 0}), n == 256 ? 0.02 : 0.2);
        EXPECT_DOUBLE_EQ(contour->similarity(noise(n), nullptr, Image(n, n)), 0.0);
    }
}

TEST(ContourPaper, ThresholdIsAdjustable) {
    // The square's edge pixels blur to 128 (straight runs) and 96..143 (its chamfered corners).
    MetricOptions options;
    options.threshold = 150;
    const auto paper = makeMetric("contour-paper", options);
    const auto source = paper->prepareSource(square(256, 0, 0), nullptr);
    EXPECT_DOUBLE_EQ(floorOf(*paper, *source, 256, 256, {0, 0, 0}), 1.0);
}

}  // namespace
}  // namespace tfs
