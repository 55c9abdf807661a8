// Display durations of an exported animation.
#include "tfs/timeline/durations.h"

#include <gtest/gtest.h>

#include <numeric>

namespace tfs::timeline {
namespace {

Sequence frames(int keyEvery, int count) {
    Sequence s;
    for (int j = 0; j < count; ++j) {
        Frame f;
        f.keyframe = j % keyEvery == 0;
        s.frames.push_back(f);
    }
    return s;
}

TEST(Durations, AddHoldsAndTheFisheyeKeepsTheTotal) {
    Animation a;
    a.fps = 10;
    a.keyframes.resize(3);
    a.keyframes[1].hold = 1.0;
    const Sequence s = frames(4, 9);  // keyframes at 0, 4, 8
    const auto plain = frameDurations(a, s);
    ASSERT_EQ(plain.size(), 9u);
    EXPECT_NEAR(plain[0], 0.1, 1e-12);
    EXPECT_NEAR(plain[4], 1.1, 1e-12);
    a.fisheye = Fisheye{2, 3.0};
    const auto warped = frameDurations(a, s);
    EXPECT_NEAR(std::accumulate(warped.begin(), warped.end(), 0.0), 1.9, 1e-12);
    EXPECT_GT(warped[8], warped[7]);  // the focus keyframe gets longer than its neighbour
    EXPECT_GT(warped[7], warped[6]);
}

}  // namespace
}  // namespace tfs::timeline
