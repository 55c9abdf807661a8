// The comparison video's layout and file.
#include "tfs/export/comparison.h"

#include <gtest/gtest.h>

#include "export_fixture.h"
#include "tfs/core/error.h"
#include "tfs/export/video_reader.h"

namespace tfs::video {
namespace {

class Comparison : public fixture::ExportTest {};

bool anyDark(const Image& image, int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            if (image.pixel(x, y)[0] < 128) return true;
    return false;
}

TEST_F(Comparison, FramePutsTitlesPanelsAndPlotInPlace) {
    Image left(47, 47), right(47, 47), chart(60, 20);
    std::fill(left.rgb.begin(), left.rgb.end(), 10);
    std::fill(right.rgb.begin(), right.rgb.end(), 200);
    std::fill(chart.rgb.begin(), chart.rgb.end(), 90);
    const text::Font title(12), caption(captionFontHeight(47));
    const Image f =
        comparisonFrame(left, right, chart, {"Bone", 1.0}, 0.5, {true, true}, title, caption);
    EXPECT_EQ(f.width % 2, 0);
    EXPECT_EQ(f.height % 2, 0);
    EXPECT_GE(f.width, 2 * 47);
    // The titles sit in the white header above the panels: dark text pixels on both halves.
    int top = 0;
    while (top < f.height && f.pixel(2, top)[0] != 10) ++top;
    ASSERT_LT(top, f.height) << "left panel not found";
    EXPECT_TRUE(anyDark(f, 0, 0, 47, top));
    EXPECT_TRUE(anyDark(f, f.width - 47, 0, f.width, top));
    EXPECT_EQ(f.pixel(f.width - 48 + 2, top + 2)[0], 200);  // the right panel beside it
    // The plot below the panels.
    bool plot = false;
    for (int y = top + 47; y < f.height && !plot; ++y) plot = f.pixel(f.width / 2, y)[0] == 90;
    EXPECT_TRUE(plot);
}

TEST_F(Comparison, WritesOneVideoOfBothTweens) {
    timeline::Animation an = animation(3);
    const timeline::Sequence lin = tween(an);
    const timeline::Sequence other = tween(an);
    ComparisonSettings s;
    s.encoder.fps = an.fps;
    s.encoder.preset = "ultrafast";
    const std::vector<double> d = timeline::frameDurations(an, lin);
    const int written =
        writeComparison(an, lin, other, Image(120, 60), d, dir_ / "comparison.mp4", s);
    const VideoInfo info = probeVideo(dir_ / "comparison.mp4");
    EXPECT_EQ(info.frames, written);
    EXPECT_GE(info.width, 2 * 48);
    EXPECT_GT(info.height, 48 + 60);
    timeline::Sequence shorter = other;
    shorter.frames.pop_back();
    EXPECT_THROW(writeComparison(an, lin, shorter, Image(8, 8), d, dir_ / "bad.mp4", s),
                 InputError);
    EXPECT_FALSE(std::filesystem::exists(dir_ / "bad.mp4"));
}

}  // namespace
}  // namespace tfs::video
