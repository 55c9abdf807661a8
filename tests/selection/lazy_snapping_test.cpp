// Lazy snapping recovers a known object from a few strokes, and refines with more.
#include "tfs/selection/lazy_snapping.h"

#include <gtest/gtest.h>

#include "synthetic_images.h"
#include "tfs/core/error.h"
#include "tfs/selection/masks.h"

namespace tfs {
namespace {

// An orange, noisy disk on a dark blue striped background, 256 px.
test::DiskScene scene() {
    return test::diskScene(256, 120, 136, 70, {200, 120, 60}, {40, 50, 90}, 30, 7);
}

Mask strokes(int size, const std::vector<std::vector<PixelPoint>>& lines, int radius = 2) {
    Mask m(size, size);
    for (const auto& l : lines) m = combineMasks(m, strokeMask(size, size, l, radius), MaskOp::Add);
    return m;
}

TEST(LazySnapping, AFewStrokesRecoverTheDisk) {
    const auto s = scene();
    // Two strokes inside the disk, two outside it (none touches the boundary).
    const Mask fg = strokes(256, {{{90, 130}, {150, 140}}, {{120, 100}, {115, 170}}});
    const Mask bg = strokes(256, {{{10, 10}, {240, 20}}, {{230, 60}, {220, 240}}});
    const Mask m = lazySnap(s.image, fg, bg);
    EXPECT_GE(maskIoU(m, s.truth), 0.9);
}

TEST(LazySnapping, OverlappingColoursStillSnap) {
    // Disk and background means 40 levels apart with +-70 noise per channel: many single pixels
    // look like the other side; the cut's smoothness term keeps the regions whole.
    const auto s = test::diskScene(256, 120, 136, 70, {140, 120, 100}, {100, 100, 120}, 70, 7);
    const Mask fg = strokes(256, {{{90, 130}, {150, 140}}, {{120, 100}, {115, 170}}});
    const Mask bg = strokes(256, {{{10, 10}, {240, 20}}, {{230, 60}, {220, 240}}});
    EXPECT_GE(maskIoU(lazySnap(s.image, fg, bg), s.truth), 0.9);
}

TEST(LazySnapping, MoreStrokesRefineIncrementally) {
    // The disk's right half is green, nearer the background's colour than the orange half: a
    // stroke on the orange half alone leaves the green half out; a second stroke on it adds it.
    auto s = scene();
    for (int y = 0; y < 256; ++y)
        for (int x = s.cx; x < 256; ++x)
            if (s.truth.values[std::size_t(y) * 256 + x]) {
                std::uint8_t* p = s.image.pixel(x, y);
                p[0] = 60, p[1] = 160, p[2] = 80;
            }
    LazySnapping tool(s.image);
    const Mask fg = strokes(256, {{{70, 136}, {110, 136}}, {{100, 100}, {100, 170}}});
    const Mask bg = strokes(256, {{{10, 10}, {240, 20}}, {{230, 60}, {220, 240}}});
    const double first = maskIoU(tool.update(fg, bg), s.truth);
    const Mask green = strokes(256, {{{140, 110}, {160, 160}}});
    const double second = maskIoU(tool.update(green, Mask()), s.truth);
    EXPECT_LT(first, 0.75);  // about half the disk
    EXPECT_GE(second, 0.9);
}

TEST(LazySnapping, BadStrokesThrowAndChangeNothing) {
    const auto s = scene();
    LazySnapping tool(s.image);
    const Mask fg = strokes(256, {{{90, 130}, {150, 140}}});
    const Mask bg = strokes(256, {{{10, 10}, {240, 20}}});
    EXPECT_THROW(tool.update(Mask(128, 128, 255), bg), InputError);  // wrong size
    EXPECT_THROW(tool.update(Mask(256, 256), bg), InputError);       // no foreground
    EXPECT_THROW(tool.update(fg, Mask()), InputError);               // no background
    EXPECT_TRUE(tool.mask().empty());
    const Mask good = tool.update(fg, bg);
    EXPECT_THROW(tool.update(Mask(10, 10, 255), Mask()), InputError);
    EXPECT_EQ(tool.mask().values, good.values);
    EXPECT_THROW(LazySnapping{Image()}, InputError);
}

}  // namespace
}  // namespace tfs
