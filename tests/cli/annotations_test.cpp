// --orientation-marker and --scale-bar in `render` and `export`: drawn only when asked, for
// each frame's own camera, above the caption band; one notice where they cannot be right.
#include "tfs/render/annotations.h"

#include "cli_harness.h"
#include "tfs/core/views.h"
#include "tfs/export/overlay.h"
#include "tfs/io/volume_io.h"

namespace tfs::test {
namespace {

class AnnotationCli : public CliTest {
  protected:
    fs::path oriented() { return writeOrientedBall(dir_); }
    /// Pixels where the two images differ.
    static int differing(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
        int n = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                n += a.pixel(x, y)[0] != b.pixel(x, y)[0] || a.pixel(x, y)[1] != b.pixel(x, y)[1];
        return n;
    }
};

TEST_F(AnnotationCli, RenderDrawsTheMarkerAndBarAtTheEdgesOnlyWhenAsked) {
    const fs::path volume = oriented();
    const std::string tf = quote(this->tf("t.json", kInteriorTf));
    const std::string base = "render " + quote(volume) + " --tf " + tf + " --size 160 -o ";
    RunResult r = run(base + quote(dir_ / "plain.png"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = run(base + quote(dir_ / "marked.png") + " --orientation-marker --scale-bar");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");  // an oriented, orthographic view: nothing to say
    const Image plain = readPng(dir_ / "plain.png"), marked = readPng(dir_ / "marked.png");
    // The same image drawn on by the library for the anterior view the CLI defaults to.
    const Volume loaded = loadVolume(volume);
    const Camera anterior = viewCamera(loaded, NamedView::Anterior);
    Image expected = plain;
    Annotations a;
    a.orientationMarker = a.scaleBar = true;
    drawAnnotations(expected, loaded, anterior, a, text::Font(annotationFontHeight(160, 160)));
    EXPECT_EQ(expected.rgb, marked.rgb);
    EXPECT_EQ(edgeLabels(loaded, anterior).left, "R");
    EXPECT_GT(differing(plain, marked, 0, 60, 20, 100), 5);       // R at the left
    EXPECT_GT(differing(plain, marked, 100, 140, 160, 160), 20);  // the bar, bottom right
    EXPECT_EQ(differing(plain, marked, 30, 30, 130, 130), 0);     // the render itself untouched
}

TEST_F(AnnotationCli, NoticesOnceForPerspectiveAndForAVolumeWithoutFrame) {
    const fs::path volume = sphere(16);  // no patient frame
    const fs::path png = dir_ / "p.png";
    const RunResult r =
        run("render " + quote(volume) + " --tf " + quote(tf("t.json", kInteriorTf)) +
            " --size 48 --perspective " + "--orientation-marker --scale-bar -o " + quote(png));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(lineCount(r.err), 2) << r.err;
    EXPECT_NE(r.err.find("has no patient frame; the letters name the volume axes"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("scale bar: not drawn on this perspective view"), std::string::npos)
        << r.err;
}

TEST_F(AnnotationCli, ExportDrawsThemForEachFramesCameraAboveTheCaptions) {
    const fs::path volume = oriented();
    tf("interior.json", kInteriorTf);
    tf("edge.json", kEdgeTf);
    const fs::path project = dir_ / "project.json";
    // The camera turns from the anterior to the left view: the letters at the sides change.
    writeText(project, R"({"version": 1, "volume": "ball.nhdr", "size": [96, 96], "fps": 10,
        "camera": {"view": "anterior"},
        "keyframes": [{"tf": "interior.json", "label": "Front"},
                      {"tf": "edge.json", "label": "Side", "camera": {"view": "left"}}],
        "segments": [{"method": "linear", "frames": 3}]})");
    const std::string base =
        "export " + quote(project) + " -q --codec png --captions --no-cache -o ";
    RunResult r = run(base + quote(dir_ / "plain"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = run(base + quote(dir_ / "marked") + " --orientation-marker --scale-bar");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const Volume loaded = loadVolume(volume);
    Annotations a;
    a.orientationMarker = a.scaleBar = true;
    a.bottomMargin = 96 - video::captionBand(96, 96).top;
    const text::Font font(annotationFontHeight(96, 96));
    const std::pair<const char*, NamedView> ends[] = {{"frame_00000.png", NamedView::Anterior},
                                                      {"frame_00003.png", NamedView::Left}};
    for (const auto& [name, view] : ends) {
        Image expected = readPng(dir_ / "plain" / name);
        drawAnnotations(expected, loaded, viewCamera(loaded, view), a, font);
        EXPECT_EQ(expected.rgb, readPng(dir_ / "marked" / name).rgb) << name;
    }
    EXPECT_EQ(edgeLabels(loaded, viewCamera(loaded, NamedView::Left)).left, "A");
}

}  // namespace
}  // namespace tfs::test
