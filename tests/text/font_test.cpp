// The FreeType text layer: measured extents agree with what is drawn, alignment and clipping.
#include "tfs/text/font.h"

#include <gtest/gtest.h>

#include "tfs/core/error.h"

namespace tfs::text {
namespace {

// Bounding box of pixels that differ from the background.
struct Box {
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
    [[nodiscard]] bool empty() const { return x1 < 0; }
};

Box inkBox(const Image& image, std::uint8_t background) {
    Box b;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (image.pixel(x, y)[0] != background) {
                b.x0 = std::min(b.x0, x);
                b.y0 = std::min(b.y0, y);
                b.x1 = std::max(b.x1, x);
                b.y1 = std::max(b.y1, y);
            }
    return b;
}

Image blank(int w, int h, std::uint8_t v = 255) {
    Image image(w, h);
    std::fill(image.rgb.begin(), image.rgb.end(), v);
    return image;
}

TEST(Font, WiderTextMeasuresWider) {
    const Font font(16);
    EXPECT_EQ(0, font.measure("").width);
    const int one = font.measure("M").width, two = font.measure("MM").width;
    EXPECT_GT(one, 5);
    EXPECT_NEAR(2 * one, two, 1);  // monospaced in count, not in kind: same glyph twice
    EXPECT_GE(font.measure("Bone").ascent, 10);
    EXPECT_LE(font.measure("Bone").height(), 24);
}

TEST(Font, InkStaysInsideTheMeasuredBox) {
    const Font font(20);
    Image image = blank(200, 60);
    const int width = font.draw(image, 10, 40, "Skull", {0, 0, 0});
    EXPECT_EQ(font.measure("Skull").width, width);
    const Box b = inkBox(image, 255);
    ASSERT_FALSE(b.empty());
    EXPECT_GE(b.x0, 10);
    EXPECT_LE(b.x1, 10 + width + 1);
    EXPECT_GE(b.y0, 40 - font.measure("Skull").ascent);
    EXPECT_LE(b.y1, 40);  // no descenders in "Skull"
}

TEST(Font, CentredAndRightAlignedTextEndWhereAsked) {
    const Font font(16);
    Image centred = blank(200, 40), right = blank(200, 40);
    font.draw(centred, 100, 30, "Brain", {0, 0, 0}, Align::Center);
    font.draw(right, 190, 30, "Brain", {0, 0, 0}, Align::Right);
    const Box c = inkBox(centred, 255), r = inkBox(right, 255);
    EXPECT_NEAR(100.0, (c.x0 + c.x1) / 2.0, 3.0);
    EXPECT_NEAR(190.0, r.x1, 3.0);
}

TEST(Font, ColourIsBlendedByCoverage) {
    const Font font(32);
    Image image = blank(120, 50, 0);
    font.draw(image, 5, 40, "H", {200, 100, 50});
    int full = 0, partial = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            if (p[0] == 200) ++full;
            if (p[0] > 0 && p[0] < 200) ++partial;
            // Every pixel is the colour scaled by one coverage value: channel ratios hold.
            EXPECT_NEAR(p[0] / 2.0, p[1], 1.0);
        }
    EXPECT_GT(full, 50);    // the stems are solid
    EXPECT_GT(partial, 0);  // and the edges anti-aliased
}

TEST(Font, DrawingOffTheImageIsClipped) {
    const Font font(16);
    Image image = blank(20, 10);
    font.draw(image, -30, 8, "Long caption text", {0, 0, 0});
    EXPECT_FALSE(inkBox(image, 255).empty());
    font.draw(image, 15, 100, "below", {0, 0, 0});
    // No out-of-bounds write (the asan preset checks), and the part inside is drawn.
    EXPECT_EQ(20 * 10 * 3u, image.rgb.size());
}

TEST(Font, VerticalTextIsTallerThanWide) {
    const Font font(16);
    Image image = blank(60, 200);
    font.drawVertical(image, 30, 100, "Similarity", {0, 0, 0});
    const Box b = inkBox(image, 255);
    ASSERT_FALSE(b.empty());
    EXPECT_GT(b.y1 - b.y0, 3 * (b.x1 - b.x0));
    EXPECT_NEAR(100.0, (b.y0 + b.y1) / 2.0, 4.0);
}

TEST(Font, InvalidUtf8IsDrawnNotRejected) {
    const Font font(16);
    EXPECT_GT(font.measure("a\xff"
                           "b")
                  .width,
              font.measure("ab").width);
    EXPECT_GT(font.measure("\xc3\xa9").width, 0);  // U+00E9, two bytes, one glyph
    EXPECT_LT(font.measure("\xc3\xa9").width, font.measure("ee").width);
}

TEST(Font, MissingFontFileIsAnError) {
    EXPECT_THROW(Font(16, "/no/such/font.ttf"), Error);
    EXPECT_THROW(Font(1), Error);
}

}  // namespace
}  // namespace tfs::text
