// Mask shapes, algebra, feathering and PNG round trips, against counts known in closed form.
#include "tfs/selection/masks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_paths.h"
#include "tfs/core/error.h"

namespace tfs {
namespace {

std::uint8_t at(const Mask& m, int x, int y) { return m.values[std::size_t(y) * m.width + x]; }

TEST(Masks, EllipseAreaMatchesPiAB) {
    const Mask m = ellipseMask(200, 160, {20, 30, 120, 80});  // semi-axes 60 and 40
    const double area = std::numbers::pi * 60 * 40;
    // Pixel centres inside the ellipse: the count is within a perimeter's worth of the area.
    EXPECT_NEAR(double(m.count()), area, 0.01 * area);
    EXPECT_EQ(at(m, 80, 70), 255);  // centre
    EXPECT_EQ(at(m, 21, 31), 0);    // the box's corner is outside the ellipse
}

TEST(Masks, EllipseClipsAndRejectsEmptyBoxes) {
    const Mask m = ellipseMask(50, 50, {-50, -50, 100, 100});  // centre at the image's corner
    const double quarter = std::numbers::pi * 50 * 50 / 4;
    EXPECT_NEAR(double(m.count()), quarter, 0.02 * quarter);
    EXPECT_THROW(ellipseMask(50, 50, {10, 10, 0, 5}), InputError);
    EXPECT_THROW(ellipseMask(50, 50, {60, 60, 10, 10}), InputError);
}

TEST(Masks, StrokeCoversTheBrushWidthAlongTheLine) {
    const Mask m = strokeMask(100, 100, {{10, 50}, {90, 50}}, 3);
    // A 7-pixel-wide band 80 px long plus round caps.
    EXPECT_GE(m.count(), 81u * 7u);
    EXPECT_LE(m.count(), 81u * 7u + 40u);
    EXPECT_EQ(at(m, 50, 47), 255);
    EXPECT_EQ(at(m, 50, 53), 255);
    EXPECT_EQ(at(m, 50, 55), 0);
    const Mask dot = strokeMask(20, 20, {{5, 5}}, 0);
    EXPECT_EQ(dot.count(), 1u);
    EXPECT_THROW(strokeMask(20, 20, {}, 2), InputError);
    EXPECT_THROW(strokeMask(20, 20, {{1, 1}}, -1), InputError);
}

TEST(Masks, AlgebraOnHardMasksIsSetAlgebra) {
    const Mask a = rectangleMask(40, 40, {0, 0, 20, 40});   // left half: 800 px
    const Mask b = rectangleMask(40, 40, {10, 0, 20, 40});  // middle: 800 px, 400 shared
    EXPECT_EQ(combineMasks(a, b, MaskOp::Add).count(), 1200u);
    EXPECT_EQ(combineMasks(a, b, MaskOp::Intersect).count(), 400u);
    EXPECT_EQ(combineMasks(a, b, MaskOp::Subtract).count(), 400u);
    EXPECT_EQ(complementMask(a).count(), 800u);
    EXPECT_DOUBLE_EQ(maskIoU(a, b), 400.0 / 1200.0);
    EXPECT_DOUBLE_EQ(maskIoU(Mask(5, 5), Mask(5, 5)), 1.0);
    EXPECT_THROW(combineMasks(a, Mask(20, 20), MaskOp::Add), InputError);
    EXPECT_THROW(maskIoU(a, Mask(20, 20)), InputError);
}

TEST(Masks, AlgebraOnGreyLevelsIsFuzzy) {
    Mask a(1, 1, 200), b(1, 1, 100);
    EXPECT_EQ(combineMasks(a, b, MaskOp::Add).values[0], 200);
    EXPECT_EQ(combineMasks(a, b, MaskOp::Intersect).values[0], 100);
    EXPECT_EQ(combineMasks(a, b, MaskOp::Subtract).values[0], 155);
    EXPECT_EQ(complementMask(a).values[0], 55);
}

TEST(Masks, FeatherRampsAcrossTheBoundaryAndThresholdsBack) {
    const Mask hard = ellipseMask(120, 120, {20, 20, 80, 80});
    const int radius = 6;
    const Mask soft = featherMask(hard, radius);
    // Thresholding at 128 gives back exactly the hard mask.
    EXPECT_EQ(thresholdMask(soft).values, hard.values);
    // The ramp: full well inside, zero well outside, linear in between (row through the centre,
    // boundary between x = 19 and x = 20).
    EXPECT_EQ(at(soft, 60, 60), 255);
    EXPECT_EQ(at(soft, 10, 60), 0);
    EXPECT_NEAR(at(soft, 20, 60), 127.5 + 127.5 * 0.5 / radius, 2.0);
    EXPECT_NEAR(at(soft, 17, 60), 127.5 - 127.5 * 2.5 / radius, 2.0);
    // Non-zero (what the metrics select) grows by about the radius.
    EXPECT_GT(soft.count(), hard.count());
    EXPECT_EQ(featherMask(hard, 0).values, hard.values);
    EXPECT_THROW(featherMask(hard, -1), InputError);
}

TEST(Masks, SaveLoadRoundTrips) {
    const auto dir = test::scratchDir();
    const Mask hard = combineMasks(ellipseMask(64, 48, {4, 4, 40, 30}),
                                   rectangleMask(64, 48, {30, 20, 30, 25}), MaskOp::Add);
    saveMask(dir / "hard.png", hard);
    EXPECT_EQ(readMaskPng(dir / "hard.png").values, hard.values);
    EXPECT_EQ(loadSoftMask(dir / "hard.png").values, hard.values);
    const Mask soft = featherMask(hard, 4);
    saveMask(dir / "soft.png", soft);
    EXPECT_EQ(loadSoftMask(dir / "soft.png").values, soft.values);
    // The edit specs read masks thresholded at > 127: a feathered mask reads as the hard one.
    EXPECT_EQ(readMaskPng(dir / "soft.png").values, hard.values);
    EXPECT_THROW(loadSoftMask(dir / "missing.png"), InputError);
}

}  // namespace
}  // namespace tfs
