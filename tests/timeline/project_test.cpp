// The project file: round trip, relative paths, versioning and one-line errors naming the field.
#include "tfs/timeline/project.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_paths.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/tf/tf_io.h"

namespace tfs::timeline {
namespace {

TransferFunction1D band(double lo, double hi) {
    TransferFunction1D tf;
    tf.color = {{lo, {1, 0.5f, 0.25f}}, {hi, {1, 0.5f, 0.25f}}};
    tf.opacity = {{lo, 0.0}, {lo + 50, 0.9}, {hi - 50, 0.9}, {hi, 0.0}};
    return tf;
}

class ProjectTest : public ::testing::Test {
  protected:
    std::filesystem::path dir = test::scratchDir();
    void SetUp() override {
        std::filesystem::create_directories(dir / "tf");
        saveTransferFunction(dir / "tf" / "a.json", band(300, 900));
        saveTransferFunction(dir / "tf" / "b.json", band(1100, 1700));
    }
    std::string text(const std::string& extra = "", const std::string& frames = "10",
                     const std::string& version = "1") const {
        return R"({ "version": )" + version + R"(, "volume": "data/ct.nhdr",
          "camera": {"azimuth": 30, "elevation": 15, "zoom": 1.5}, "size": [96, 64], "fps": 24,
          "keyframes": [ {"tf": "tf/a.json", "hold": 1.0, "role": "context"},
                         {"tf": "tf/b.json", "hold": 0.5, "role": "focus", "label": "bone"},
                         {"tf": "tf/a.json"} ],
          "segments": [ {"method": "similarity", "frames": )" +
               frames + R"(}, {"method": "linear", "frames": 4, "easing": "smoothstep"} ])" +
               extra + "}";
    }
    std::string error(const std::string& json) const {
        try {
            parseProject(json, dir, "p.json");
        } catch (const InputError& e) {
            return e.what();
        }
        return "no error";
    }
};

TEST_F(ProjectTest, ReadsTheIssueFormAndRoundTrips) {
    const Animation a = parseProject(text(R"(, "lod": [{"merge": [0, 1], "votes": [0.3, 0.7]}],
                "fisheye": {"focus": 1, "distortion": 2.5})"),
                                     dir, "p.json");
    EXPECT_EQ(a.volume, dir / "data" / "ct.nhdr");
    EXPECT_EQ(a.width, 96);
    EXPECT_EQ(a.height, 64);
    EXPECT_DOUBLE_EQ(a.fps, 24);
    EXPECT_DOUBLE_EQ(a.camera.zoom, 1.5);
    ASSERT_EQ(a.keyframes.size(), 3u);
    EXPECT_EQ(a.keyframes[1].role, Role::Focus);
    EXPECT_EQ(a.keyframes[1].label, "bone");
    EXPECT_EQ(a.keyframes[0].label, "a");
    EXPECT_EQ(a.segments[1].method, TweenMethod::Linear);
    EXPECT_EQ(a.segments[1].easing, Easing::Smoothstep);
    ASSERT_EQ(a.lod.size(), 1u);
    EXPECT_DOUBLE_EQ(a.lod[0].votes[1], 0.7);
    ASSERT_TRUE(a.fisheye);
    EXPECT_EQ(a.fisheye->focus, 1);

    Animation b = a;
    b.keyframes[2].tfPath.clear();  // written inline
    saveProject(dir / "copy.json", b);
    const Animation c = loadProject(dir / "copy.json");
    EXPECT_EQ(c.volume, a.volume);
    EXPECT_EQ(c.keyframes[0].tfPath, a.keyframes[0].tfPath);
    EXPECT_TRUE(c.keyframes[2].tfPath.empty());
    EXPECT_EQ(serializeTransferFunction(c.keyframes[2].tf),
              serializeTransferFunction(a.keyframes[2].tf));
    EXPECT_EQ(serializeProject(c, dir), serializeProject(b, dir));
    EXPECT_NE(readFile(dir / "copy.json").find("\"tf/a.json\""), std::string::npos);
}

TEST_F(ProjectTest, APannedCameraRoundTripsAndABadPanIsRefused) {
    Animation a = parseProject(text(), dir, "p.json");
    EXPECT_EQ(a.camera.panX, 0.0);
    EXPECT_EQ(serializeProject(a, dir).find("pan"), std::string::npos);  // unpanned: no key
    a.camera.panX = 0.25;
    a.camera.panY = -0.5;
    saveProject(dir / "panned.json", a);
    const Animation b = loadProject(dir / "panned.json");
    EXPECT_EQ(b.camera.panX, 0.25);
    EXPECT_EQ(b.camera.panY, -0.5);
    std::string bad = text();
    bad.replace(bad.find(R"("zoom": 1.5})"), 12, R"("zoom": 1.5, "pan": [1]})");
    EXPECT_NE(error(bad).find("camera.pan"), std::string::npos) << error(bad);
}

TEST(TweenMethods, NamesRoundTripAndAnUnknownOneListsThem) {
    EXPECT_STREQ(toString(TweenMethod::OptimalTransport), "ot");
    for (TweenMethod m :
         {TweenMethod::Linear, TweenMethod::OptimalTransport, TweenMethod::Similarity})
        EXPECT_EQ(parseMethod(toString(m), "method"), m);
    try {
        parseMethod("cubic", "p.json: segments[0].method");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("expected linear, ot or similarity"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(ProjectTest, BadInputIsAOneLineErrorNamingTheField) {
    EXPECT_NE(error(text(R"(, "lod": [{"merge": [1, 3], "votes": [0.5, 0.5]}])"))
                  .find("lod[0].merge: keyframe index 3 out of range"),
              std::string::npos);
    EXPECT_NE(error(text(R"(, "fisheye": {"focus": 5})")).find("fisheye.focus"), std::string::npos);
    EXPECT_NE(error(text("", "0")).find("segments[0].frames: must lie in [1, 1000]"),
              std::string::npos);
    // Values that ran for ever or filled the disk (issue 17), and a fraction read as a whole.
    for (const char* frames : {"1e9", "1000000000", "1.5"})
        EXPECT_NE(error(text("", frames)).find("segments[0].frames"), std::string::npos) << frames;
    auto withFps = [&](const std::string& fps) {
        std::string t = text();
        t.replace(t.find("\"fps\": 24"), 9, "\"fps\": " + fps);
        return t;
    };
    for (const char* fps : {"1e9", "1e-300", "0"})
        EXPECT_NE(error(withFps(fps)).find("fps: must lie in [1, 240]"), std::string::npos) << fps;
    EXPECT_NE(error(text("", "10", "3")).find("made by a newer tfstudio"), std::string::npos);
    // A value of the wrong type names its field the way the docs write it (issue 17).
    EXPECT_EQ(error(withFps("\"fast\"")), "p.json: fps: expected a number, got a string");
    std::string badEasing = text();
    badEasing.replace(badEasing.find("\"smoothstep\""), 12, "7");
    EXPECT_EQ(error(badEasing), "p.json: segments[1].easing: expected a string, got a number");
    // Read as something else without a word before (issue 17).
    for (const char* version : {"-1", "0", "1e20", "1.5"})
        EXPECT_NE(error(text("", "10", version)).find("version"), std::string::npos) << version;
    EXPECT_NE(
        error(text(R"(, "fisheye": {"focus": 1.5})")).find("fisheye.focus: must be a keyframe"),
        std::string::npos);
    EXPECT_NE(error(text(R"(, "lod": [{"merge": [0.5, 1]}])")).find("lod[0].merge"),
              std::string::npos);
    // A size no int holds (found by fuzz_project: the conversion itself was undefined), a huge
    // whole number that would wrap into range, and a fraction.
    for (const char* size : {"[2e49, 64]", "[96, 4294967360]", "96.5"}) {
        std::string t = text();
        t.replace(t.find("[96, 64]"), 8, size);
        EXPECT_NE(error(t).find("size"), std::string::npos) << size;
    }
    std::string fisheyeCamera = text();
    fisheyeCamera.replace(fisheyeCamera.find("\"zoom\": 1.5"), 11,
                          "\"zoom\": 1.5, \"projection\": \"fisheye\"");
    EXPECT_NE(error(fisheyeCamera).find("camera.projection: 'fisheye'"), std::string::npos);
    std::filesystem::remove(dir / "tf" / "b.json");
    const std::string missing = error(text());
    EXPECT_NE(missing.find("p.json: keyframes[1].tf"), std::string::npos) << missing;
    EXPECT_NE(missing.find("not found"), std::string::npos) << missing;
    EXPECT_EQ(missing.find('\n'), std::string::npos);
    EXPECT_NE(error("{").find("not valid JSON"), std::string::npos);
    EXPECT_THROW(loadProject(dir / "absent.json"), InputError);
}

}  // namespace
}  // namespace tfs::timeline
