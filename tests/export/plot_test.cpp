// The labelled line plots: tick values, and that the labels and legend are drawn where the
// layout puts them.
#include "tfs/export/plot.h"

#include <gtest/gtest.h>

namespace tfs::video {
namespace {

TEST(Plot, NiceTicksAreRoundStepsCoveringTheRange) {
    const auto unit = niceTicks(0, 1, 5);
    ASSERT_EQ(unit.size(), 6u);
    for (int i = 0; i <= 5; ++i) EXPECT_NEAR(unit[i], 0.2 * i, 1e-12);
    EXPECT_EQ(niceTicks(0, 4.83, 5), (std::vector<double>{0, 1, 2, 3, 4}));
    EXPECT_EQ(niceTicks(1, 10, 9), (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
    const auto wide = niceTicks(0, 37, 5);  // raw step 7.4 -> 10
    EXPECT_EQ(wide, (std::vector<double>{0, 10, 20, 30}));
}

int darkPixels(const Image& img, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) n += img.pixel(x, y)[0] < 128;
    return n;
}

TEST(Plot, DrawsLabelsTicksAndALegend) {
    PlotAxes axes;
    axes.title = std::string("Title");  // a literal assign trips GCC 12's -Wrestrict false alarm
    axes.yLabel = std::string("S");
    PlotSeries s{{0.2, 0.8, 0.5}, {200, 30, 30}, false, "curve"};
    const Image labelled = plot({s}, axes, 400, 240);
    s.label.clear();
    PlotAxes bare;
    bare.xLabel.clear();
    const Image plain = plot({s}, bare, 400, 240);
    ASSERT_EQ(labelled.width, 400);
    ASSERT_EQ(labelled.height, 240);
    // Title strip, y-label strip, x-label strip, legend column: ink only when labelled.
    EXPECT_GT(darkPixels(labelled, 100, 8, 300, 26), 10);
    EXPECT_GT(darkPixels(labelled, 4, 100, 20, 140), 5);
    EXPECT_GT(darkPixels(labelled, 100, 222, 300, 240), 10);
    EXPECT_GT(darkPixels(labelled, 360, 30, 400, 60), 5);
    EXPECT_EQ(darkPixels(plain, 100, 0, 300, 12), 0);
    EXPECT_EQ(darkPixels(plain, 4, 100, 20, 140), 0);
    EXPECT_EQ(darkPixels(plain, 100, 222, 300, 240), 0);
    // Tick values left of the y axis in both.
    EXPECT_GT(darkPixels(plain, 20, 14, 52, 200), 10);
}

}  // namespace
}  // namespace tfs::video
