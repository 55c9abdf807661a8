// Display durations of an exported animation.
#include "tfs/timeline/durations.h"

#include <gtest/gtest.h>

#include <numeric>

#include "test_tfs.h"
#include "tfs/core/error.h"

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

// Keys at frames 0, 4 and 10 of 11 (segments of 4 and 6 frames) at 10 fps, holds 0.5, 0.25 and
// 1.0 s: 11 frames of 0.1 s plus 1.75 s of holds make a 2.85 s video, and the animation's end
// (the tracks' axis and their key validation) is that video's end.
TEST(Durations, TheAnimationEndsWhereTheExportedVideoDoes) {
    Animation a;
    a.fps = 10;
    a.width = a.height = 32;
    a.keyframes.resize(3);
    a.keyframes[0].hold = 0.5;
    a.keyframes[1].hold = 0.25;
    a.keyframes[2].hold = 1.0;
    for (std::size_t k = 0; k < a.keyframes.size(); ++k)
        a.keyframes[k].tf = test::band(300 + 400 * k, 600 + 400 * k, {1.0f, 0.6f, 0.4f});
    a.segments = {{TweenMethod::Linear, 4, Easing::Linear},
                  {TweenMethod::Linear, 6, Easing::Linear}};
    Sequence s;
    for (int j = 0; j < 11; ++j) {
        Frame f;
        f.keyframe = j == 0 || j == 4 || j == 10;
        s.frames.push_back(f);
    }
    const auto d = frameDurations(a, s);
    EXPECT_NEAR(std::accumulate(d.begin(), d.end(), 0.0), 2.85, 1e-12);
    const auto t = keyTimes(a);
    ASSERT_EQ(t.size(), 3u);
    EXPECT_NEAR(t[1], 0.9, 1e-12);   // 0.5 hold + 4 frames
    EXPECT_NEAR(t[2], 1.75, 1e-12);  // + 0.25 hold + 6 frames
    EXPECT_NEAR(animationEnd(a), 2.85, 1e-12);
    a.fisheye = Fisheye{1, 2.0};  // the warp moves frames, not the end
    const auto warped = frameDurations(a, s);
    EXPECT_NEAR(std::accumulate(warped.begin(), warped.end(), 0.0), animationEnd(a), 1e-12);

    // The project check (the CLI's, on loading) takes a track key at the video's end, not after.
    CaptionKey caption;
    caption.text = "end";
    caption.time = 2.85;
    a.tracks.captions = {caption};
    EXPECT_NO_THROW(validate(a, "test"));
    a.tracks.captions[0].time = 2.86;
    EXPECT_THROW(validate(a, "test"), InputError);
}

}  // namespace
}  // namespace tfs::timeline
