// Optimal-transport TF interpolation against answers known in closed form: a triangular peak
// moved along the value axis keeps its shape (the 1D optimal map is the monotone rearrangement,
// so two triangles of half-widths w0, w1 give a triangle of half-width (1 - t) w0 + t w1 and mass
// (1 - t) M0 + t M1 at the mixed centre), colour travels with the mass, the keyframes come back at
// t = 0 and 1, a keyframe without mass falls back to the linear fade, and 2D widgets are matched
// by least total distance.
#include "tfs/timeline/transport.h"

#include <gtest/gtest.h>

#include "tfs/core/error.h"
#include "tfs/timeline/interpolate.h"

namespace tfs::timeline {
namespace {

const Rgb kGreen{0, 1, 0}, kRed{1, 0, 0}, kBlue{0, 0, 1};

/// Opacity 0 on [0, 1000] but for a triangle of `height` and half-width `w` at `centre`, which is
/// also the only place coloured `peak` (green elsewhere).
TransferFunction1D peak(double centre, double height, double w = 10, Rgb colour = kRed) {
    TransferFunction1D tf;
    tf.opacity = {{0, 0}, {centre - w, 0}, {centre, height}, {centre + w, 0}, {1000, 0}};
    tf.color = {{0, kGreen},          {centre - w - 10, kGreen}, {centre - w, colour},
                {centre + w, colour}, {centre + w + 10, kGreen}, {1000, kGreen}};
    return tf;
}

/// The trapezoid integral of the opacity on a dense grid over [lo, hi].
double mass(const TransferFunction1D& tf, double lo = -100, double hi = 1100) {
    double m = 0;
    const double step = 0.05;
    for (double x = lo; x < hi; x += step)
        m += 0.5 * (tf.opacityAt(x) + tf.opacityAt(x + step)) * step;
    return m;
}

/// Local maxima of the opacity above `floor` on a 0.5 grid.
int peaks(const TransferFunction1D& tf, double floor = 0.05) {
    int count = 0;
    for (double x = 0.5; x < 1000; x += 0.5) {
        const double a = tf.opacityAt(x);
        if (a > floor && a > tf.opacityAt(x - 0.5) && a >= tf.opacityAt(x + 0.5)) ++count;
    }
    return count;
}

TEST(Transport, APeakTravelsInsteadOfFading) {
    const TransferFunction1D a = peak(100, 0.8), b = peak(300, 0.8);
    const TransferFunction1D ot = transport(a, b, 0.5);
    EXPECT_EQ(peaks(ot), 1);
    EXPECT_NEAR(0.8, ot.opacityAt(200), 2e-3);
    EXPECT_NEAR(0.4, ot.opacityAt(195), 2e-3);  // the same triangle, half-width 10
    EXPECT_NEAR(0.0, ot.opacityAt(211), 1e-9);
    EXPECT_NEAR(0.0, ot.opacityAt(100), 1e-9);
    EXPECT_NEAR(0.0, ot.opacityAt(300), 1e-9);
    EXPECT_NEAR(8.0, mass(ot), 0.02);  // 0.8 x 10
    // Linear interpolation: two half-height peaks where the keyframes had theirs.
    const TransferFunction1D linear = lerp(a, b, 0.5);
    EXPECT_EQ(peaks(linear), 2);
    EXPECT_NEAR(0.4, linear.opacityAt(100), 1e-9);
    EXPECT_NEAR(0.0, linear.opacityAt(200), 1e-9);
    // The result is a valid, decimated TF.
    EXPECT_NO_THROW(validate(ot));
    EXPECT_LT(ot.opacity.size(), 40u);
    EXPECT_LT(ot.color.size(), 40u);
}

TEST(Transport, MassInterpolatesLinearly) {
    // Equal shapes, heights 0.8 and 0.2 (masses 8 and 2): at t = 0.25 the same triangle at 150
    // with mass 0.75 x 8 + 0.25 x 2 = 6.5, so height 0.65.
    const TransferFunction1D h = transport(peak(100, 0.8), peak(300, 0.2), 0.25);
    EXPECT_EQ(peaks(h), 1);
    EXPECT_NEAR(6.5, mass(h), 0.02);
    EXPECT_NEAR(0.65, h.opacityAt(150), 2e-3);
    EXPECT_NEAR(0.325, h.opacityAt(145), 2e-3);
    // Half-widths 10 and 30 at height 0.8 (masses 8 and 24): at t = 0.5 half-width 20, mass 16,
    // height 16 / 20 = 0.8 at 200.
    const TransferFunction1D w = transport(peak(100, 0.8, 10), peak(300, 0.8, 30), 0.5);
    EXPECT_NEAR(16.0, mass(w), 0.04);
    EXPECT_NEAR(0.8, w.opacityAt(200), 2e-3);
    EXPECT_NEAR(0.4, w.opacityAt(190), 2e-3);
    EXPECT_NEAR(0.0, w.opacityAt(221), 1e-9);
    for (const OpacityPoint& p : w.opacity) {
        EXPECT_GE(p.alpha, 0.0);
        EXPECT_LE(p.alpha, 1.0);
    }
}

TEST(Transport, ColourTravelsWithTheMass) {
    const TransferFunction1D ot =
        transport(peak(100, 0.8, 10, kRed), peak(300, 0.8, 10, kBlue), 0.5);
    const Rgb c = ot.colorAt(200);
    EXPECT_NEAR(0.5, c[0], 1e-3);
    EXPECT_NEAR(0.0, c[1], 1e-3);
    EXPECT_NEAR(0.5, c[2], 1e-3);
    // Linear interpolation mixes the colours found at 200: green in both keyframes.
    EXPECT_NEAR(1.0, lerp(peak(100, 0.8, 10, kRed), peak(300, 0.8, 10, kBlue), 0.5).colorAt(200)[1],
                1e-6);
}

TEST(Transport, EndsReproduceTheKeyframes) {
    // Two separated features (a gap inside the support) against a plateau that reaches the end
    // of the domain (constant beyond it).
    TransferFunction1D a;
    a.opacity = {{-200, 0}, {-100, 0.5}, {0, 0.5}, {50, 0}, {400, 0}, {450, 0.9}, {500, 0}};
    a.color = {{-200, {1, 0.5f, 0.2f}}, {500, {0.2f, 0.4f, 1}}};
    TransferFunction1D b;
    b.opacity = {{100, 0}, {300, 0.3}, {900, 0.7}};
    b.color = {{100, {0.9f, 0.9f, 0.8f}}, {900, {1, 1, 1}}};
    const TransferFunction1D t0 = transport(a, b, 0.0), t1 = transport(a, b, 1.0);
    for (double x = -300; x <= 1000; x += 0.25) {
        EXPECT_NEAR(a.opacityAt(x), t0.opacityAt(x), 1e-3) << x;
        EXPECT_NEAR(b.opacityAt(x), t1.opacityAt(x), 1e-3) << x;
    }
    // Where the keyframe is visible its colour is reproduced too.
    for (double x : {-150.0, 0.0, 450.0}) EXPECT_NEAR(a.colorAt(x)[2], t0.colorAt(x)[2], 1e-3);
    for (double t : {0.1, 0.5, 0.9}) {
        const TransferFunction1D m = transport(a, b, t);
        EXPECT_NO_THROW(validate(m)) << t;
        EXPECT_NEAR((1 - t) * mass(a, -200, 900) + t * mass(b, -200, 900), mass(m, -200, 900), 0.5)
            << t;
    }
}

TEST(Transport, AKeyframeWithoutMassFadesLinearly) {
    TransferFunction1D empty;
    empty.opacity = {{0, 0}, {1000, 0}};
    empty.color = {{0, kGreen}, {1000, kGreen}};
    const TransferFunction1D b = peak(300, 0.8);
    const TransferFunction1D m = transport(empty, b, 0.25);
    for (double x : {0.0, 295.0, 300.0, 305.0, 600.0})
        EXPECT_NEAR(0.25 * b.opacityAt(x), m.opacityAt(x), 1e-12) << x;
    EXPECT_NEAR(0.75 * 0 + 0.25 * 1.0, m.colorAt(300)[0], 1e-6);  // green to red, linearly
    EXPECT_NEAR(0.75 * b.opacityAt(300), transport(b, empty, 0.25).opacityAt(300), 1e-12);
}

TEST(Transport, TwoDWidgetsAreMatchedByLeastDistance) {
    TriangleWidget w;
    w.width = 100;
    w.height = 50;
    TransferFunction2D a, b;
    for (double v : {100.0, 500.0}) {
        w.value = v;
        a.widgets.push_back(w);
    }
    // b lists its widgets the other way round and has one more, far away.
    for (double v : {520.0, 90.0, 900.0}) {
        w.value = v;
        w.rgb = {0, 0, 1};
        w.maxOpacity = 0.5;
        b.widgets.push_back(w);
    }
    const WidgetMatching match = matchWidgets(a, b);
    ASSERT_EQ(match.matched.size(), 2u);
    EXPECT_EQ(match.matched[0], (std::pair<int, int>{0, 1}));
    EXPECT_EQ(match.matched[1], (std::pair<int, int>{1, 0}));
    EXPECT_TRUE(match.unmatchedA.empty());
    EXPECT_EQ(match.unmatchedB, std::vector<int>{2});
    const TransferFunction2D m = transport(a, b, 0.5);
    ASSERT_EQ(m.widgets.size(), 3u);
    EXPECT_NEAR(95.0, m.widgets[0].value, 1e-12);
    EXPECT_NEAR(510.0, m.widgets[1].value, 1e-12);
    EXPECT_NEAR(0.75, m.widgets[1].maxOpacity, 1e-12);  // 1 -> 0.5
    EXPECT_NEAR(0.5, m.widgets[1].rgb[0], 1e-6);        // white -> blue
    EXPECT_NEAR(900.0, m.widgets[2].value, 1e-12);      // fading in where it is
    EXPECT_NEAR(0.25, m.widgets[2].maxOpacity, 1e-12);
    // The other way round, a's extra widget fades out; the shorter list may come first.
    const TransferFunction2D back = transport(b, a, 0.25);
    ASSERT_EQ(back.widgets.size(), 3u);
    EXPECT_NEAR(0.75 * 520 + 0.25 * 500, back.widgets[0].value, 1e-12);
    EXPECT_NEAR(0.75 * 0.5, back.widgets[2].maxOpacity, 1e-12);
    // Gradient extent counts too: of two widgets at one value, the one of matching height wins.
    TransferFunction2D low, high;
    w.value = 300;
    w.height = 10;
    low.widgets = {w};
    w.height = 90;
    high.widgets = {w};
    w.height = 80;
    high.widgets.push_back(w);
    w.value = 310;
    w.height = 12;
    high.widgets.push_back(w);
    EXPECT_EQ(matchWidgets(low, high).matched[0], (std::pair<int, int>{0, 2}));
    EXPECT_THROW(transport(TransferFunction{peak(100, 0.8)}, TransferFunction{a}, 0.5), InputError);
}

}  // namespace
}  // namespace tfs::timeline
