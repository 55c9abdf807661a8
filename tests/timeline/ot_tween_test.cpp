// Tweening by optimal transport on the two-row phantom: the in-betweens are the transported TFs
// at their alphas, aim at the ideal ramps, and even pacing moves along the transport path (not
// the linear one).
#include <gtest/gtest.h>

#include "phantoms.h"
#include "test_tfs.h"
#include "tfs/timeline/interpolate.h"
#include "tfs/timeline/pacing.h"
#include "tfs/timeline/sequence_metrics.h"
#include "tfs/timeline/transport.h"
#include "tfs/timeline/tween.h"

namespace tfs::timeline {
namespace {

using test::band;

class OtTweenTest : public ::testing::Test {
  protected:
    PreparedVolume volume{test::sphereRows(48)};
    TransferFunction1D a = band(300, 900, {1.0f, 0.6f, 0.4f});
    TransferFunction1D b = band(1100, 1700, {0.7f, 0.8f, 1.0f});
    Animation animation(int frames) const {
        Animation an;
        an.width = an.height = 48;
        Keyframe ka, kb;
        ka.tf = a;
        kb.tf = b;
        an.keyframes = {ka, kb};
        an.segments = {{TweenMethod::OptimalTransport, frames, Easing::Linear}};
        return an;
    }
    static const TransferFunction1D& tf1d(const Frame& f) {
        return std::get<TransferFunction1D>(f.tf);
    }
};

TEST_F(OtTweenTest, InBetweensAreTheTransportedTfs) {
    const Sequence seq = tweenAnimation(volume, animation(4), {});
    ASSERT_EQ(seq.frames.size(), 5u);
    for (int i = 1; i < 4; ++i) {
        const Frame& f = seq.frames[i];
        EXPECT_NEAR(i / 4.0, f.alpha, 1e-12);
        EXPECT_NEAR(f.alpha, f.target2, 1e-12);  // the ideal ramps, like linear
        EXPECT_EQ(f.image.width, 48);
        const TransferFunction1D expected = transport(a, b, f.alpha);
        for (double x = 250; x <= 1750; x += 25)
            EXPECT_NEAR(expected.opacityAt(x), tf1d(f).opacityAt(x), 1e-12) << i << " " << x;
    }
    // The bands are the same shape 800 apart: halfway, one band of the same height at 700..1300,
    // where the linear tween has two of half the height.
    const TransferFunction1D& mid = tf1d(seq.frames[2]);
    EXPECT_NEAR(0.9, mid.opacityAt(1000), 1e-3);
    EXPECT_NEAR(0.0, mid.opacityAt(600), 1e-9);
    EXPECT_NEAR(0.45, lerp(a, b, 0.5).opacityAt(600), 1e-12);
}

TEST_F(OtTweenTest, EvenPacingFollowsTheTransportPath) {
    SequenceOptions o;
    o.pace = Pace::Even;
    const Sequence paced = tweenAnimation(volume, animation(4), o);
    ASSERT_TRUE(paced.segments[0].paced);
    for (std::size_t j = 1; j + 1 < paced.frames.size(); ++j) {
        const Frame& f = paced.frames[j];
        EXPECT_EQ(f.note, "paced");
        EXPECT_GT(f.alpha, paced.frames[j - 1].alpha);
        const TransferFunction1D expected = transport(a, b, f.alpha);
        for (double x : {500.0, 800.0, 1000.0, 1200.0, 1500.0})
            EXPECT_NEAR(expected.opacityAt(x), tf1d(f).opacityAt(x), 1e-12) << j << " " << x;
    }
    TweenPath path;
    path.knots = {0, 1};
    path.tfs = {a, b};
    path.transport = true;
    EXPECT_NEAR(0.9, std::get<TransferFunction1D>(tfAt(path, 0.5)).opacityAt(1000), 1e-3);
    path.transport = false;
    EXPECT_NEAR(0.0, std::get<TransferFunction1D>(tfAt(path, 0.5)).opacityAt(1000), 1e-12);
}

}  // namespace
}  // namespace tfs::timeline
