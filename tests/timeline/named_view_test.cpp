#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tfs/core/error.h"
#include "tfs/timeline/project.h"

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

}  // namespace
}  // namespace tfs::timeline
