// `tfstudio-cli select` and `viewpoint`: masks that come out right, and the bad-input contract.
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace tfs::test {
namespace {

using SelectTest = CliTest;

Image diskImage(int n) {
    Image img(n, n);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const bool in = std::hypot(x - n / 2.0, y - n / 2.0) < n / 4.0;
            auto* p = img.pixel(x, y);
            p[0] = in ? 230 : 20, p[1] = in ? 180 : 30, p[2] = in ? 90 : 40;
        }
    return img;
}

Mask strokes(int n, int x0, int y0, int x1, int y1) {
    Mask m(n, n);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) m.values[y * n + x] = 255;
    return m;
}

TEST_F(SelectTest, RectWritesTheRectangle) {
    writePng(dir_ / "img.png", diskImage(64));
    const auto r = run("select rect " + quote(dir_ / "img.png") + " --rect 4,8,20,10 -o " +
                       quote(dir_ / "m.png"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readMaskPng(dir_ / "m.png").count(), 200u);
}

TEST_F(SelectTest, LazySnappingRecoversTheDisk) {
    writePng(dir_ / "img.png", diskImage(64));
    writePng(dir_ / "fg.png", strokes(64, 28, 28, 36, 36));
    writePng(dir_ / "bg.png", strokes(64, 0, 0, 64, 4));
    const auto r =
        run("select lazy " + quote(dir_ / "img.png") + " --fg " + quote(dir_ / "fg.png") +
            " --bg " + quote(dir_ / "bg.png") + " -o " + quote(dir_ / "m.png"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const double area = std::acos(-1.0) * 16 * 16;
    EXPECT_NEAR(double(readMaskPng(dir_ / "m.png").count()), area, 0.1 * area);
}

TEST_F(SelectTest, BadInputsExitTwoWithOneLine) {
    writePng(dir_ / "img.png", diskImage(64));
    writePng(dir_ / "small.png", strokes(32, 0, 0, 8, 8));
    writePng(dir_ / "none.png", Mask(64, 64));
    writePng(dir_ / "bg.png", strokes(64, 0, 0, 64, 4));
    const auto out = dir_ / "m.png";
    // Strokes of the wrong size; no foreground strokes.
    expectBadInput(
        run("select lazy " + quote(dir_ / "img.png") + " --fg " + quote(dir_ / "small.png") +
            " --bg " + quote(dir_ / "bg.png") + " -o " + quote(out)),
        "small.png", out);
    expectBadInput(
        run("select lazy " + quote(dir_ / "img.png") + " --fg " + quote(dir_ / "none.png") +
            " --bg " + quote(dir_ / "bg.png") + " -o " + quote(out)),
        "no foreground strokes", out);
    // Fewer than two scissors points; a point outside the image.
    expectBadInput(
        run("select scissors " + quote(dir_ / "img.png") + " --points \"10,10\" -o " + quote(out)),
        "point", out);
    expectBadInput(run("select scissors " + quote(dir_ / "img.png") +
                       " --points \"10,10;80,10;30,40\" -o " + quote(out)),
                   "80", out);
}

TEST_F(SelectTest, ViewpointPrintsACameraAndRejectsAMissingTf) {
    const auto vol = sphere(24);
    const auto t =
        tf("t.json", R"([{"Name":"t","ColorSpace":"RGB","RGBPoints":[0,1,1,1,1000,1,1,1],)"
                     R"("Points":[400,0,0.5,0,600,1,0.5,0]}])");
    const auto r = run("viewpoint " + quote(vol) + " --tf " + quote(t) + " --candidates 8 --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j.dump().find("azimuth") != std::string::npos) << r.out;
    expectBadInput(run("viewpoint " + quote(vol) + " --tf " + quote(dir_ / "missing.json")),
                   "missing.json");
    // Clipping: a corner of air leaves nothing to rank; a box off the volume is refused.
    const std::string ranked = "viewpoint " + quote(vol) + " --tf " + quote(t) + " --candidates 8";
    ASSERT_EQ(run(ranked + " --clip 1,0,0,5").exitCode, 0);
    expectBadInput(run(ranked + " --crop 0,2,0,2,0,2"), "clipping keeps");
    expectBadInput(run(ranked + " --crop 500,501,0,1,0,1"), "outside the volume");
}

}  // namespace
}  // namespace tfs::test
