// Even pacing: the inverse of a known change curve, the TF path, and re-timed tweens on the
// two-row phantom (the steps' variation falls; the frames lie on the path).
#include "tfs/timeline/pacing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "phantoms.h"
#include "test_tfs.h"
#include "tfs/core/error.h"
#include "tfs/timeline/interpolate.h"
#include "tfs/timeline/sequence_metrics.h"

namespace tfs::timeline {
namespace {

TEST(EqualChange, InvertsAKnownCumulativeCurve) {
    // Cumulative change C(u) = u^2 sampled at 200 steps: frame i of 10 belongs at sqrt(i / 10).
    std::vector<double> positions, steps;
    for (int j = 0; j <= 200; ++j) positions.push_back(j / 200.0);
    for (int j = 0; j < 200; ++j)
        steps.push_back(positions[j + 1] * positions[j + 1] - positions[j] * positions[j]);
    std::vector<double> fractions;
    for (int i = 0; i <= 10; ++i) fractions.push_back(i / 10.0);
    const auto u = equalChangePositions(positions, steps, fractions);
    ASSERT_EQ(u.size(), 11u);
    for (int i = 0; i <= 10; ++i) EXPECT_NEAR(u[i], std::sqrt(i / 10.0), 2e-3) << i;
    // The result has equal steps of the curve: C(u_i) - C(u_{i-1}) = 0.1.
    for (int i = 1; i <= 10; ++i) EXPECT_NEAR(u[i] * u[i] - u[i - 1] * u[i - 1], 0.1, 1e-4);
}

TEST(EqualChange, FlatStretchesAndNoChange) {
    // Change only in [0, 0.25] and [0.75, 1], equal amounts: half of it is reached at 0.25, the
    // start of the flat middle, and a quarter halfway into the first stretch.
    const std::vector<double> positions{0, 0.25, 0.75, 1};
    const auto u = equalChangePositions(positions, {2, 0, 2}, {0, 0.25, 0.5, 0.75, 1});
    EXPECT_DOUBLE_EQ(u[0], 0.0);
    EXPECT_DOUBLE_EQ(u[1], 0.125);
    EXPECT_DOUBLE_EQ(u[2], 0.25);
    EXPECT_DOUBLE_EQ(u[3], 0.875);
    EXPECT_DOUBLE_EQ(u[4], 1.0);
    EXPECT_EQ(equalChangePositions(positions, {0, 0, 0}, {0.3}), std::vector<double>{0.3});
    EXPECT_THROW(equalChangePositions({0, 1}, {1, 1}, {0.5}), Error);
    EXPECT_THROW(equalChangePositions({0, 0.5}, {1}, {0.5}), Error);
    EXPECT_THROW(equalChangePositions({0, 1}, {-1}, {0.5}), Error);
    EXPECT_THROW(equalChangePositions({0, 0.6, 0.4, 1}, {1, 1, 1}, {0.5}), Error);
}

TransferFunction1D flat(double opacity, Rgb rgb) {
    TransferFunction1D tf;
    tf.color = {{0, rgb}, {2000, rgb}};
    tf.opacity = {{0, opacity}, {2000, opacity}};
    return tf;
}

TEST(TweenPath, InterpolatesBetweenKnots) {
    TweenPath path;
    path.knots = {0, 0.5, 1};
    path.tfs = {flat(0, {1, 1, 1}), flat(0.4, {1, 1, 1}), flat(1, {1, 1, 1})};
    auto opacity = [&](double u) {
        return std::get<TransferFunction1D>(tfAt(path, u)).opacityAt(1000);
    };
    EXPECT_NEAR(opacity(0.25), 0.2, 1e-12);
    EXPECT_NEAR(opacity(0.5), 0.4, 1e-12);
    EXPECT_NEAR(opacity(0.75), 0.7, 1e-12);
    EXPECT_NEAR(opacity(-1), 0.0, 1e-12);
    EXPECT_NEAR(opacity(2), 1.0, 1e-12);
    EXPECT_EQ(parsePace("even", "--pace"), Pace::Even);
    EXPECT_THROW(parsePace("bogus", "--pace"), InputError);
}

using test::band;

class PacingTest : public ::testing::Test {
  protected:
    PreparedVolume volume{test::sphereRows(48)};
    Animation animation(TweenMethod method, int frames) const {
        Animation an;
        an.width = an.height = 64;
        Keyframe a, b;
        // A is barely visible and B opaque: a linear mix shows most change near B's end.
        a.tf = band(300, 900, {1.0f, 0.6f, 0.4f});
        std::get<TransferFunction1D>(a.tf).opacity[1].alpha = 0.05;
        std::get<TransferFunction1D>(a.tf).opacity[2].alpha = 0.05;
        b.tf = band(1100, 1700, {0.7f, 0.8f, 1.0f});
        an.keyframes = {a, b};
        an.segments = {{method, frames, Easing::Linear}};
        return an;
    }
};

TEST_F(PacingTest, EvenPacingEvensOutALinearTween) {
    const Animation an = animation(TweenMethod::Linear, 6);
    SequenceOptions o;
    const SequenceMetrics plain = measure(tweenAnimation(volume, an, o));
    o.pace = Pace::Even;
    const Sequence paced = tweenAnimation(volume, an, o);
    const SequenceMetrics even = measure(paced);
    ASSERT_EQ(paced.frames.size(), 7u);
    EXPECT_TRUE(paced.segments[0].paced);
    EXPECT_NEAR(paced.segments[0].paceBefore, plain.nonUniformity, 1e-9);
    EXPECT_NEAR(paced.segments[0].paceAfter, even.nonUniformity, 1e-9);
    EXPECT_LT(even.nonUniformity, 0.5 * plain.nonUniformity);
    EXPECT_LT(even.nonUniformity, 0.2);
    // Frames ascend along the path and are the linear mix at their position.
    for (std::size_t j = 1; j + 1 < paced.frames.size(); ++j) {
        const Frame& f = paced.frames[j];
        EXPECT_EQ(f.note, "paced");
        EXPECT_GT(f.alpha, paced.frames[j - 1].alpha);
        const auto mix = lerp(std::get<TransferFunction1D>(an.keyframes[0].tf),
                              std::get<TransferFunction1D>(an.keyframes[1].tf), f.alpha);
        EXPECT_NEAR(std::get<TransferFunction1D>(f.tf).opacityAt(1400), mix.opacityAt(1400), 1e-9);
        EXPECT_NEAR(f.target2, f.alpha, 1e-12);
    }
    // Monotone pacing snaps frames to path samples that keep S monotone: never less even than
    // the tween at its alphas.
    o.monotonePacing = true;
    const SequenceMetrics mono = measure(tweenAnimation(volume, an, o));
    EXPECT_TRUE(mono.monotone);
    EXPECT_LE(mono.nonUniformity, plain.nonUniformity + 1e-12);
}

TEST_F(PacingTest, EvenPacingFollowsTheSolvedSimilarityPath) {
    const Animation an = animation(TweenMethod::Similarity, 4);
    SequenceOptions o;
    o.tween.optimizer.population = 12;
    o.tween.optimizer.maxGenerations = 3;
    o.tween.optimizer.seed = 7;
    const Sequence solved = tweenAnimation(volume, an, o);
    o.pace = Pace::Even;
    o.monotonePacing = true;
    const Sequence paced = tweenAnimation(volume, an, o);
    const SegmentTween& t = paced.segments[0];
    ASSERT_TRUE(t.paced);
    EXPECT_NEAR(t.paceBefore, measure(solved).nonUniformity, 1e-9);
    EXPECT_LE(t.paceAfter, t.paceBefore + 1e-12);
    EXPECT_TRUE(measure(paced).monotone);
    for (std::size_t j = 1; j + 1 < paced.frames.size(); ++j) {
        const Frame& f = paced.frames[j];
        // Mapped targets at the new position.
        EXPECT_NEAR(f.target1, t.floor1 + (1 - f.alpha) * (1 - t.floor1), 1e-12);
        EXPECT_NEAR(f.target2, t.floor2 + f.alpha * (1 - t.floor2), 1e-12);
    }
}

}  // namespace
}  // namespace tfs::timeline
