// Named views in a version-2 project's camera track and in edit specs: resolved against the
// volume's patient frame, the same camera as `render --view`; an unknown name is one line naming
// the field.
#include "cli_harness.h"

namespace tfs::test {
namespace {

class NamedViewCli : public CliTest {};

TEST_F(NamedViewCli, ACameraTrackKeyWithAViewRendersAsViewDoes) {
    const fs::path volume = writeOrientedBall(dir_);
    const fs::path tf = this->tf("interior.json", kInteriorTf);
    auto project = [&](const std::string& view) {
        writeText(dir_ / "project.json", R"({"version": 2, "volume": "ball.nhdr",
            "size": [64, 48], "fps": 10, "tracks": {
            "tf": [{"time": 0, "tf": "interior.json", "method": "linear"},
                   {"time": 0.3, "tf": "interior.json"}],
            "camera": [{"time": 0, "camera": {"view": ")" +
                                             view + R"(", "zoom": 1.2}}]}})");
        return dir_ / "project.json";
    };
    RunResult r = run("export " + quote(project("left")) + " -q --codec png --no-cache -o " +
                      quote(dir_ / "frames"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const fs::path png = dir_ / "left.png";
    r = run("render " + quote(volume) + " --tf " + quote(tf) +
            " --view left --zoom 1.2 --size 64x48 -o " + quote(png));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Image viaTrack = readPng(dir_ / "frames" / "frame_00000.png");
    EXPECT_EQ(viaTrack.rgb, readPng(png).rgb);
    // And not merely any view: the anterior one differs.
    r = run("render " + quote(volume) + " --tf " + quote(tf) +
            " --view anterior --zoom 1.2 --size 64x48 -o " + quote(dir_ / "front.png"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(viaTrack.rgb, readPng(dir_ / "front.png").rgb);

    const fs::path mp4 = dir_ / "bad.mp4";
    expectBadInput(run("export " + quote(project("lateral")) + " -q -o " + quote(mp4)),
                   "tracks.camera[0].camera.view: unknown view 'lateral'", mp4);
}

TEST_F(NamedViewCli, AnEditSpecCameraWithAViewRendersAsViewDoes) {
    const fs::path volume = writeOrientedBall(dir_);
    tf("interior.json", kInteriorTf);
    tf("edge.json", kEdgeTf);
    auto spec = [&](const std::string& view) {
        writeText(dir_ / "spec.json", R"({"volume": "ball.nhdr", "size": 32,
            "camera": {"view": ")" + view +
                                          R"("},
            "operations": [{"op": "fuse", "sources": [{"tf": "interior.json"},
                                                      {"tf": "edge.json"}]}],
            "ga": {"population": 4, "max_generations": 1, "seed": 1}})");
        return dir_ / "spec.json";
    };
    RunResult r =
        run("edit " + quote(spec("left")) + " -o " + quote(dir_ / "edit") + " --final-size 32 -q");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // The edit's first source at the edit size from the spec's camera (through the edit's ray
    // cache: equal within its tolerance).
    auto rendered = [&](const std::string& view) {
        const fs::path png = dir_ / (view + ".png");
        const RunResult rr =
            run("render " + quote(volume) + " --tf " + quote(dir_ / "interior.json") + " --view " +
                view + " --size 32 -o " + quote(png));
        EXPECT_EQ(rr.exitCode, 0) << rr.err;
        return readPng(png);
    };
    const Image source = readPng(dir_ / "edit" / "source0.png");
    EXPECT_LE(compareImages(source, rendered("left")).maxAbs, 4);
    // Not merely any view: the default camera (from superior) and the anterior one differ.
    EXPECT_GT(compareImages(source, rendered("superior")).meanAbs, 1.0);
    EXPECT_GT(compareImages(source, rendered("anterior")).meanAbs, 1.0);
    expectBadInput(run("edit " + quote(spec("cranial")) + " -o " + quote(dir_ / "edit2") + " -q"),
                   "camera.view: unknown view 'cranial'");
    EXPECT_FALSE(fs::exists(dir_ / "edit2"));
}

}  // namespace
}  // namespace tfs::test
