// Floors and cross-similarities: what each source's votes can be read against.
#include "tfs/similarity/source_report.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace tfs {
namespace {

void fillRect(Image& image, int x0, int y0, int w, int h, std::uint8_t v) {
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = p[1] = p[2] = v;
        }
}

constexpr int kSize = 256;

// Two equal squares, far apart: "both" holds the edges of "left" and of "right".
struct Squares {
    Image left{kSize, kSize}, right{kSize, kSize}, both{kSize, kSize};
    Squares() {
        fillRect(left, 20, 80, 80, 80, 255);
        fillRect(right, 156, 80, 80, 80, 255);
        fillRect(both, 20, 80, 80, 80, 255);
        fillRect(both, 156, 80, 80, 80, 255);
    }
};

TEST(Floor, BlankOfTheBackgroundColour) {
    const Squares s;
    const auto contour = makeMetric("contour");
    EXPECT_DOUBLE_EQ(
        floorOf(*contour, *contour->prepareSource(s.left, nullptr), kSize, kSize, {0, 0, 0}), 0.0);
    Image grey(64, 64);
    fillRect(grey, 0, 0, 64, 64, 200);
    const auto hybrid = makeMetric("hybrid");
    const auto source = hybrid->prepareSource(grey, nullptr);
    EXPECT_NEAR(floorOf(*hybrid, *source, 64, 64, {200, 200, 200}), 1.0, 1e-12);
    EXPECT_NEAR(floorOf(*hybrid, *source, 64, 64, {0, 0, 0}), 1.0 - 200.0 / 255.0, 1e-12);
    EXPECT_THROW((void)floorOf(*hybrid, *source, 32, 64, {0, 0, 0}), InputError);
}

TEST(CrossSimilarity, ContainmentIsAsymmetric) {
    const Squares s;
    const auto metric = makeMetric("contour");
    const auto left = metric->prepareSource(s.left, nullptr);
    const auto both = metric->prepareSource(s.both, nullptr);
    const auto leftTarget = metric->prepareTarget(s.left);
    const auto bothTarget = metric->prepareTarget(s.both);
    const auto cross =
        crossSimilarity(*metric, {left.get(), both.get()}, {leftTarget.get(), bothTarget.get()});
    ASSERT_EQ(cross.size(), 2u);
    EXPECT_DOUBLE_EQ(cross[0][0], 1.0);
    EXPECT_DOUBLE_EQ(cross[0][1], 1.0);  // "both" holds every edge of "left"
    EXPECT_DOUBLE_EQ(cross[1][0], 0.5);  // "left" holds half of the edges of "both"
    EXPECT_DOUBLE_EQ(cross[1][1], 1.0);
}

TEST(ReportSources, ReportsAnEdgeFreeSourceAndScoresTheRest) {
    const Squares s;
    Image flat(kSize, kSize);
    fillRect(flat, 0, 0, kSize, kSize, 40);
    const auto metric = makeMetric("contour");
    const auto reports = reportSources(
        *metric, {{&s.left, nullptr}, {&flat, nullptr}, {&s.both, nullptr}}, {0, 0, 0});
    ASSERT_EQ(reports.size(), 3u);
    EXPECT_GT(reports[0].edgePixels, 0u);
    EXPECT_EQ(reports[0].maskPixels, static_cast<std::size_t>(kSize) * kSize);
    ASSERT_TRUE(reports[0].floor.has_value());
    EXPECT_DOUBLE_EQ(*reports[0].floor, 0.0);
    EXPECT_EQ(reports[0].cross, (std::vector<double>{1.0, 0.0, 1.0}));
    EXPECT_EQ(reports[1].edgePixels, 0u);
    EXPECT_EQ(reports[1].problem, "source image has no edges inside its mask");
    EXPECT_FALSE(reports[1].floor.has_value());
    EXPECT_TRUE(reports[1].cross.empty());
    EXPECT_EQ(reports[2].cross, (std::vector<double>{0.5, 0.0, 1.0}));
}

TEST(ReportSources, SourcesMustShareASize) {
    const Squares s;
    const Image small(128, 128);
    const auto metric = makeMetric("contour");
    EXPECT_THROW((void)reportSources(*metric, {{&s.left, nullptr}, {&small, nullptr}}, {0, 0, 0}),
                 InputError);
}

}  // namespace
}  // namespace tfs
