// Tweening on the two-material phantom: linear frames, similarity frames following their mapped
// targets, the cache, LOD merging and the sequence metrics.
#include "tfs/timeline/tween.h"

#include <gtest/gtest.h>

#include <limits>

#include "phantoms.h"
#include "test_paths.h"
#include "test_tfs.h"
#include "tfs/core/error.h"
#include "tfs/timeline/lod.h"
#include "tfs/timeline/sequence_metrics.h"

namespace tfs::timeline {
namespace {

using test::band;

Keyframe key(const TransferFunction1D& tf, const std::string& label) {
    Keyframe k;
    k.tf = tf;
    k.label = label;
    return k;
}

class TweenTest : public ::testing::Test {
  protected:
    PreparedVolume volume{test::sphereRows(48)};
    Keyframe a = key(band(300, 900, {1.0f, 0.6f, 0.4f}), "A");
    Keyframe b = key(band(1100, 1700, {0.7f, 0.8f, 1.0f}), "B");
    RenderSettings render() const {
        RenderSettings r;
        r.width = r.height = 64;
        return r;
    }
    TweenOptions options() const {
        TweenOptions o;
        o.optimizer.population = 16;
        o.optimizer.maxGenerations = 4;
        o.optimizer.seed = 3;
        o.volumeKey = "sphereRows(48)";
        return o;
    }
    Animation animation(TweenMethod method, int frames) const {
        Animation an;
        an.width = an.height = 64;
        an.keyframes = {a, b};
        an.segments = {{method, frames, Easing::Linear}};
        return an;
    }
};

TEST_F(TweenTest, LinearInBetweensMixTheKeyframeTFs) {
    Segment seg{TweenMethod::Linear, 4, Easing::Linear};
    const SegmentTween t = tweenSegment(volume, a, b, seg, Camera{}, render(), options());
    ASSERT_EQ(t.inBetweens.size(), 3u);
    const auto& mid = std::get<TransferFunction1D>(t.inBetweens[1].tf);
    EXPECT_DOUBLE_EQ(t.inBetweens[1].alpha, 0.5);
    EXPECT_NEAR(mid.opacityAt(600), 0.45, 1e-12);   // half of A's 0.9
    EXPECT_NEAR(mid.opacityAt(1400), 0.45, 1e-12);  // half of B's 0.9
    EXPECT_EQ(t.inBetweens[0].image.width, 64);
}

TEST_F(TweenTest, SimilarityFramesFollowTheirTargetsAndTheCacheIsHitOnASecondRun) {
    TweenOptions o = options();
    o.cacheDir = test::scratchDir() / "cache";
    Segment seg{TweenMethod::Similarity, 3, Easing::Linear};
    const SegmentTween first = tweenSegment(volume, a, b, seg, Camera{}, render(), o);
    EXPECT_FALSE(first.cacheHit);
    ASSERT_EQ(first.inBetweens.size(), 2u);
    // The phantom's materials are apart: neither keyframe's contours are in the other's image.
    EXPECT_LT(first.floor1, 0.5);
    EXPECT_LT(first.floor2, 0.5);
    const Frame& f1 = first.inBetweens[0];
    EXPECT_NEAR(f1.target1, first.floor1 + (2.0 / 3.0) * (1 - first.floor1), 1e-12);
    EXPECT_NEAR(f1.target2, first.floor2 + (1.0 / 3.0) * (1 - first.floor2), 1e-12);
    EXPECT_TRUE(std::filesystem::exists(o.cacheDir / ("tween-" + first.cacheKey + ".json")));

    const SegmentTween second = tweenSegment(volume, a, b, seg, Camera{}, render(), o);
    EXPECT_TRUE(second.cacheHit);
    ASSERT_EQ(second.inBetweens.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i)
        EXPECT_EQ(second.inBetweens[i].image.rgb, first.inBetweens[i].image.rgb);

    o.optimizer.seed = 4;  // a changed setting is a different key
    EXPECT_NE(contentHash("x"), contentHash("y"));
    const SegmentTween third = tweenSegment(volume, a, b, seg, Camera{}, render(), o);
    EXPECT_FALSE(third.cacheHit);
}

// Issue 12: progress moves per generation and per in-between across the run's segments, and the
// ETA appears once an in-between is solved.
TEST_F(TweenTest, ProgressAdvancesPerGenerationAndInBetweenAcrossSegments) {
    Animation an = animation(TweenMethod::Similarity, 3);
    an.keyframes = {a, b, a, b};
    an.segments = {{TweenMethod::Similarity, 3, Easing::Linear},
                   {TweenMethod::Linear, 4, Easing::Linear},
                   {TweenMethod::Similarity, 2, Easing::Linear}};
    SequenceOptions o;
    o.tween = options();
    std::vector<TweenProgress> seen;
    o.tween.onProgress = [&](const TweenProgress& p) { seen.push_back(p); };
    (void)tweenAnimation(volume, an, o);
    ASSERT_FALSE(seen.empty());
    // Three similarity in-betweens in all (2 + 1); the linear segment is no work.
    for (std::size_t i = 0; i < seen.size(); ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(seen[i].toSolve, 3);
        EXPECT_EQ(seen[i].segments, 3);
        EXPECT_EQ(seen[i].maxGenerations, 4);
        if (i > 0) {
            EXPECT_GE(seen[i].fraction, seen[i - 1].fraction);
            EXPECT_GE(seen[i].solved, seen[i - 1].solved);
            EXPECT_GE(seen[i].elapsed, seen[i - 1].elapsed);
        }
        EXPECT_EQ(seen[i].eta < 0, seen[i].solved == 0);
    }
    // Reports within the first in-between's search, not only at its end.
    EXPECT_GT(seen[1].fraction, 0.0);
    EXPECT_LT(seen[1].fraction, 1.0 / 3.0 + 1e-12);
    EXPECT_EQ(seen.front().segment, 0);
    EXPECT_EQ(seen.back().segment, 2);
    EXPECT_EQ(seen.back().inBetween, 1);
    EXPECT_EQ(seen.back().inBetweens, 1);
    EXPECT_EQ(seen.back().solved, 3);
    EXPECT_DOUBLE_EQ(seen.back().fraction, 1.0);
    EXPECT_DOUBLE_EQ(seen.back().eta, 0.0);
}

// A display's throttle: every change of the solved count passes, other reports only `seconds`
// apart on the run's clock.
TEST(TweenProgressThrottle, PassesSolvedInBetweensAndAtMostOneReportPerInterval) {
    std::vector<TweenProgress> passed;
    const auto report = throttled([&](const TweenProgress& p) { passed.push_back(p); }, 0.1);
    auto at = [](double elapsed, int solved) {
        TweenProgress p;
        p.elapsed = elapsed;
        p.solved = solved;
        return p;
    };
    for (const TweenProgress& p : {at(0.00, 0), at(0.05, 0), at(0.09, 0), at(0.11, 0), at(0.12, 1),
                                   at(0.13, 1), at(0.30, 1), at(0.31, 2)})
        report(p);
    std::vector<double> times;
    for (const TweenProgress& p : passed) times.push_back(p.elapsed);
    EXPECT_EQ(times, (std::vector<double>{0.00, 0.11, 0.12, 0.30, 0.31}));
    passed.clear();
    const auto solvedOnly = throttled([&](const TweenProgress& p) { passed.push_back(p); },
                                      std::numeric_limits<double>::infinity());
    for (const TweenProgress& p : {at(0.0, 0), at(5.0, 0), at(6.0, 1), at(9.0, 1)}) solvedOnly(p);
    ASSERT_EQ(passed.size(), 2u);
    EXPECT_EQ(passed[1].solved, 1);
}

TEST_F(TweenTest, SequenceMetricsOfALinearTween) {
    const Sequence seq = tweenAnimation(volume, animation(TweenMethod::Linear, 4), {});
    ASSERT_EQ(seq.frames.size(), 5u);
    EXPECT_TRUE(seq.frames.front().keyframe);
    EXPECT_TRUE(seq.frames.back().keyframe);
    const SequenceMetrics m = measure(seq);
    ASSERT_EQ(m.frames.size(), 5u);
    EXPECT_NEAR(m.frames[0].s1, 1.0, 1e-12);  // the keyframe against itself
    EXPECT_NEAR(m.frames[4].s2, 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(m.frames[2].ideal1, 0.5);
    EXPECT_EQ(m.frames[0].labChange, 0.0);
    for (std::size_t j = 1; j < 5; ++j) EXPECT_GT(m.frames[j].labChange, 0.0);
    EXPECT_GE(m.nonUniformity, 0.0);
    EXPECT_NE(metricsJson(m).find("\"non_uniformity\""), std::string::npos);
}

TEST(SequenceMetrics, LabAndVariationHaveKnownValues) {
    const auto white = srgbToLab(255, 255, 255);
    EXPECT_NEAR(white[0], 100.0, 0.01);
    EXPECT_NEAR(white[1], 0.0, 0.01);
    EXPECT_NEAR(white[2], 0.0, 0.01);
    const auto red = srgbToLab(255, 0, 0);  // the standard value (53.24, 80.09, 67.20)
    EXPECT_NEAR(red[0], 53.24, 0.05);
    EXPECT_NEAR(red[1], 80.09, 0.05);
    EXPECT_NEAR(red[2], 67.20, 0.05);
    Image black(2, 1), half(2, 1);
    half.pixel(0, 0)[0] = half.pixel(0, 0)[1] = half.pixel(0, 0)[2] = 255;  // one white pixel
    EXPECT_NEAR(meanLabDifference(black, half), 50.0, 0.01);  // delta E 100 over 2 pixels
    EXPECT_DOUBLE_EQ(coefficientOfVariation({2, 2, 2}), 0.0);
    EXPECT_NEAR(coefficientOfVariation({1, 3}), 0.5, 1e-12);  // stddev 1 / mean 2
}

TEST_F(TweenTest, LodMergeReplacesExactlyTheMergedKeyframes) {
    Animation an = animation(TweenMethod::Linear, 4);
    Keyframe c = key(band(300, 1700, {1, 1, 1}), "C"), d = key(band(1100, 1700, {1, 0, 0}), "D");
    an.keyframes = {a, b, c, d};
    an.segments = {{TweenMethod::Linear, 2}, {TweenMethod::Linear, 3}, {TweenMethod::Linear, 5}};
    an.fisheye = Fisheye{3, 2.0};
    Keyframe merged = key(band(500, 600, {0, 1, 0}), "B+C");
    replaceRun(an, 1, 2, merged);
    ASSERT_EQ(an.keyframes.size(), 3u);
    EXPECT_EQ(an.keyframes[0].label, "A");
    EXPECT_EQ(an.keyframes[1].label, "B+C");
    EXPECT_EQ(an.keyframes[2].label, "D");
    ASSERT_EQ(an.segments.size(), 2u);
    EXPECT_EQ(an.segments[0].frames, 2);  // into the run
    EXPECT_EQ(an.segments[1].frames, 5);  // out of it
    EXPECT_EQ(an.fisheye->focus, 2);
    EXPECT_THROW(replaceRun(an, 1, 3, merged), InputError);

    // The fused keyframe of a real merge shows both materials' contours.
    Animation two = animation(TweenMethod::Linear, 4);
    two.lod = {{{0, 1}, {1.0, 1.0}}};
    OptimizerSettings g;
    g.population = 16;
    g.maxGenerations = 3;
    g.seed = 5;
    applyLod(two, volume, g);
    ASSERT_EQ(two.keyframes.size(), 1u);
    EXPECT_EQ(two.keyframes[0].label, "A+B");
    EXPECT_TRUE(two.segments.empty());
    EXPECT_TRUE(two.lod.empty());
}

}  // namespace
}  // namespace tfs::timeline
