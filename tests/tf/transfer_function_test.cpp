#include "tfs/tf/transfer_function.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tfs/core/error.h"

namespace tfs {
namespace {

constexpr double kEps = 1e-12;  // double arithmetic on short expressions
constexpr float kEpsF = 1e-6f;  // results stored as float

TransferFunction1D threePoints() {
    TransferFunction1D tf;
    tf.color = {{0.0, {0.0f, 0.0f, 0.0f}}, {1.0, {1.0f, 0.5f, 0.0f}}, {3.0, {0.0f, 1.0f, 1.0f}}};
    tf.opacity = {{0.0, 0.0}, {1.0, 0.8}, {3.0, 0.2}};
    return tf;
}

void expectRgb(const Rgb& got, float r, float g, float b) {
    EXPECT_NEAR(got[0], r, kEpsF);
    EXPECT_NEAR(got[1], g, kEpsF);
    EXPECT_NEAR(got[2], b, kEpsF);
}

TEST(TransferFunction1D, InterpolatesLinearlyBetweenPoints) {
    const TransferFunction1D tf = threePoints();
    expectRgb(tf.colorAt(0.5), 0.5f, 0.25f, 0.0f);
    expectRgb(tf.colorAt(2.0), 0.5f, 0.75f, 0.5f);
    expectRgb(tf.colorAt(1.0), 1.0f, 0.5f, 0.0f);
    EXPECT_NEAR(tf.opacityAt(0.25), 0.2, kEps);
    EXPECT_NEAR(tf.opacityAt(2.5), 0.35, kEps);
    EXPECT_NEAR(tf.opacityAt(3.0), 0.2, kEps);
}

TEST(TransferFunction1D, IsConstantBeyondTheEnds) {
    const TransferFunction1D tf = threePoints();
    expectRgb(tf.colorAt(-100.0), 0.0f, 0.0f, 0.0f);
    expectRgb(tf.colorAt(1e9), 0.0f, 1.0f, 1.0f);
    EXPECT_NEAR(tf.opacityAt(-1.0), 0.0, kEps);
    EXPECT_NEAR(tf.opacityAt(4.0), 0.2, kEps);
}

TEST(TransferFunction1D, SinglePointIsConstantEverywhere) {
    TransferFunction1D tf;
    tf.color = {{5.0, {0.1f, 0.2f, 0.3f}}};
    tf.opacity = {{-2.0, 0.4}};
    for (double x : {-1e6, -2.0, 5.0, 1e6}) {
        expectRgb(tf.colorAt(x), 0.1f, 0.2f, 0.3f);
        EXPECT_NEAR(tf.opacityAt(x), 0.4, kEps);
    }
}

TEST(TransferFunction1D, RepeatedXIsARightContinuousStep) {
    TransferFunction1D tf;
    tf.color = {{0.0, {0, 0, 0}}, {1.0, {0, 0, 0}}, {1.0, {1, 1, 1}}, {2.0, {1, 1, 1}}};
    tf.opacity = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {2.0, 1.0}};
    EXPECT_NO_THROW(validate(tf, "step"));
    EXPECT_NEAR(tf.opacityAt(0.999), 0.0, kEps);
    EXPECT_NEAR(tf.opacityAt(1.0), 1.0, kEps);
    EXPECT_NEAR(tf.opacityAt(1.5), 1.0, kEps);
    expectRgb(tf.colorAt(0.5), 0.0f, 0.0f, 0.0f);
    expectRgb(tf.colorAt(1.0), 1.0f, 1.0f, 1.0f);
}

TEST(TransferFunction1D, EmptyListsEvaluateToTransparentBlack) {
    const TransferFunction1D tf{.color = {}, .opacity = {}};
    expectRgb(tf.colorAt(0.0), 0.0f, 0.0f, 0.0f);
    EXPECT_EQ(tf.opacityAt(0.0), 0.0);
}

// value 10, top width 4 at height 2, true triangle: halfWidth(g) = g.
TriangleWidget triangle() {
    return {.value = 10.0, .width = 4.0, .height = 2.0, .baseWidth = 0.0, .maxOpacity = 0.8};
}

TEST(TriangleWidget, FullOpacityOnTheCentreLine) {
    const TriangleWidget w = triangle();
    EXPECT_NEAR(w.opacityAt(10.0, 1.0), 0.8, kEps);
    EXPECT_NEAR(w.opacityAt(10.0, 2.0), 0.8, kEps);
}

TEST(TriangleWidget, RampsLinearlyToZeroAtTheSides) {
    const TriangleWidget w = triangle();
    EXPECT_NEAR(w.opacityAt(10.5, 1.0), 0.4, kEps);  // halfway to the edge at g = 1
    EXPECT_NEAR(w.opacityAt(9.5, 1.0), 0.4, kEps);
    EXPECT_NEAR(w.opacityAt(11.0, 1.0), 0.0, kEps);  // on the edge
    EXPECT_NEAR(w.opacityAt(11.5, 2.0), 0.2, kEps);  // 3/4 of the way out at the top
    EXPECT_EQ(w.opacityAt(13.0, 1.0), 0.0);
}

TEST(TriangleWidget, ZeroAboveHeightAndBelowZeroGradient) {
    const TriangleWidget w = triangle();
    EXPECT_EQ(w.opacityAt(10.0, 2.0001), 0.0);
    EXPECT_EQ(w.opacityAt(10.0, -0.1), 0.0);
}

TEST(TriangleWidget, ApexHasZeroWidth) {
    const TriangleWidget w = triangle();
    EXPECT_NEAR(w.opacityAt(10.0, 0.0), 0.8, kEps);
    EXPECT_EQ(w.opacityAt(10.001, 0.0), 0.0);
}

TEST(TriangleWidget, BaseWidthWidensTheBottom) {
    // halfWidth(g) = 1 + g at height 1, width 4, base 2.
    const TriangleWidget w{.value = 0.0, .width = 4.0, .height = 1.0, .baseWidth = 2.0};
    EXPECT_NEAR(w.opacityAt(0.5, 0.0), 0.5, kEps);
    EXPECT_NEAR(w.opacityAt(0.75, 0.5), 0.5, kEps);
    EXPECT_NEAR(w.opacityAt(-1.0, 1.0), 0.5, kEps);
}

TEST(TransferFunction2D, CombinesOpacityAndWeightsColour) {
    TransferFunction2D tf;
    tf.widgets = {
        {.value = 0.0, .width = 2.0, .height = 1.0, .rgb = {1, 0, 0}, .maxOpacity = 0.5},
        {.value = 1.0, .width = 2.0, .height = 1.0, .rgb = {0, 0, 1}, .maxOpacity = 1.0},
    };
    // At (0.5, 1): a1 = 0.5 * (1 - 0.5) = 0.25, a2 = 1 * (1 - 0.5) = 0.5.
    const auto rgba = tf.rgbaAt(0.5, 1.0);
    EXPECT_NEAR(rgba[3], 1.0 - 0.75 * 0.5, kEpsF);
    EXPECT_NEAR(rgba[0], 0.25 / 0.75, kEpsF);
    EXPECT_NEAR(rgba[1], 0.0, kEpsF);
    EXPECT_NEAR(rgba[2], 0.5 / 0.75, kEpsF);
    EXPECT_NEAR(tf.opacityAt(0.5, 1.0), 0.625, kEps);
}

TEST(TransferFunction2D, OutsideEveryWidgetIsTransparentBlack) {
    TransferFunction2D tf;
    tf.widgets = {{.value = 0.0, .width = 2.0, .height = 1.0}};
    const auto rgba = tf.rgbaAt(5.0, 0.5);
    for (float c : rgba) EXPECT_EQ(c, 0.0f);
    EXPECT_EQ(tf.opacityAt(5.0, 0.5), 0.0);
}

TEST(TransferFunction2D, StackedOpaqueWidgetsNeverExceedOne) {
    TransferFunction2D tf;
    for (int i = 0; i < 10; ++i) tf.widgets.push_back({.value = 0.0, .maxOpacity = 0.9});
    EXPECT_NEAR(tf.opacityAt(0.0, 0.5), 1.0 - std::pow(0.1, 10), kEps);
    EXPECT_LE(tf.rgbaAt(0.0, 0.5)[3], 1.0f);
}

// Runs validate and returns the message, or "" when it did not throw.
template <typename Tf>
std::string validationError(const Tf& tf) {
    try {
        validate(tf, "x.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Validate1D, AcceptsAGoodTransferFunction) {
    EXPECT_EQ(validationError(threePoints()), "");
    EXPECT_EQ(validationError(TransferFunction(threePoints())), "");
}

TEST(Validate1D, RejectsEachKindOfBadValue) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    struct Case {
        const char* name;
        void (*spoil)(TransferFunction1D&, double, double);
        const char* expected;
    };
    const Case cases[] = {
        {"nan x", [](TransferFunction1D& t, double n, double) { t.color[1].x = n; }, "finite"},
        {"inf alpha", [](TransferFunction1D& t, double, double i) { t.opacity[2].alpha = i; },
         "finite"},
        {"decreasing", [](TransferFunction1D& t, double, double) { t.opacity[2].x = 0.5; },
         "sorted"},
        {"empty colour", [](TransferFunction1D& t, double, double) { t.color.clear(); }, "empty"},
        {"empty opacity", [](TransferFunction1D& t, double, double) { t.opacity.clear(); },
         "empty"},
        {"red > 1", [](TransferFunction1D& t, double, double) { t.color[0].rgb[0] = 1.5f; },
         "outside [0, 1]"},
        {"alpha < 0", [](TransferFunction1D& t, double, double) { t.opacity[0].alpha = -0.1; },
         "outside [0, 1]"},
        {"midpoint nan", [](TransferFunction1D& t, double n, double) { t.opacity[0].midpoint = n; },
         "midpoint"},
        {"sharpness > 1", [](TransferFunction1D& t, double, double) { t.opacity[1].sharpness = 2; },
         "sharpness"},
    };
    for (const Case& c : cases) {
        TransferFunction1D tf = threePoints();
        c.spoil(tf, nan, inf);
        const std::string msg = validationError(tf);
        EXPECT_EQ(msg.rfind("x.json: ", 0), 0u) << c.name << ": " << msg;
        EXPECT_NE(msg.find(c.expected), std::string::npos) << c.name << ": " << msg;
    }
}

TEST(Validate2D, RejectsEachKindOfBadWidget) {
    struct Case {
        const char* name;
        void (*spoil)(TriangleWidget&);
        const char* expected;
    };
    const Case cases[] = {
        {"zero width", [](TriangleWidget& w) { w.width = 0.0; }, "width"},
        {"negative height", [](TriangleWidget& w) { w.height = -1.0; }, "height"},
        {"negative base", [](TriangleWidget& w) { w.baseWidth = -0.5; }, "baseWidth"},
        {"base wider than top", [](TriangleWidget& w) { w.baseWidth = 5.0; }, "baseWidth"},
        {"nan value", [](TriangleWidget& w) { w.value = std::nan(""); }, "finite"},
        {"colour > 1", [](TriangleWidget& w) { w.rgb[2] = 1.01f; }, "blue"},
        {"opacity > 1", [](TriangleWidget& w) { w.maxOpacity = 1.5; }, "opacity"},
    };
    for (const Case& c : cases) {
        TransferFunction2D tf;
        tf.widgets = {triangle(), triangle()};
        EXPECT_EQ(validationError(tf), "");
        c.spoil(tf.widgets[1]);
        const std::string msg = validationError(TransferFunction(tf));
        EXPECT_EQ(msg.rfind("x.json: widget 1", 0), 0u) << c.name << ": " << msg;
        EXPECT_NE(msg.find(c.expected), std::string::npos) << c.name << ": " << msg;
    }
    EXPECT_NE(validationError(TransferFunction2D{}).find("no widgets"), std::string::npos);
}

}  // namespace
}  // namespace tfs
