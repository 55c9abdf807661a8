// Intelligent scissors through a few clicks on a disk's outline give back the disk.
#include "tfs/selection/intelligent_scissors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "synthetic_images.h"
#include "tfs/core/error.h"

namespace tfs {
namespace {

test::DiskScene scene() {
    return test::diskScene(256, 128, 120, 80, {230, 220, 200}, {30, 30, 40}, 10, 3);
}

/// n clicks on the circle of radius r about the disk's centre, starting at angle `start`.
std::vector<PixelPoint> clicks(const test::DiskScene& s, int n, double start) {
    std::vector<PixelPoint> p;
    for (int i = 0; i < n; ++i) {
        const double a = start + 2 * std::numbers::pi * i / n;
        p.push_back({static_cast<int>(std::lround(s.cx + s.r * std::cos(a))),
                     static_cast<int>(std::lround(s.cy + s.r * std::sin(a)))});
    }
    return p;
}

TEST(IntelligentScissors, FiveClicksOnTheOutlineGiveTheDisk) {
    const auto s = scene();
    const Mask m = scissorsMask(s.image, clicks(s, 5, 0.3));
    EXPECT_GE(maskIoU(m, s.truth), 0.9);
}

TEST(IntelligentScissors, ClicksOffTheEdgeSnapToIt) {
    // Clicks 3 px outside the outline: the path still follows the edge, so the mask is the disk
    // rather than the 3-px-larger polygon through the clicks.
    const auto s = scene();
    auto outside = s;
    outside.r += 3;
    const Mask m = scissorsMask(s.image, clicks(outside, 6, 0.1));
    EXPECT_GE(maskIoU(m, s.truth), 0.9);
}

TEST(IntelligentScissors, PathRunsThroughTheAnchorsAndPreviewsFromTheLast) {
    const auto s = scene();
    IntelligentScissors tool(s.image);
    const auto p = clicks(s, 4, 0.0);
    EXPECT_TRUE(tool.previewTo(p[0]).empty());
    for (const auto& q : p) tool.addPoint(q);
    EXPECT_EQ(tool.pointCount(), 4u);
    ASSERT_FALSE(tool.path().empty());
    EXPECT_EQ(tool.path().front(), p[0]);
    EXPECT_EQ(tool.path().back(), p[3]);
    const auto preview = tool.previewTo(p[0]);
    ASSERT_GE(preview.size(), 2u);
    EXPECT_EQ(preview.front(), p[3]);
    EXPECT_EQ(preview.back(), p[0]);
    // Every step of the path moves to an 8-neighbour.
    for (std::size_t i = 1; i < tool.path().size(); ++i) {
        EXPECT_LE(std::abs(tool.path()[i].x - tool.path()[i - 1].x), 1);
        EXPECT_LE(std::abs(tool.path()[i].y - tool.path()[i - 1].y), 1);
    }
    tool.clear();
    EXPECT_EQ(tool.pointCount(), 0u);
    EXPECT_THROW((void)tool.closedMask(), InputError);
}

TEST(IntelligentScissors, BadPointsThrow) {
    const auto s = scene();
    EXPECT_THROW(scissorsMask(s.image, {{10, 10}}), InputError);
    EXPECT_THROW(scissorsMask(s.image, {}), InputError);
    EXPECT_THROW(scissorsMask(s.image, {{10, 10}, {300, 10}}), InputError);
    EXPECT_THROW(scissorsMask(s.image, {{10, 10}, {20, -1}}), InputError);
    IntelligentScissors tool(s.image);
    EXPECT_THROW(tool.addPoint({256, 0}), InputError);
    EXPECT_THROW((void)tool.previewTo({0, 256}), InputError);
    EXPECT_THROW(IntelligentScissors{Image()}, InputError);
}

}  // namespace
}  // namespace tfs
