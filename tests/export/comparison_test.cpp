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
    // Three panels of grey levels 10, 120 and 200, 47 px wide, 8 px apart.
    std::vector<Image> panels(3, Image(47, 47));
    const std::uint8_t grey[3] = {10, 120, 200};
    for (int k = 0; k < 3; ++k) std::fill(panels[k].rgb.begin(), panels[k].rgb.end(), grey[k]);
    Image chart(60, 20);
    std::fill(chart.rgb.begin(), chart.rgb.end(), 90);
    const text::Font title(12), caption(captionFontHeight(47));
    const std::vector<std::string> titles{"A", "B", "C"};
    const Image f =
        comparisonFrame(panels, titles, chart, {"Bone", 1.0}, 0.5, {true, true}, title, caption);
    EXPECT_EQ(f.width % 2, 0);
    EXPECT_EQ(f.height % 2, 0);
    EXPECT_EQ(f.width, 3 * 47 + 2 * 8 + 1);  // 157, padded to even
    // The titles sit in the white header above the panels: dark text pixels over each column.
    int top = 0;
    while (top < f.height && f.pixel(2, top)[0] != 10) ++top;
    ASSERT_LT(top, f.height) << "left panel not found";
    for (int k = 0; k < 3; ++k) {
        const int x0 = k * (47 + 8);
        EXPECT_TRUE(anyDark(f, x0, 0, x0 + 47, top)) << k;
        EXPECT_EQ(f.pixel(x0 + 2, top + 2)[0], grey[k]) << k;  // the panel in its column
        if (k < 2) {
            EXPECT_EQ(f.pixel(x0 + 47 + 2, top + 2)[0], 255) << k;  // the gap beside it
        }
    }
    // The plot below the panels.
    bool plot = false;
    for (int y = top + 47; y < f.height && !plot; ++y) plot = f.pixel(f.width / 2, y)[0] == 90;
    EXPECT_TRUE(plot);
    panels[2] = Image(46, 47);
    EXPECT_THROW(comparisonFrame(panels, titles, chart, {}, 0, {}, title, caption), Error);
    EXPECT_THROW(comparisonFrame({}, {}, chart, {}, 0, {}, title, caption), Error);
    EXPECT_STREQ(columnTitle(timeline::TweenMethod::OptimalTransport), kTransportLabel);
}

TEST_F(Comparison, WritesOneVideoOfThreeTweens) {
    timeline::Animation an = animation(3);
    const timeline::Sequence lin = tween(an);
    const timeline::Sequence other = tween(an);
    ComparisonSettings s;
    s.encoder.fps = an.fps;
    s.encoder.preset = "ultrafast";
    const std::vector<double> d = timeline::frameDurations(an, lin);
    const int written = writeComparison(an, {{"a", &lin}, {"b", &other}, {"c", &other}},
                                        Image(120, 60), d, dir_ / "comparison.mp4", s);
    const VideoInfo info = probeVideo(dir_ / "comparison.mp4");
    EXPECT_EQ(info.frames, written);
    EXPECT_EQ(info.width, 3 * 48 + 2 * 8);
    EXPECT_GT(info.height, 48 + 60);
    timeline::Sequence shorter = other;
    shorter.frames.pop_back();
    EXPECT_THROW(writeComparison(an, {{"a", &lin}, {"b", &other}, {"c", &shorter}}, Image(8, 8), d,
                                 dir_ / "bad.mp4", s),
                 InputError);
    EXPECT_THROW(writeComparison(an, {}, Image(8, 8), d, dir_ / "bad.mp4", s), InputError);
    EXPECT_FALSE(std::filesystem::exists(dir_ / "bad.mp4"));
}

}  // namespace
}  // namespace tfs::video
