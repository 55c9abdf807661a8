// Version-2 projects from the command line: a clipping track and a turntable drive `tween`
// and `export`; bad keys are one line, exit 2, nothing written.
#include "cli_harness.h"

namespace tfs::test {
namespace {

class TracksCli : public CliTest {
  protected:
    // The sphere phantom (24 voxels of 1.5 x 1 x 2 mm: x 0..34.5 mm) at 32 px, 1 s at 10 fps,
    // a plane sweeping from x >= 17.25 (the middle) to x >= 34.5 (nothing left) while the
    // camera turns about y; `extra` replaces the clipping track.
    fs::path project(const std::string& clipping = "") {
        const fs::path volume = sphere();
        tf("interior.json", kInteriorTf);
        const fs::path p = dir_ / "cut.json";
        writeText(
            p, R"({"version": 2, "volume": ")" + volume.filename().string() + R"(",
            "size": 32, "fps": 10,
            "tracks": {
              "tf": [{"time": 0, "tf": "interior.json", "method": "linear", "label": "in"},
                     {"time": 1, "tf": "interior.json"}],
              "camera": [{"time": 0, "turntable": {"axis": [0, 1, 0], "degrees": 360}},
                         {"time": 1}],
              "clipping": )" +
                   (clipping.empty()
                        ? R"([{"time": 0, "clipping": {"planes": [[1, 0, 0, 17.25]], "cap": true}},
                           {"time": 1, "clipping": {"planes": [[1, 0, 0, 34.6]], "cap": true}}])"
                        : clipping) +
                   "}}");
        return p;
    }
};

std::size_t lit(const Image& img, int x0, int x1) {
    std::size_t n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = x0; x < x1; ++x) {
            const auto* p = img.pixel(x, y);
            n += p[0] || p[1] || p[2];
        }
    return n;
}

TEST_F(TracksCli, TweenFollowsTheClippingTrackAndTheTurntable) {
    const fs::path out = dir_ / "out";
    const RunResult r = run("tween " + quote(project()) + " -o " + quote(out));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // 10 steps: frames 0..10. Frame 0: the camera at the start, the plane in the middle:
    // the left half of the image is empty, the right half holds the cut sphere.
    const Image first = readPng(out / "frame_0000.png");
    EXPECT_EQ(0u, lit(first, 0, 16));
    EXPECT_GT(lit(first, 16, 32), 10u);
    // The last frame: the plane has passed the whole volume.
    const Image last = readPng(out / "frame_0010.png");
    EXPECT_EQ(0u, lit(last, 0, 32));
    EXPECT_FALSE(fs::exists(out / "frame_0011.png"));
    // Halfway the camera looks from behind (azimuth 180) and the plane stands at x >= 25.9 mm:
    // what is left of the sphere (it reaches 28.05 mm) is now on the image's left.
    const Image mid = readPng(out / "frame_0005.png");
    EXPECT_GT(lit(mid, 0, 16), 0u);
    EXPECT_EQ(0u, lit(mid, 16, 32));
}

TEST_F(TracksCli, ExportEncodesTheTrackedFrames) {
    const fs::path out = dir_ / "cut.mp4";
    const RunResult r =
        run("export " + quote(project()) + " -o " + quote(out) + " -q --preset ultrafast");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(out));
    EXPECT_NE(r.out.find("11 frames"), std::string::npos) << r.out;
}

TEST_F(TracksCli, BadKeysAreOneLineExitTwo) {
    const fs::path out = dir_ / "out";
    expectBadInput(
        run("tween " + quote(project(R"([{"time": 0}, {"time": 1.5}])")) + " -o " + quote(out)),
        "tracks.clipping[1].time");
    expectBadInput(
        run("tween " + quote(project(R"([{"time": 0.5}, {"time": 0.5}])")) + " -o " + quote(out)),
        "two keys at one time");
    expectBadInput(
        run("tween " +
            quote(project(R"([{"time": 0, "clipping": {"crop": [50, 60, 0, 20, 0, 40]}}])")) +
            " -o " + quote(out)),
        "outside the volume");
    EXPECT_FALSE(fs::exists(out / "frame_0000.png"));
}

}  // namespace
}  // namespace tfs::test
