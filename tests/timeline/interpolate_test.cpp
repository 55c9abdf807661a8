// Linear TF interpolation: endpoints, midpoint, unequal point counts, 2D widgets, easing.
#include "tfs/timeline/interpolate.h"

#include <gtest/gtest.h>

#include "tfs/core/error.h"

namespace tfs::timeline {
namespace {

TransferFunction1D ramp(std::vector<std::pair<double, double>> points, Rgb rgb) {
    TransferFunction1D tf;
    for (auto [x, a] : points) {
        tf.opacity.push_back({x, a});
        tf.color.push_back({x, rgb});
    }
    return tf;
}

TEST(LinearTween, EndpointsReproduceTheKeyframesAndTheMidpointAverages) {
    const auto a = ramp({{0, 0.0}, {100, 1.0}}, {1, 0, 0});
    const auto b = ramp({{0, 1.0}, {100, 0.0}}, {0, 0, 1});
    for (double x : {0.0, 25.0, 50.0, 100.0}) {
        EXPECT_NEAR(lerp(a, b, 0.0).opacityAt(x), a.opacityAt(x), 1e-12);
        EXPECT_NEAR(lerp(a, b, 1.0).opacityAt(x), b.opacityAt(x), 1e-12);
        EXPECT_NEAR(lerp(a, b, 0.5).opacityAt(x), 0.5, 1e-12);  // (x/100 + 1 - x/100) / 2
    }
    const Rgb mid = lerp(a, b, 0.5).colorAt(30);
    EXPECT_NEAR(mid[0], 0.5, 1e-6);
    EXPECT_NEAR(mid[1], 0.0, 1e-6);
    EXPECT_NEAR(mid[2], 0.5, 1e-6);
}

TEST(LinearTween, UnequalPointCountsAreResampledOntoTheUnionGrid) {
    // a: a triangle with 3 points; b: a plateau with 4 points at other positions.
    const auto a = ramp({{0, 0.0}, {50, 1.0}, {100, 0.0}}, {1, 1, 1});
    const auto b = ramp({{10, 0.0}, {30, 0.8}, {70, 0.8}, {90, 0.0}}, {1, 1, 1});
    const auto m = lerp(a, b, 0.25);
    ASSERT_EQ(m.opacity.size(), 7u);  // {0, 10, 30, 50, 70, 90, 100}
    for (std::size_t i = 1; i < m.opacity.size(); ++i)
        EXPECT_LT(m.opacity[i - 1].x, m.opacity[i].x);
    // At every union position the value is the exact mix (between positions both TFs are linear,
    // so the mix is exact there too).
    for (double x : {0.0, 10.0, 20.0, 30.0, 45.0, 50.0, 70.0, 90.0, 100.0})
        EXPECT_NEAR(m.opacityAt(x), 0.75 * a.opacityAt(x) + 0.25 * b.opacityAt(x), 1e-12) << x;
    EXPECT_EQ(unionGrid({0, 5, 5, 9}, {5, 2}), (std::vector<double>{0, 2, 5, 9}));
}

TEST(LinearTween, TwoDWidgetsMixPairwiseOrFadeWhenCountsDiffer) {
    TransferFunction2D a, b;
    TriangleWidget w;
    w.value = 100;
    w.maxOpacity = 0.8;
    a.widgets = {w};
    w.value = 300;
    w.maxOpacity = 0.4;
    b.widgets = {w};
    const auto m = lerp(a, b, 0.5);
    ASSERT_EQ(m.widgets.size(), 1u);
    EXPECT_NEAR(m.widgets[0].value, 200, 1e-12);
    EXPECT_NEAR(m.widgets[0].maxOpacity, 0.6, 1e-12);
    b.widgets.push_back(w);
    const auto f = lerp(a, b, 0.25);
    ASSERT_EQ(f.widgets.size(), 3u);
    EXPECT_NEAR(f.widgets[0].maxOpacity, 0.8 * 0.75, 1e-12);
    EXPECT_NEAR(f.widgets[1].maxOpacity, 0.4 * 0.25, 1e-12);
    EXPECT_THROW(
        lerp(TransferFunction{ramp({{0, 0}, {1, 1}}, {1, 1, 1})}, TransferFunction{a}, 0.5),
        InputError);
}

TEST(Easing, CurvesFixTheEndsAndBendTheMiddle) {
    for (Easing e : {Easing::Linear, Easing::Smoothstep, Easing::EaseIn, Easing::EaseOut}) {
        EXPECT_DOUBLE_EQ(ease(e, 0.0), 0.0);
        EXPECT_DOUBLE_EQ(ease(e, 1.0), 1.0);
    }
    EXPECT_DOUBLE_EQ(ease(Easing::Smoothstep, 0.5), 0.5);
    EXPECT_DOUBLE_EQ(ease(Easing::EaseIn, 0.5), 0.25);
    EXPECT_DOUBLE_EQ(ease(Easing::EaseOut, 0.5), 0.75);
}

TEST(CameraTween, TakesTheShortWayRoundAndZoomsGeometrically) {
    Camera a, b;
    a.azimuth = 350;
    b.azimuth = 10;
    a.zoom = 1;
    b.zoom = 4;
    const Camera m = lerp(a, b, 0.5);
    EXPECT_NEAR(m.azimuth, 360, 1e-12);
    EXPECT_NEAR(m.zoom, 2, 1e-12);
}

}  // namespace
}  // namespace tfs::timeline
