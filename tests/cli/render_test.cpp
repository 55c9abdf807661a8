// `tfstudio-cli render`: image size, content, the cached path, and the bad-input contract for
// volumes, TF files and output paths.
#include "cli_harness.h"

namespace tfs::test {
namespace {

using RenderTest = CliTest;

// Pixels that differ from `bg` in any channel.
std::size_t nonBackground(const Image& img, std::uint8_t bg = 0) {
    std::size_t n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const auto* p = img.pixel(x, y);
            n += p[0] != bg || p[1] != bg || p[2] != bg;
        }
    return n;
}

TEST_F(RenderTest, SquareSize) {
    const auto out = dir_ / "out.png";
    const RunResult r = run("render " + quote(sphere()) + " --tf " +
                            quote(tf("a.json", kInteriorTf)) + " --size 64 -o " + quote(out));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("out.png"), std::string::npos) << r.out;
    const Image img = readPng(out);
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 64);
    // The sphere (radius 0.3 n, an ellipsoid of 10.8 x 7.2 x 14.4 mm) projects to a few percent
    // of the view when the view fits the volume's 62 mm diagonal; the corner is empty space and
    // shows the black background.
    EXPECT_GT(nonBackground(img), 64u * 64u / 50u);
    EXPECT_LT(nonBackground(img), 64u * 64u / 2u);
    const auto* corner = img.pixel(0, 0);
    EXPECT_EQ(corner[0] + corner[1] + corner[2], 0);
    EXPECT_TRUE(tempLeftovers(dir_).empty());
}

TEST_F(RenderTest, WidthByHeightAndBackground) {
    const auto out = dir_ / "wide.png";
    const RunResult r =
        run("render " + quote(sphere()) + " --tf " + quote(tf("a.json", kInteriorTf)) +
            " --size 80x48 --background '#ffffff' -o " + quote(out));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Image img = readPng(out);
    EXPECT_EQ(img.width, 80);
    EXPECT_EQ(img.height, 48);
    EXPECT_GT(nonBackground(img, 255), 80u * 48u / 50u);
    const auto* corner = img.pixel(79, 47);
    EXPECT_EQ(corner[0] + corner[1] + corner[2], 3 * 255);
}

// A named size is the library's (tfs/core/frame_sizes.h) and frames like any WxH: the sphere
// spans the same rows as in a square image of that height, centred, the sides background.
TEST_F(RenderTest, NamedSizesAndWideFramingWithoutStretching) {
    const auto wide = dir_ / "720p.png", square = dir_ / "square.png";
    const std::string common =
        "render " + quote(sphere()) + " --tf " + quote(tf("a.json", kInteriorTf)) + " --size ";
    ASSERT_EQ(run(common + "720p -o " + quote(wide)).exitCode, 0);
    ASSERT_EQ(run(common + "720 -o " + quote(square)).exitCode, 0);
    const Image w = readPng(wide), s = readPng(square);
    EXPECT_EQ(w.width, 1280);
    EXPECT_EQ(w.height, 720);
    const auto extent = [](const Image& img) {  // first/last non-black column and row
        int x0 = img.width, x1 = -1, y0 = img.height, y1 = -1;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                const auto* p = img.pixel(x, y);
                if (p[0] + p[1] + p[2] == 0) continue;
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y),
                y1 = std::max(y1, y);
            }
        return std::array<int, 4>{x0, x1, y0, y1};
    };
    const auto ew = extent(w), es = extent(s);
    ASSERT_GE(es[1], 0);
    EXPECT_NEAR(ew[3] - ew[2], es[3] - es[2], 2);  // same height
    EXPECT_NEAR(ew[1] - ew[0], es[1] - es[0], 2);  // and the same width: not stretched
    EXPECT_NEAR((ew[0] + ew[1]) / 2.0, 640, 2);    // centred, background at both sides
    fs::remove(wide);
    expectBadInput(run(common + "1080i -o " + quote(wide)), "1080p, 720p, square-1080, 4k", wide);
}

TEST_F(RenderTest, CachedPathMatchesDirect) {
    const auto volume = sphere();
    const auto tfPath = tf("b.json", kEdgeTf);
    const std::string common = "render " + quote(volume) + " --tf " + quote(tfPath) +
                               " --size 64 --azimuth 30 --elevation 20 -o ";
    const RunResult direct = run(common + quote(dir_ / "direct.png"));
    const RunResult cached = run(common + quote(dir_ / "cached.png") + " --cached");
    ASSERT_EQ(direct.exitCode, 0) << direct.err;
    ASSERT_EQ(cached.exitCode, 0) << cached.err;
    const Image a = readPng(dir_ / "direct.png");
    const Image b = readPng(dir_ / "cached.png");
    ASSERT_GT(nonBackground(a), 64u * 64u / 50u);
    EXPECT_LT(compareImages(a, b).meanAbs, 1.0);
}

TEST_F(RenderTest, MissingVolumeWritesNothing) {
    const auto out = dir_ / "out.png";
    const auto volume = dir_ / "absent.nrrd";
    expectBadInput(run("render " + quote(volume) + " --tf " + quote(tf("a.json", kInteriorTf)) +
                       " --size 32 -o " + quote(out)),
                   volume.string(), out);
}

TEST_F(RenderTest, TruncatedVolumeWritesNothing) {
    const auto header = sphere();
    fs::resize_file(dir_ / "sphere.raw", 4000);
    const auto out = dir_ / "out.png";
    expectBadInput(run("render " + quote(header) + " --tf " + quote(tf("a.json", kInteriorTf)) +
                       " --size 32 -o " + quote(out)),
                   "sphere.raw", out);
}

struct BadTf {
    const char* name;
    const char* json;
};

TEST_F(RenderTest, BadTfFilesWriteNothing) {
    const BadTf cases[] = {
        {"not-json.json", R"([{"RGBPoints": [0, 1, 0, 0, )"},
        {"nan-literal.json", R"([{"RGBPoints": [0, 1, 0, 0, NaN, 1, 1, 1]}])"},
        {"nan-string.json", R"([{"RGBPoints": [0, 1, 0, 0, "NaN", 1, 1, 1]}])"},
        {"unsorted-rgb.json", R"([{"RGBPoints": [500, 1, 0, 0, 100, 1, 1, 1]}])"},
        {"unsorted-opacity.json",
         R"([{"RGBPoints": [0, 1, 0, 0, 1000, 1, 1, 1], "Points": [800, 0, 0.5, 0, 200, 1, 0.5, 0]}])"},
        {"colour-range.json", R"([{"RGBPoints": [0, 1.5, 0, 0]}])"},
        {"not-a-preset.json", R"({"colors": [1, 2, 3]})"},
    };
    const auto volume = sphere();
    const auto out = dir_ / "out.png";
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        const auto path = tf(c.name, c.json);
        expectBadInput(
            run("render " + quote(volume) + " --tf " + quote(path) + " --size 32 -o " + quote(out)),
            path.string(), out);
    }
    const auto missing = dir_ / "missing-tf.json";
    expectBadInput(
        run("render " + quote(volume) + " --tf " + quote(missing) + " --size 32 -o " + quote(out)),
        missing.string(), out);
}

TEST_F(RenderTest, FailedRenderKeepsAnEarlierOutput) {
    const auto out = dir_ / "out.png";
    writeText(out, "earlier result");
    const auto bad = tf("bad.json", "[{");
    expectBadInput(
        run("render " + quote(sphere()) + " --tf " + quote(bad) + " --size 32 -o " + quote(out)),
        bad.string());
    EXPECT_EQ(readText(out), "earlier result");
}

TEST_F(RenderTest, UnwritableOutput) {
    const auto volume = sphere();
    const auto tfPath = tf("a.json", kInteriorTf);
    const std::string common = "render " + quote(volume) + " --tf " + quote(tfPath) + " --size 32 ";
    // A folder that does not exist, and a "folder" that is a regular file. (chmod cannot make a
    // folder unwritable for root, so neither relies on permissions.)
    const auto missingFolder = dir_ / "no-such-folder" / "out.png";
    expectBadInput(run(common + "-o " + quote(missingFolder)), missingFolder.string(),
                   missingFolder);
    writeText(dir_ / "plain-file", "x");
    const auto underFile = dir_ / "plain-file" / "out.png";
    expectBadInput(run(common + "-o " + quote(underFile)), underFile.string());
}

TEST_F(RenderTest, OutputIsAnExistingFolder) {
    // The final rename fails; the temporary must be cleaned up and the message give the reason.
    fs::create_directories(dir_ / "taken.png");
    const RunResult r =
        run("render " + quote(sphere()) + " --tf " + quote(tf("a.json", kInteriorTf)) +
            " --size 32 -o " + quote(dir_ / "taken.png"));
    expectBadInput(r, (dir_ / "taken.png").string());
    EXPECT_EQ(r.err.find("Success"), std::string::npos) << "reason lost: " << r.err;
    EXPECT_TRUE(fs::is_directory(dir_ / "taken.png"));
    EXPECT_TRUE(tempLeftovers(dir_).empty());
}

TEST_F(RenderTest, BadSizeAndBackground) {
    const auto out = dir_ / "out.png";
    const std::string common = "render " + quote(sphere()) + " --tf " +
                               quote(tf("a.json", kInteriorTf)) + " -o " + quote(out) + " ";
    for (const char* size : {"0", "abc", "64x", "16385", "12.5"}) {
        SCOPED_TRACE(size);
        expectBadInput(run(common + "--size " + quote(std::string(size))), "--size", out);
    }
    for (const char* bg : {"1,1", "2,0,0", "#zzzzzz"}) {
        SCOPED_TRACE(bg);
        expectBadInput(run(common + "--size 32 --background " + quote(std::string(bg))),
                       "--background", out);
    }
}

TEST_F(RenderTest, ClipPlaneKeepsTheHalfItFaces) {
    // The phantom spans 0..34.5 mm in x; the plane x >= 17.25 (its middle) keeps the image's
    // right half as it was and leaves the left half background.
    const std::string common = "render " + quote(sphere()) + " --tf " +
                               quote(tf("a.json", kInteriorTf)) + " --size 64 -o ";
    ASSERT_EQ(run(common + quote(dir_ / "full.png")).exitCode, 0);
    const RunResult r = run(common + quote(dir_ / "cut.png") + " --clip 1,0,0,17.25 --cap");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Image full = readPng(dir_ / "full.png"), cut = readPng(dir_ / "cut.png");
    std::size_t leftLit = 0, rightDiff = 0, rightLit = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const auto* c = cut.pixel(x, y);
            const bool lit = c[0] || c[1] || c[2];
            if (x < 32) {
                leftLit += lit;
            } else {
                rightLit += lit;
                rightDiff += c[0] != full.pixel(x, y)[0];
            }
        }
    EXPECT_EQ(0u, leftLit);
    EXPECT_EQ(0u, rightDiff);
    EXPECT_GT(rightLit, 20u);
    // A crop box keeping the same half gives the same image (a box face cut, the same cap).
    const RunResult b =
        run(common + quote(dir_ / "box.png") + " --crop 17.25,40,-1,30,-1,50 --cap --cached");
    ASSERT_EQ(b.exitCode, 0) << b.err;
    EXPECT_LE(compareImages(cut, readPng(dir_ / "box.png")).maxAbs, 12);
}

TEST_F(RenderTest, BadClippingIsOneLineExitTwoNothingWritten) {
    const auto out = dir_ / "out.png";
    const std::string common = "render " + quote(sphere()) + " --tf " +
                               quote(tf("a.json", kInteriorTf)) + " --size 32 -o " + quote(out) +
                               " ";
    for (const char* clip : {"0,0,0,1", "1,0,nan,1", "1,0,0", "a,b,c,d", "1,0,0,inf"}) {
        SCOPED_TRACE(clip);
        expectBadInput(run(common + "--clip " + quote(std::string(clip))), "--clip", out);
    }
    // Inverted, malformed, and outside the volume's 0..34.5 x 0..23 x 0..46 mm.
    for (const char* crop : {"10,5,0,20,0,40", "1,2,3", "40,50,0,20,0,40", "0,30,0,nan,0,40"}) {
        SCOPED_TRACE(crop);
        expectBadInput(run(common + "--crop " + quote(std::string(crop))), "--crop", out);
    }
    std::string seven;
    for (int i = 0; i < 7; ++i) seven += " --clip 0,0,1," + std::to_string(i);
    expectBadInput(run(common + seven), "--clip", out);
}

}  // namespace
}  // namespace tfs::test
