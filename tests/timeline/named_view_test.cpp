#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tfs/core/error.h"
#include "tfs/timeline/project.h"
#include "tfs/timeline/tracks.h"

namespace tfs::timeline {
namespace {

const char* kTf = R"({"RGBPoints": [0, 1, 1, 1, 1, 1, 1, 1], "Points": [0, 0, 1, 1]})";

std::string project(const std::string& camera, const std::string& keyCamera) {
    return std::string(R"({"volume": "v.nrrd", "camera": )") + camera +
           R"(, "keyframes": [{"tf": )" + kTf + R"(}, {"tf": )" + kTf + R"(, "camera": )" +
           keyCamera + R"(}], "segments": [{"method": "linear"}]})";
}

TEST(NamedViews, ProjectCamerasTakeANamedViewResolvedAgainstTheVolume) {
    Animation a = parseProject(project(R"({"view": "anterior", "zoom": 1.5})", R"({"view": "L"})"),
                               "/tmp", "p.json");
    ASSERT_TRUE(a.view.has_value());
    EXPECT_EQ(*a.view, NamedView::Anterior);
    ASSERT_TRUE(a.keyframes[1].view.has_value());
    EXPECT_EQ(*a.keyframes[1].view, NamedView::Left);
    // A RAS volume: the anterior view differs from the identity frame's.
    Volume ras;
    ras.orientationKnown = true;
    ras.axes = {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};
    EXPECT_EQ(resolveNamedViews(a, ras), "");
    const Camera front = viewCamera(ras, NamedView::Anterior);
    EXPECT_DOUBLE_EQ(a.camera.azimuth, front.azimuth);
    EXPECT_DOUBLE_EQ(a.camera.elevation, front.elevation);
    EXPECT_DOUBLE_EQ(a.camera.roll, front.roll);
    EXPECT_EQ(a.camera.zoom, 1.5);
    EXPECT_DOUBLE_EQ(a.keyframes[1].camera->azimuth, viewCamera(ras, NamedView::Left).azimuth);
    // Written back as the view, not as the angles of one volume.
    const auto j = nlohmann::json::parse(serializeProject(a, "/tmp"));
    EXPECT_EQ(j["camera"]["view"], "anterior");
    EXPECT_EQ(j["camera"]["zoom"], 1.5);
    EXPECT_EQ(j["tracks"]["tf"][1]["camera"]["view"], "left");  // version 2: keys on the TF track
    // Without a frame the views fall back to the volume axes, said so.
    Animation b =
        parseProject(project(R"({"view": "superior"})", R"({"zoom": 2})"), "/tmp", "p.json");
    Volume plain;
    plain.source = "v.nrrd";
    EXPECT_NE(resolveNamedViews(b, plain).find("no patient orientation"), std::string::npos);
}

TEST(NamedViews, UnknownViewNamesTheField) {
    try {
        (void)parseProject(project("{}", R"({"view": "front"})"), "/tmp", "p.json");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(
            std::string(e.what()).find("p.json: keyframes[1].camera.view: unknown view 'front'"),
            std::string::npos)
            << e.what();
    }
}

// A version-2 project whose camera track is `keys` (JSON array text).
std::string trackProject(const std::string& keys) {
    return std::string(R"({"version": 2, "volume": "v.nrrd", "fps": 10, "tracks": {"tf": [
        {"time": 0, "tf": )") +
           kTf + R"(, "method": "linear"}, {"time": 2, "tf": )" + kTf + R"(}], "camera": )" + keys +
           "}}";
}

TEST(NamedViews, CameraTrackKeysTakeANamedViewAndTheKeysContinuingThem) {
    Animation a = parseProject(trackProject(R"([
        {"time": 0, "camera": {"view": "anterior", "zoom": 1.3},
         "turntable": {"axis": [0, 0, 1], "degrees": 90}},
        {"time": 1},
        {"time": 2, "camera": {"view": "superior"}}])"),
                               "/tmp", "p.json");
    ASSERT_EQ(a.tracks.camera.size(), 3u);
    ASSERT_TRUE(a.tracks.camera[0].view);
    EXPECT_EQ(*a.tracks.camera[0].view, NamedView::Anterior);
    EXPECT_TRUE(a.tracks.camera[1].continues);
    Volume ras;
    ras.orientationKnown = true;
    ras.axes = {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};
    EXPECT_EQ(resolveNamedViews(a, ras), "");
    Camera base;
    base.zoom = 1.3;
    const Camera front = viewCamera(ras, NamedView::Anterior, base);
    const Camera& k0 = a.tracks.camera[0].camera;
    EXPECT_DOUBLE_EQ(k0.azimuth, front.azimuth);
    EXPECT_DOUBLE_EQ(k0.elevation, front.elevation);
    EXPECT_DOUBLE_EQ(k0.roll, front.roll);
    EXPECT_EQ(k0.zoom, 1.3);
    // The key after the turntable is the resolved view turned by 90 degrees, not the unresolved
    // angles turned.
    const Camera turned = rotateCamera(front, {0, 0, 1}, 90);
    const Camera& k1 = a.tracks.camera[1].camera;
    EXPECT_NEAR(k1.azimuth, turned.azimuth, 1e-9);
    EXPECT_NEAR(k1.elevation, turned.elevation, 1e-9);
    EXPECT_NEAR(k1.roll, turned.roll, 1e-9);
    const Camera top = viewCamera(ras, NamedView::Superior);
    EXPECT_DOUBLE_EQ(a.tracks.camera[2].camera.elevation, top.elevation);
    EXPECT_DOUBLE_EQ(a.tracks.camera[2].camera.roll, top.roll);
    // Written back as views.
    const auto j = nlohmann::json::parse(serializeProject(a, "/tmp"));
    EXPECT_EQ(j["tracks"]["camera"][0]["camera"]["view"], "anterior");
    EXPECT_EQ(j["tracks"]["camera"][0]["camera"]["zoom"], 1.3);
    EXPECT_EQ(j["tracks"]["camera"][2]["camera"]["view"], "superior");
    // Without a frame: the notice, once.
    Animation b = parseProject(trackProject(R"([{"time": 0, "camera": {"view": "left"}}])"), "/tmp",
                               "p.json");
    Volume plain;
    plain.source = "v.nrrd";
    EXPECT_NE(resolveNamedViews(b, plain).find("v.nrrd: no patient orientation"),
              std::string::npos);
}

TEST(NamedViews, UnknownViewInTheCameraTrackNamesTheField) {
    try {
        (void)parseProject(trackProject(R"([{"time": 0}, {"time": 1, "camera": {"view": "up"}}])"),
                           "/tmp", "p.json");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(
            std::string(e.what()).find("p.json: tracks.camera[1].camera.view: unknown view 'up'"),
            std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace tfs::timeline
