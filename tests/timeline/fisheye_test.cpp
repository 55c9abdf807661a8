// The fisheye time warp: longer near the focus, shorter far from it, total kept.
#include "tfs/timeline/fisheye.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "tfs/core/error.h"

namespace tfs::timeline {
namespace {

TEST(Fisheye, DurationsFallWithDistanceToTheFocusAndSumToTheTotal) {
    const int n = 21;
    std::vector<double> base(n, 1.0 / 30), pos(n);
    std::iota(pos.begin(), pos.end(), 0.0);
    const double focus = 7;
    const double total = n / 30.0;
    const auto d = fisheyeDurations(base, pos, focus, 3.0, total);
    EXPECT_NEAR(std::accumulate(d.begin(), d.end(), 0.0), total, 1e-12);
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            if (std::abs(pos[i] - focus) < std::abs(pos[j] - focus)) {
                EXPECT_GT(d[i], d[j]) << i << " vs " << j;
            }
        }
    }
    // At the focus G'(0) = d + 1, at the farthest frame G'(1) = 1 / (d + 1): a ratio of 16.
    EXPECT_NEAR(d[7] / d[20], 16.0, 1e-9);
}

TEST(Fisheye, NoDistortionKeepsTheBaseShares) {
    const auto d = fisheyeDurations({1, 2, 1}, {0, 1, 2}, 0, 0.0, 8);
    EXPECT_NEAR(d[0], 2, 1e-12);
    EXPECT_NEAR(d[1], 4, 1e-12);
    EXPECT_NEAR(d[2], 2, 1e-12);
}

TEST(Fisheye, BadArgumentsAreInputErrors) {
    EXPECT_THROW(fisheyeDurations({1, 1}, {0}, 0, 1, 1), InputError);
    EXPECT_THROW(fisheyeDurations({1}, {0}, 0, -1, 1), InputError);
    EXPECT_THROW(fisheyeDurations({1}, {0}, 0, 1, 0), InputError);
}

}  // namespace
}  // namespace tfs::timeline
