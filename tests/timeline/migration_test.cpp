// Project version 2: the tracks in the file, and every version-1 sample migrated: it opens,
// saves as version 2, reopens with the same keyframes, segments and timing, and renders the
// same frames.
#include <gtest/gtest.h>

#include "test_paths.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/io/volume_io.h"
#include "tfs/tf/tf_io.h"
#include "tfs/timeline/durations.h"
#include "tfs/timeline/project.h"
#include "tfs/timeline/tween.h"

namespace tfs::timeline {
namespace {

namespace fs = std::filesystem;

TEST(Migration, EveryVersionOneSampleRendersTheSameFramesAsVersionTwo) {
    const fs::path projects = test::sourceDir() / "samples" / "projects";
    const fs::path out = test::scratchDir();
    int migrated = 0;
    std::optional<PreparedVolume> volume;
    fs::path volumePath;
    for (const auto& entry : fs::directory_iterator(projects)) {
        if (entry.path().extension() != ".json") continue;
        if (readFile(entry.path()).find("\"version\": 1") == std::string::npos) continue;
        SCOPED_TRACE(entry.path().filename().string());
        const Animation v1 = loadProject(entry.path());
        if (!fs::exists(v1.volume)) GTEST_SKIP() << "no sample data (./tfs.sh samples)";
        const fs::path copy = out / entry.path().filename();
        saveProject(copy, v1);
        EXPECT_NE(readFile(copy).find("\"version\": 2"), std::string::npos);
        const Animation v2 = loadProject(copy);
        ASSERT_EQ(v1.keyframes.size(), v2.keyframes.size());
        ASSERT_EQ(v1.segments.size(), v2.segments.size());
        for (std::size_t s = 0; s < v1.segments.size(); ++s) {
            EXPECT_EQ(v1.segments[s].frames, v2.segments[s].frames);
            EXPECT_EQ(v1.segments[s].method, v2.segments[s].method);
            EXPECT_EQ(v1.segments[s].easing, v2.segments[s].easing);
        }
        for (std::size_t k = 0; k < v1.keyframes.size(); ++k) {
            EXPECT_EQ(v1.keyframes[k].hold, v2.keyframes[k].hold);
            EXPECT_EQ(v1.keyframes[k].label, v2.keyframes[k].label);
            EXPECT_EQ(v1.keyframes[k].camera.has_value(), v2.keyframes[k].camera.has_value());
            EXPECT_EQ(serializeTransferFunction(v1.keyframes[k].tf),
                      serializeTransferFunction(v2.keyframes[k].tf));
        }
        EXPECT_EQ(v1.fisheye.has_value(), v2.fisheye.has_value());
        EXPECT_EQ(v1.volume, v2.volume);
        const std::vector<double> t1 = keyTimes(v1), t2 = keyTimes(v2);
        for (std::size_t k = 0; k < t1.size(); ++k) EXPECT_NEAR(t1[k], t2[k], 1e-12);

        // The frames, linear (no search), at a small size.
        if (!volume || volumePath != v1.volume) {
            volume.emplace(loadVolume(v1.volume));
            volumePath = v1.volume;
        }
        Animation a = v1, b = v2;
        a.width = a.height = b.width = b.height = 48;
        SequenceOptions o;
        o.method = TweenMethod::Linear;
        const Sequence s1 = tweenAnimation(*volume, a, o), s2 = tweenAnimation(*volume, b, o);
        ASSERT_EQ(s1.frames.size(), s2.frames.size());
        for (std::size_t j = 0; j < s1.frames.size(); ++j) {
            EXPECT_EQ(0, compareImages(s1.frames[j].image, s2.frames[j].image).maxAbs) << j;
            EXPECT_NEAR(s1.frames[j].time, s2.frames[j].time, 1e-12) << j;
        }
        const auto d1 = frameDurations(a, s1), d2 = frameDurations(b, s2);
        ASSERT_EQ(d1.size(), d2.size());
        for (std::size_t j = 0; j < d1.size(); ++j) EXPECT_NEAR(d1[j], d2[j], 1e-12) << j;
        ++migrated;
    }
    EXPECT_GE(migrated, 2);
}

class VersionTwo : public ::testing::Test {
  protected:
    fs::path dir = test::scratchDir();
    void SetUp() override {
        TransferFunction1D tf;
        tf.color = {{0, {1, 1, 1}}, {1000, {1, 1, 1}}};
        tf.opacity = {{0, 0.0}, {1000, 0.5}};
        saveTransferFunction(dir / "a.json", tf);
    }
    // A TF track 0 -> 2 s at 10 fps (a hold of 0.5 s on the first key), and `tracks` beside it.
    std::string text(const std::string& tracks, const std::string& secondTime = "2") const {
        return R"({"version": 2, "volume": "v.nhdr", "fps": 10, "size": 32,
          "camera": {"azimuth": 30},
          "tracks": {"tf": [{"time": 0, "tf": "a.json", "hold": 0.5, "method": "linear",
                             "easing": "smoothstep", "label": "one"},
                            {"time": )" +
               secondTime + R"(, "tf": "a.json", "label": "two"}])" + tracks + "}}";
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

TEST_F(VersionTwo, ReadsTracksAndRoundTrips) {
    const Animation a = parseProject(text(R"(,
        "camera": [{"time": 0, "turntable": {"axis": [0, 0, 2], "degrees": 90}}, {"time": 2}],
        "clipping": [{"time": 0, "clipping": {"planes": [[1, 0, 0, 0]], "cap": true}},
                     {"time": 2, "clipping": {"planes": [[0, 2, 0, 40]]}, "easing": "ease-in"}],
        "captions": [{"time": 0.5, "duration": 1, "text": "cut"}])"),
                                     dir, "p.json");
    ASSERT_EQ(2u, a.segments.size() + 1);
    EXPECT_EQ(15, a.segments[0].frames);  // (2 - 0 - 0.5) s at 10 fps
    EXPECT_EQ(TweenMethod::Linear, a.segments[0].method);
    EXPECT_EQ(Easing::Smoothstep, a.segments[0].easing);
    ASSERT_EQ(2u, a.tracks.camera.size());
    ASSERT_TRUE(a.tracks.camera[0].turntable);
    EXPECT_NEAR(1.0, a.tracks.camera[0].turntable->axis[2], 1e-12);
    EXPECT_DOUBLE_EQ(30.0, a.tracks.camera[0].camera.azimuth);  // the animation's camera
    // The key after a turntable without a camera is the turned camera.
    const CameraFrame end = makeFrame(a.tracks.camera[1].camera, {0, 0, 0}, 1);
    const CameraFrame expected = makeFrame(rotateCamera(a.camera, {0, 0, 1}, 90), {0, 0, 0}, 1);
    for (int q = 0; q < 3; ++q) EXPECT_NEAR(expected.direction[q], end.direction[q], 1e-9);
    ASSERT_EQ(2u, a.tracks.clipping.size());
    EXPECT_TRUE(a.tracks.clipping[0].clipping.cap);
    EXPECT_NEAR(20.0, a.tracks.clipping[1].clipping.planes[0].d, 1e-12);  // normalised
    EXPECT_EQ(Easing::EaseIn, a.tracks.clipping[1].easing);
    ASSERT_EQ(1u, a.tracks.captions.size());
    EXPECT_EQ("cut", a.tracks.captions[0].text);

    const std::string once = serializeProject(a, dir);
    const Animation b = parseProject(once, dir, "copy.json");
    EXPECT_EQ(once, serializeProject(b, dir));
    EXPECT_EQ(15, b.segments[0].frames);
}

TEST_F(VersionTwo, BadKeysAreOneLineErrorsNamingTheTrack) {
    EXPECT_NE(error(text(R"(, "camera": [{"time": 0}, {"time": 3}])"))
                  .find("tracks.camera[1].time: 3 s lies outside the animation"),
              std::string::npos)
        << error(text(R"(, "camera": [{"time": 0}, {"time": 3}])"));
    EXPECT_NE(error(text(R"(, "clipping": [{"time": 1}, {"time": 1}])"))
                  .find("tracks.clipping[1].time: two keys at one time on one track"),
              std::string::npos);
    EXPECT_NE(error(text("", "0")).find("tracks.tf[1].time: two keys at one time"),
              std::string::npos);
    EXPECT_NE(error(text("", "0.52")).find("less than one frame"), std::string::npos);
    EXPECT_NE(error(text(R"(, "clipping": [{"time": 0, "clipping": {"planes": [[0, 0, 0, 1]]}}])"))
                  .find("plane normal must not be zero"),
              std::string::npos);
    EXPECT_NE(
        error(text(R"(, "clipping": [{"time": 0, "clipping": {"crop": [5, 1, 0, 1, 0, 1]}}])"))
            .find("inverted"),
        std::string::npos);
    EXPECT_NE(error(text(R"(, "camera": [{"time": 0, "turntable": {"axis": [0, 0, 0]}}])"))
                  .find("tracks.camera[0].turntable.axis"),
              std::string::npos);
    EXPECT_NE(error(text(R"(, "lights": [])")).find("unknown track 'lights'"), std::string::npos);
    for (const std::string& e :
         {error(text(R"(, "camera": [{"time": -1}])")), error(text("", "1e9"))})
        EXPECT_EQ(std::string::npos, e.find('\n')) << e;
}

}  // namespace
}  // namespace tfs::timeline
