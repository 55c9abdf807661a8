// Captions and the progress bar: where they draw, and how the caption follows the keyframes.
#include "tfs/export/overlay.h"

#include <gtest/gtest.h>

#include <random>

#include "export_fixture.h"

namespace tfs::video {
namespace {

Image noise(int w, int h, unsigned seed) {
    Image image(w, h);
    std::mt19937 rng(seed);
    for (auto& v : image.rgb) v = static_cast<std::uint8_t>(rng() % 256);
    return image;
}

/// Rows in which any pixel differs.
std::vector<int> changedRows(const Image& a, const Image& b) {
    std::vector<int> rows;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            if (!std::equal(a.pixel(x, y), a.pixel(x, y) + 3, b.pixel(x, y))) {
                rows.push_back(y);
                break;
            }
    return rows;
}

TEST(Overlay, CaptionChangesPixelsOnlyInTheCaptionBand) {
    const Image before = noise(64, 64, 7);
    Image after = before;
    const text::Font font(captionFontHeight(64));
    drawCaption(after, {"Bone", 1.0}, font);
    const Band band = captionBand(64, 64);
    ASSERT_LT(band.top, band.bottom);
    const std::vector<int> rows = changedRows(before, after);
    ASSERT_FALSE(rows.empty());
    for (int y : rows) {
        EXPECT_GE(y, band.top);
        EXPECT_LT(y, band.bottom);
    }
    // Most of the band changed (darkened strip), so the caption is readable on any frame.
    EXPECT_GT(static_cast<int>(rows.size()), (band.bottom - band.top) * 3 / 4);
}

TEST(Overlay, LongCaptionShrinksToFitTheFrame) {
    Image image(128, 128);  // black: the darkened strip stays black, only text is lit
    const text::Font font(captionFontHeight(128));
    ASSERT_GT(font.measure("Skull under translucent skin").width, 128);
    drawCaption(image, {"Skull under translucent skin", 1.0}, font);
    const Band band = captionBand(128, 128);
    int lit = 0, left = 128, right = -1;
    for (int y = band.top; y < band.bottom; ++y)
        for (int x = 0; x < 128; ++x)
            if (image.pixel(x, y)[0] > 0) {
                ++lit;
                left = std::min(left, x);
                right = std::max(right, x);
            }
    EXPECT_GT(lit, 50);
    EXPECT_GT(left, 0);
    EXPECT_LT(right, 127);
}

TEST(Overlay, InvisibleCaptionLeavesTheImageAlone) {
    const Image before = noise(48, 40, 3);
    Image after = before;
    const text::Font font(captionFontHeight(40));
    drawCaption(after, {"Bone", 0.0}, font);
    drawCaption(after, {"", 1.0}, font);
    EXPECT_EQ(after.rgb, before.rgb);
}

TEST(Overlay, HalfFadedCaptionLiesBetweenNoneAndFull) {
    const Image before(64, 64);  // black
    Image half = before, full = before;
    const text::Font font(captionFontHeight(64));
    drawCaption(half, {"Skin", 0.5}, font);
    drawCaption(full, {"Skin", 1.0}, font);
    long sumHalf = 0, sumFull = 0;
    for (std::size_t i = 0; i < before.rgb.size(); ++i)
        sumHalf += half.rgb[i], sumFull += full.rgb[i];
    EXPECT_GT(sumHalf, 0);
    EXPECT_NEAR(static_cast<double>(sumHalf) / sumFull, 0.5, 0.02);
}

TEST(Overlay, ProgressBarFillsItsFractionOfTheBottomBand) {
    const Image before = noise(100, 90, 5);
    Image after = before;
    drawProgressBar(after, 0.25);
    const Band bar = progressBand(100, 90);
    EXPECT_EQ(bar.bottom, 90);
    for (int y : changedRows(before, after)) EXPECT_GE(y, bar.top);
    const std::uint8_t* filled = after.pixel(24, bar.top);
    const std::uint8_t* empty = after.pixel(25, bar.top);
    EXPECT_NE(filled[0], empty[0]);
    EXPECT_EQ(after.pixel(0, bar.top)[0], filled[0]);
    EXPECT_EQ(after.pixel(99, 89)[0], empty[0]);
    // The caption band sits above the bar.
    EXPECT_EQ(captionBand(100, 90).bottom, bar.top);
}

TEST(Overlay, ProgressFractionsAreIntervalMiddles) {
    const std::vector<double> f = progressFractions({1.0, 2.0, 1.0});
    ASSERT_EQ(f.size(), 3u);
    EXPECT_NEAR(f[0], 0.125, 1e-12);
    EXPECT_NEAR(f[1], 0.5, 1e-12);
    EXPECT_NEAR(f[2], 0.875, 1e-12);
}

class CaptionTrack : public fixture::ExportTest {};

TEST_F(CaptionTrack, KeyframesShowTheirLabelAndInBetweensFade) {
    const timeline::Animation an = animation(4);
    const timeline::Sequence seq = tween(an);
    const std::vector<Caption> c = captionTrack({"Alpha", "Beta", "Gamma"}, seq);
    ASSERT_EQ(c.size(), 9u);  // k0, 3 in-betweens, k1, 3 in-betweens, k2
    EXPECT_EQ(c[0].text, "Alpha");
    EXPECT_DOUBLE_EQ(c[0].opacity, 1.0);
    EXPECT_EQ(c[1].text, "Alpha");
    EXPECT_NEAR(c[1].opacity, 0.5, 1e-12);  // step 1 of 4
    EXPECT_NEAR(c[2].opacity, 0.0, 1e-12);  // the middle: nothing
    EXPECT_EQ(c[3].text, "Beta");
    EXPECT_NEAR(c[3].opacity, 0.5, 1e-12);
    EXPECT_EQ(c[4].text, "Beta");
    EXPECT_DOUBLE_EQ(c[4].opacity, 1.0);
    EXPECT_EQ(c[5].text, "Beta");
    EXPECT_EQ(c[8].text, "Gamma");
    EXPECT_DOUBLE_EQ(c[8].opacity, 1.0);
}

}  // namespace
}  // namespace tfs::video
