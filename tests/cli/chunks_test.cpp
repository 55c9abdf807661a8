// Chunked work for a farm, end to end on a tiny sphere: `tween --segments`, `export --frames`
// and `export --assemble` split any way give the frames and the video of one local export, and
// their bad input follows the one-line contract.
#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "tfs/export/video_reader.h"

namespace tfs::test {
namespace {

using nlohmann::json;

class ChunksCli : public SphereCliTest {
  protected:
    void SetUp() override {
        SphereCliTest::SetUp();
        // 7 frames: keyframe, 2 linear in-betweens, keyframe, 2 similarity ones, keyframe.
        const json p = {
            {"version", 1},
            {"volume", "sphere.nhdr"},
            {"camera", {{"azimuth", 30}, {"elevation", 15}, {"zoom", 1.0}}},
            {"size", {48, 48}},
            {"fps", 10},
            {"keyframes",
             {{{"tf", "a.json"}, {"label", "inside"}, {"hold", 0.2}},
              {{"tf", "b.json"}, {"label", "edge"}},
              {{"tf", "a.json"}, {"label", "inside again"}}}},
            {"segments",
             {{{"method", "linear"}, {"frames", 3}}, {{"method", "similarity"}, {"frames", 3}}}}};
        project_ = dir_ / "project.json";
        writeText(project_, p.dump(2));
    }

    /// Runs `command PROJECT ARGS` with the tiny GA and the video flags every piece shares.
    RunResult piece(const std::string& command, const std::string& args) {
        return run(command + " " + quote(project_) + " " + args +
                   " --generations 2 --population 8 --seed 3" +
                   (command == "export" ? " -q --preset ultrafast --captions --progress-bar" : ""));
    }

    fs::path project_;
};

/// Every file of a PNG sequence folder, by name.
std::map<std::string, std::string> files(const fs::path& folder) {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::directory_iterator(folder))
        out[e.path().filename().string()] = readText(e.path());
    return out;
}

TEST_F(ChunksCli, AnySplitGivesTheFramesAndTheVideoOfOneLocalRun) {
    const RunResult local = piece(
        "export", "-o " + quote(dir_ / "local.mp4") + " --cache " + quote(dir_ / "local-cache"));
    ASSERT_EQ(local.exitCode, 0) << local.err;
    const RunResult localPng =
        piece("export", "-o " + quote(dir_ / "local-png") + " --codec png --cache " +
                            quote(dir_ / "local-cache"));
    ASSERT_EQ(localPng.exitCode, 0) << localPng.err;

    // Two splits of the same work into their own caches: pieces in a shuffled order, overlapping
    // nothing, the tween solved alone first.
    const std::vector<std::vector<std::string>> splits{{"0-2", "3-3", "4-6"}, {"5-6", "0-4"}};
    for (std::size_t s = 0; s < splits.size(); ++s) {
        const fs::path cache = dir_ / ("cache" + std::to_string(s));
        const RunResult tween = piece("tween", "-o " + quote(dir_ / "tween") + " --cache " +
                                                   quote(cache) + " --segments 0-1");
        ASSERT_EQ(tween.exitCode, 0) << tween.err;
        EXPECT_NE(tween.out.find("segment 0: linear, nothing to solve"), std::string::npos)
            << tween.out;
        EXPECT_NE(tween.out.find("segment 1: similarity, solved"), std::string::npos) << tween.out;
        EXPECT_FALSE(fs::exists(dir_ / "tween" / "metrics.json")) << "--segments writes no frames";
        for (const std::string& range : splits[s]) {
            const RunResult r = piece("export", "-o " + quote(dir_ / "farm.mp4") + " --cache " +
                                                    quote(cache) + " --frames " + range);
            ASSERT_EQ(r.exitCode, 0) << range << ": " << r.err;
            EXPECT_NE(r.out.find("frames " + range + " of 0-6"), std::string::npos) << r.out;
            EXPECT_FALSE(fs::exists(dir_ / "farm.mp4")) << "--frames writes no video";
        }
        const fs::path video = dir_ / ("farm" + std::to_string(s) + ".mp4");
        const RunResult mp4 =
            piece("export", "-o " + quote(video) + " --cache " + quote(cache) + " --assemble");
        ASSERT_EQ(mp4.exitCode, 0) << mp4.err;
        EXPECT_NE(mp4.out.find("(0 rendered, 7 from the frame cache"), std::string::npos)
            << mp4.out;
        const fs::path png = dir_ / ("farm-png" + std::to_string(s));
        const RunResult pngs = piece(
            "export", "-o " + quote(png) + " --codec png --cache " + quote(cache) + " --assemble");
        ASSERT_EQ(pngs.exitCode, 0) << pngs.err;

        EXPECT_EQ(files(png), files(dir_ / "local-png")) << "split " << s;
        const std::vector<Image> a = video::decodeFrames(dir_ / "local.mp4");
        const std::vector<Image> b = video::decodeFrames(video);
        ASSERT_EQ(a.size(), b.size());
        ASSERT_GT(a.size(), 7u);
        for (std::size_t i = 0; i < a.size(); ++i)
            EXPECT_EQ(a[i].rgb, b[i].rgb) << "split " << s << ", video frame " << i;
    }
}

TEST_F(ChunksCli, AssemblyNamesTheFirstMissingFrameOrSegmentAndWritesNothing) {
    const fs::path cache = dir_ / "cache", out = dir_ / "out.mp4";
    // The similarity segment is not solved: the assembly must not solve it.
    expectBadInput(piece("export", "-o " + quote(out) + " --cache " + quote(cache) + " --assemble"),
                   "segment 1 (keyframes 1 -> 2)", out);
    ASSERT_EQ(
        piece("tween", "-o " + quote(dir_ / "t") + " --cache " + quote(cache) + " --segments 1")
            .exitCode,
        0);
    ASSERT_EQ(
        piece("export", "-o " + quote(out) + " --cache " + quote(cache) + " --frames 0-2").exitCode,
        0);
    ASSERT_EQ(
        piece("export", "-o " + quote(out) + " --cache " + quote(cache) + " --frames 5-6").exitCode,
        0);
    const RunResult r =
        piece("export", "-o " + quote(out) + " --cache " + quote(cache) + " --assemble");
    expectBadInput(r, "frame 3 of 0-6 is not in the frame cache", out);
}

TEST_F(ChunksCli, BadRangesAreOneLineErrors) {
    const fs::path out = dir_ / "out.mp4";
    const std::string o = "-o " + quote(out);
    expectBadInput(piece("export", o + " --frames 4-2"), "--frames", out);
    expectBadInput(piece("export", o + " --frames x"), "--frames", out);
    expectBadInput(piece("export", o + " --frames 3-7"), "outside the project's frames 0-6", out);
    expectBadInput(piece("export", o + " --frames 0-1 --no-cache"), "--frames", out);
    const RunResult both = piece("export", o + " --frames 0-1 --assemble");
    EXPECT_EQ(both.exitCode, 2) << both.err;
    expectBadInput(piece("tween", "-o " + quote(dir_ / "t") + " --segments 2"),
                   "outside the project's segments 0-1");
    expectBadInput(piece("compare", "-o " + quote(dir_ / "c") + " --segments 1-0"), "--segments");
    expectBadInput(piece("tween", "-o " + quote(dir_ / "t") + " --segments 0 --no-cache"),
                   "--segments");
    EXPECT_FALSE(fs::exists(dir_ / "t" / ".cache"));
}

}  // namespace
}  // namespace tfs::test
