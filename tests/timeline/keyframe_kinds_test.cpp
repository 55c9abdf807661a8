// End to end with the less common keyframe kinds: per-keyframe cameras (the orbit is
// interpolated, the frames show it) and 2D TFs (Kniss widgets) tweened by similarity.
#include <gtest/gtest.h>

#include <cmath>

#include "phantoms.h"
#include "test_tfs.h"
#include "tfs/timeline/interpolate.h"
#include "tfs/timeline/sequence_metrics.h"
#include "tfs/timeline/tween.h"

namespace tfs::timeline {
namespace {

using test::band;

TEST(KeyframeCameras, LinearFramesFollowTheOrbitAndShowIt) {
    // The two-material phantom is not symmetric about the vertical axis: turning shows it.
    const PreparedVolume volume(test::twoMaterial(32));
    Animation an;
    an.width = an.height = 48;
    Keyframe a, b;
    a.tf = band(300, 1700, {1.0f, 0.8f, 0.6f});
    b.tf = a.tf;  // the same TF: only the camera moves
    Camera ca, cb;
    ca.azimuth = 350;  // the short way round crosses 0: 350 -> 10 -> 30 -> 50 -> 70
    ca.elevation = 0;
    ca.zoom = 1.0;
    cb.azimuth = 70;
    cb.elevation = 40;
    cb.zoom = 2.0;
    a.camera = ca;
    b.camera = cb;
    an.keyframes = {a, b};
    an.segments = {{TweenMethod::Linear, 4, Easing::Linear}};
    const Sequence seq = tweenAnimation(volume, an, {});
    ASSERT_EQ(seq.frames.size(), 5u);
    for (int i = 0; i <= 4; ++i) {
        const Camera& c = seq.frames[i].camera;
        const double t = i / 4.0;
        EXPECT_NEAR(std::fmod(c.azimuth + 360.0, 360.0), std::fmod(350.0 + 80.0 * t, 360.0), 1e-9)
            << i;
        EXPECT_NEAR(c.elevation, 40.0 * t, 1e-9);
        EXPECT_NEAR(c.zoom, std::pow(2.0, t), 1e-9);  // geometric: 1, 1.19, 1.41, 1.68, 2
    }
    // Same TF, different views: consecutive images differ.
    const SequenceMetrics m = measure(seq);
    for (int j = 1; j <= 4; ++j) EXPECT_GT(m.frames[j].labChange, 0.1) << j;
}

TransferFunction2D widget(double value, Rgb rgb) {
    TransferFunction2D tf;
    TriangleWidget w;
    w.value = value;
    w.width = 700;
    w.baseWidth = 400;
    w.height = 2000;  // above the phantom's gradients: the whole value band counts
    w.rgb = rgb;
    w.maxOpacity = 0.9;
    tf.widgets.push_back(w);
    return tf;
}

TEST(TwoDTween, SimilarityTweenOfKnissWidgetsRunsEndToEnd) {
    const PreparedVolume volume(test::sphereRows(40));
    Animation an;
    an.width = an.height = 48;
    Keyframe a, b;
    a.tf = widget(550, {1.0f, 0.6f, 0.4f});
    b.tf = widget(1450, {0.7f, 0.8f, 1.0f});
    an.keyframes = {a, b};
    an.segments = {{TweenMethod::Similarity, 3, Easing::Linear}};
    SequenceOptions o;
    o.tween.optimizer.population = 12;
    o.tween.optimizer.maxGenerations = 4;
    o.tween.optimizer.seed = 11;
    const Sequence seq = tweenAnimation(volume, an, o);
    ASSERT_EQ(seq.frames.size(), 4u);
    const SegmentTween& t = seq.segments[0];
    const SequenceMetrics m = measure(seq);
    for (int j = 1; j <= 2; ++j) {
        const Frame& f = seq.frames[j];
        ASSERT_TRUE(is2D(f.tf)) << j;
        EXPECT_FALSE(std::get<TransferFunction2D>(f.tf).widgets.empty());
        EXPECT_NEAR(f.target2, t.floor2 + (j / 3.0) * (1 - t.floor2), 1e-12);
        EXPECT_GT(m.frames[j].labChange, 0.0);
    }
    // The in-betweens move from A towards B: S to B rises, S to A falls over the segment.
    EXPECT_GT(m.frames[2].s2, m.frames[0].s2);
    EXPECT_LT(m.frames[2].s1, m.frames[0].s1);
    EXPECT_LT(m.meanTargetError, 0.3);
}

}  // namespace
}  // namespace tfs::timeline
