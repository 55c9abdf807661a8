// `tfstudio-cli similarity`: known scores on drawn images, --json, and the bad-input contract.
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace tfs::test {
namespace {

using SimilarityTest = CliTest;

// A white disk on black: its contour is the only edge.
Image disk(int w, int h, double cx, double cy, double r) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (std::hypot(x - cx, y - cy) <= r) {
                auto* p = img.pixel(x, y);
                p[0] = p[1] = p[2] = 255;
            }
    return img;
}

Image uniform(int w, int h, std::uint8_t v) {
    Image img(w, h);
    std::fill(img.rgb.begin(), img.rgb.end(), v);
    return img;
}

Mask maskOf(int w, int h, int x0, int y0, int x1, int y1) {
    Mask m(w, h);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) m.values[static_cast<std::size_t>(y) * w + x] = 255;
    return m;
}

double parseScore(const RunResult& r) {
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(lineCount(r.out), 1) << r.out;
    return std::stod(r.out);
}

TEST_F(SimilarityTest, IdenticalImagesScoreOne) {
    writePng(dir_ / "a.png", disk(48, 48, 24, 24, 12));
    EXPECT_NEAR(
        parseScore(run("similarity " + quote(dir_ / "a.png") + " " + quote(dir_ / "a.png"))), 1.0,
        1e-6);
}

TEST_F(SimilarityTest, DisjointContoursScoreZero) {
    // The source's contour lies far (> 10 px) from the target's everywhere: nothing matches.
    writePng(dir_ / "target.png", disk(96, 48, 20, 24, 10));
    writePng(dir_ / "source.png", disk(96, 48, 76, 24, 10));
    EXPECT_NEAR(parseScore(run("similarity " + quote(dir_ / "target.png") + " " +
                               quote(dir_ / "source.png"))),
                0.0, 1e-6);
}

TEST_F(SimilarityTest, MaskRestrictsTheSourceEdges) {
    // Target holds only the left disk; the source both. Unmasked, half the source edges match;
    // masked to the left half, all do.
    const Image target = disk(96, 48, 24, 24, 10);
    Image source = target;
    const Image right = disk(96, 48, 72, 24, 10);
    for (std::size_t i = 0; i < source.rgb.size(); ++i)
        source.rgb[i] = std::max(source.rgb[i], right.rgb[i]);
    writePng(dir_ / "t.png", target);
    writePng(dir_ / "s.png", source);
    writePng(dir_ / "m.png", maskOf(96, 48, 0, 0, 48, 48));
    const std::string common = "similarity " + quote(dir_ / "t.png") + " " + quote(dir_ / "s.png");
    EXPECT_NEAR(parseScore(run(common + " --metric contour")), 0.5, 0.02);
    for (const char* metric : {"contour", "edge"})
        EXPECT_NEAR(
            parseScore(run(common + " --metric " + metric + " --mask " + quote(dir_ / "m.png"))),
            1.0, 1e-6)
            << metric;
}

TEST_F(SimilarityTest, JsonOutput) {
    writePng(dir_ / "a.png", disk(48, 48, 24, 24, 12));
    const RunResult r =
        run("similarity --json " + quote(dir_ / "a.png") + " " + quote(dir_ / "a.png"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out;
    EXPECT_NEAR(j["similarity"].get<double>(), 1.0, 1e-6);
    EXPECT_EQ(j["metric"], "edge");
    // A radius-12 disk's contour is about 2 pi 12 = 75 pixels long.
    EXPECT_GT(j["source_edge_pixels"].get<double>(), 50);
    EXPECT_LT(j["source_edge_pixels"].get<double>(), 160);
    EXPECT_EQ(j["mask_pixels"].get<double>(), 48 * 48);
}

TEST_F(SimilarityTest, OtherMetricsAcceptIdenticalImages) {
    writePng(dir_ / "a.png", disk(48, 48, 24, 24, 12));
    for (const char* metric : {"contour-paper", "ssim", "hybrid"}) {
        SCOPED_TRACE(metric);
        EXPECT_NEAR(parseScore(run("similarity --metric " + std::string(metric) + " " +
                                   quote(dir_ / "a.png") + " " + quote(dir_ / "a.png"))),
                    1.0, 1e-3);
    }
}

TEST_F(SimilarityTest, MismatchedSizes) {
    writePng(dir_ / "t.png", disk(48, 48, 24, 24, 12));
    writePng(dir_ / "s.png", disk(40, 48, 20, 24, 12));
    expectBadInput(run("similarity " + quote(dir_ / "t.png") + " " + quote(dir_ / "s.png")),
                   "t.png");
}

TEST_F(SimilarityTest, EmptyAndWrongSizeMask) {
    writePng(dir_ / "a.png", disk(48, 48, 24, 24, 12));
    writePng(dir_ / "empty.png", Mask(48, 48));
    writePng(dir_ / "small.png", maskOf(32, 32, 0, 0, 32, 32));
    const std::string common = "similarity " + quote(dir_ / "a.png") + " " + quote(dir_ / "a.png");
    expectBadInput(run(common + " --mask " + quote(dir_ / "empty.png")),
                   (dir_ / "empty.png").string());
    expectBadInput(run(common + " --mask " + quote(dir_ / "small.png")),
                   (dir_ / "small.png").string());
}

TEST_F(SimilarityTest, SourceWithoutEdges) {
    writePng(dir_ / "t.png", disk(48, 48, 24, 24, 12));
    writePng(dir_ / "flat.png", uniform(48, 48, 128));
    writePng(dir_ / "black.png", uniform(48, 48, 0));
    // contour needs the source's edges; edge judges a source without contours by its
    // appearance, and refuses only one that is blank (the background).
    expectBadInput(run("similarity --metric contour " + quote(dir_ / "t.png") + " " +
                       quote(dir_ / "flat.png")),
                   (dir_ / "flat.png").string());
    EXPECT_EQ(run("similarity " + quote(dir_ / "t.png") + " " + quote(dir_ / "flat.png")).exitCode,
              0);
    expectBadInput(run("similarity " + quote(dir_ / "t.png") + " " + quote(dir_ / "black.png")),
                   (dir_ / "black.png").string());
    // Edges outside the mask do not count either.
    writePng(dir_ / "corner.png", maskOf(48, 48, 0, 0, 6, 6));
    expectBadInput(run("similarity " + quote(dir_ / "t.png") + " " + quote(dir_ / "t.png") +
                       " --mask " + quote(dir_ / "corner.png")),
                   (dir_ / "t.png").string());
}

TEST_F(SimilarityTest, MissingOrUnreadableImages) {
    writePng(dir_ / "a.png", disk(48, 48, 24, 24, 12));
    writeText(dir_ / "fake.png", "not an image");
    const auto a = quote(dir_ / "a.png");
    expectBadInput(run("similarity " + quote(dir_ / "none.png") + " " + a),
                   (dir_ / "none.png").string());
    expectBadInput(run("similarity " + a + " " + quote(dir_ / "fake.png")),
                   (dir_ / "fake.png").string());
    expectBadInput(run("similarity " + a + " " + a + " --mask " + quote(dir_ / "nomask.png")),
                   (dir_ / "nomask.png").string());
}

TEST_F(SimilarityTest, CorruptPngsAreOneLineWithoutLibpngsOwnMessages) {
    // Issue 17: libpng printed "libpng error/warning: ..." lines before ours.
    writePng(dir_ / "a.png", disk(48, 48, 24, 24, 12));
    const std::string good = readText(dir_ / "a.png");
    const auto a = quote(dir_ / "a.png");
    std::string badCrc = good;
    badCrc[29] = static_cast<char>(badCrc[29] ^ 0xFF);  // IHDR's CRC (bytes 29..32)
    std::string badChunk = good;
    badChunk[37] = static_cast<char>(badChunk[37] ^ 0x20);  // the next chunk's type
    const std::pair<const char*, std::string> cases[] = {
        {"half.png", good.substr(0, good.size() / 2)},
        {"header.png", good.substr(0, 20)},
        {"crc.png", badCrc},
        {"chunk.png", badChunk},
        {"huge.png", [&] {
             std::string t = good;
             t[16] = t[17] = '\x7f';  // an absurd width (and a CRC that no longer fits)
             return t;
         }()}};
    for (const auto& [name, bytes] : cases) {
        writeText(dir_ / name, bytes);
        const RunResult r = run("similarity " + a + " " + quote(dir_ / name));
        expectBadInput(r, (dir_ / name).string());
        EXPECT_EQ(r.err.find("libpng"), std::string::npos) << r.err;
    }
}

TEST_F(SimilarityTest, BadOptionValuesNameTheFlag) {
    writePng(dir_ / "a.png", disk(48, 48, 24, 24, 12));
    const auto common = "similarity " + quote(dir_ / "a.png") + " " + quote(dir_ / "a.png");
    expectBadInput(run(common + " --metric bogus"), "--metric");
    expectBadInput(run(common + " --metric contour-paper --threshold 0"), "--threshold");
}

}  // namespace
}  // namespace tfs::test
