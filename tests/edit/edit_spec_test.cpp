#include "tfs/edit/edit_spec.h"

#include <gtest/gtest.h>

#include "test_paths.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"

namespace tfs {
namespace {

class EditSpecTest : public ::testing::Test {
  protected:
    std::filesystem::path dir = test::scratchDir();
    void SetUp() override {
        const std::string tf =
            R"([{"Name":"a","ColorSpace":"RGB","RGBPoints":[0,1,1,1,10,1,1,1],"Points":[0,0,0.5,0,10,1,0.5,0]}])";
        writeFileAtomic(dir / "a.json", tf);
        writeFileAtomic(dir / "b.json", tf);
        Mask m(512, 512, 0);
        for (int y = 100; y < 200; ++y)
            for (int x = 50; x < 150; ++x) m.values[y * 512 + x] = 255;
        writePng(dir / "m512.png", m);
    }
    EditSpec parse(const std::string& ops, const std::string& extra = "") {
        return parseEditSpec(
            R"({"volume": "v.nhdr", "size": 256, "operations": [)" + ops + "]" + extra + "}", dir,
            "spec.json");
    }
    void expectError(const std::string& ops, const std::string& needle,
                     const std::string& extra = "") {
        try {
            parse(ops, extra);
            FAIL() << "expected InputError for " << ops;
        } catch (const InputError& e) {
            const std::string msg = e.what();
            EXPECT_EQ(msg.rfind("spec.json", 0) == 0 || msg.find(needle) != std::string::npos, true)
                << msg;
            EXPECT_NE(msg.find(needle), std::string::npos) << msg;
            EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
        }
    }
};

TEST_F(EditSpecTest, ReadsTheIssueFormWithRelativePaths) {
    const auto spec = parse(
        R"({"op":"fuse","sources":[{"tf":"a.json","vote":0.7,"rect":[10,20,30,40]},{"tf":"b.json","vote":0.3,"mask":"m512.png"}]},
           {"op":"blend","sources":[{"tf":"a.json","alpha":0.5},{"tf":"b.json","alpha":0.5}]},
           {"op":"delete","tf":"a.json","remove_rect":[0,0,100,100]})",
        R"(, "camera": {"azimuth": 30, "elevation": 15, "zoom": 1.5}, "ga": {"population": 20, "seed": 9})");
    EXPECT_EQ(spec.volume, dir / "v.nhdr");
    const auto& req = spec.request;
    ASSERT_EQ(req.operations.size(), 3u);
    EXPECT_EQ(req.operations[0].sources[0].weight, 0.7);
    EXPECT_EQ(req.operations[0].sources[0].mask->count(), 30u * 40u);
    // The 100 x 100 selection of the 512 px mask covers 50 x 50 pixels at 256.
    EXPECT_EQ(req.operations[0].sources[1].mask->count(), 50u * 50u);
    EXPECT_EQ(req.operations[1].op, EditOp::Blend);
    EXPECT_EQ(req.operations[2].op, EditOp::Delete);
    EXPECT_EQ(req.camera.azimuth, 30);
    EXPECT_EQ(req.optimizerSettings.population, 20);
    EXPECT_EQ(req.optimizerSettings.seed, 9u);
}

TEST_F(EditSpecTest, RejectsBadInputWithOneLineNamingTheProblem) {
    expectError(R"({"op":"fuse","sources":[{"tf":"a.json","vote":1.5}]})", "vote");
    expectError(
        R"({"op":"blend","sources":[{"tf":"a.json","alpha":-0.1},{"tf":"b.json","alpha":0.5}]})",
        "alpha");
    expectError(R"({"op":"smear","sources":[]})", "unknown op 'smear'");
    expectError(R"({"op":"fuse","sources":[{"tf":"missing.json"}]})", "missing.json");
    expectError(R"({"op":"fuse","sources":[{"tf":"a.json","vot":1}]})", "unknown key 'vot'");
    expectError(R"({"op":"delete","tf":"a.json"})", "remove_mask");
    expectError(R"({"op":"fuse","sources":[{"tf":"a.json","mask":"nope.png"}]})", "nope.png");
    expectError(R"({"op":"blend","sources":[{"tf":"a.json","alpha":0.5}]})", "two sources");
    expectError(R"({"op":"fuse","sources":[{"tf":"a.json"}]})", "tf_kind", R"(, "tf_kind": "2d")");
    EXPECT_THROW(parseEditSpec("{not json", dir, "spec.json"), InputError);
    // Found by the fuzzer: a number beyond double range is nlohmann's out_of_range, which
    // escaped as an uncaught exception.
    EXPECT_THROW(parseEditSpec("[" + std::string(400, '6') + "]", dir, "spec.json"), InputError);
    expectError(R"({"op":"fuse","sources":[{"tf":"a.json"}]})",
                "metric: expected a string, got a number", R"(, "metric": 5)");
    // Absurd settings that allocated gigabytes or wrapped around (issue 17) name their field.
    const std::string fuse = R"({"op":"fuse","sources":[{"tf":"a.json"}]})";
    expectError(fuse, "'population' must be a whole number in [2, 10000], got 1000000000.0",
                R"(, "ga": {"population": 1e9})");
    expectError(fuse, "'population'", R"(, "ga": {"population": 1e20})");
    expectError(fuse, "'linear_steps'", R"(, "linear_steps": 1e9)");
    expectError(fuse, "'linear_steps'", R"(, "linear_steps": -3)");
    expectError(fuse, "background", R"(, "background": [2, 0, 0])");
    expectError(fuse, "'threads'", R"(, "ga": {"threads": -5})");
}

// Issue 17: edit errors that named neither the spec nor the field (files it refers to, rects,
// GA rates, names checked by other modules) now read "spec.json: FIELD: problem".
TEST_F(EditSpecTest, EveryErrorNamesTheSpecAndTheFieldPath) {
    auto expectAt = [&](const std::string& ops, const std::string& prefix,
                        const std::string& extra = "") {
        try {
            parse(ops, extra);
            FAIL() << "expected InputError for " << ops << extra;
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("spec.json: " + prefix, 0), 0u) << e.what();
        }
    };
    const std::string fuse = R"({"op":"fuse","sources":[{"tf":"a.json"}]})";
    expectAt(R"({"op":"fuse","sources":[{"tf":"a.json"},{"tf":"missing.json"}]})",
             "operations[0].sources[1].tf: ");
    expectAt(R"({"op":"fuse","sources":[{"tf":"a.json","mask":"nope.png"}]})",
             "operations[0].sources[0].mask: ");
    expectAt(R"({"op":"fuse","sources":[{"tf":"a.json","rect":[0,0,-5,3]}]})",
             "operations[0].sources[0].rect: rectangle -5x3 is empty");
    expectAt(R"({"op":"delete","tf":"a.json","remove_rect":[300,300,10,10]})",
             "operations[0].remove_rect: rectangle [300, 300, 10, 10] lies outside");
    expectAt(R"({"op":"delete","tf":"a.json","keep_rect":[0,0,256,256]})",
             "operations[0]: the region to remove is empty");
    expectAt(R"({"op":"delete","tf":"missing.json","keep_rect":[0,0,9,9]})", "operations[0].tf: ");
    expectAt(fuse, "ga: 'crossover' must lie in [0, 1], got 2", R"(, "ga": {"crossover": 2})");
    expectAt(fuse, "ga: 'mutation' must lie in [0, 1], got -1", R"(, "ga": {"mutation": -1})");
    expectAt(fuse, "ga: 'seed' must be a whole number >= 0, got -1", R"(, "ga": {"seed": -1})");
    expectAt(fuse, "ga.optimizer: ", R"(, "ga": {"optimizer": "annealing"})");
    expectAt(fuse, "metric: ", R"(, "metric": "psnr")");
    expectAt(fuse, "threshold: ", R"(, "threshold": -1)");
    expectAt(fuse, "'samples_per_voxel' must lie in", R"(, "samples_per_voxel": 0)");
    expectAt(R"({"op":"fuse","sources":[{"tf":"a.json","vote":2}]})",
             "operations[0].sources[0]: 'vote' 2 lies outside [0, 1]");
}

}  // namespace
}  // namespace tfs

namespace tfs {
namespace {

TEST_F(EditSpecTest, CamerasTakeNamedViewsResolvedAgainstTheVolume) {
    EditSpec spec = parse(
        R"({"op":"fuse","sources":[{"tf":"a.json"},{"tf":"b.json","camera":{"view":"left"}}]},
           {"op":"delete","tf":"a.json","remove_rect":[0,0,10,10],"camera":{"view":"P","zoom":2}})",
        R"(, "camera": {"view": "anterior", "zoom": 1.4})");
    ASSERT_TRUE(spec.view);
    EXPECT_EQ(*spec.view, NamedView::Anterior);
    ASSERT_EQ(spec.sourceViews.size(), 2u);
    EXPECT_EQ(spec.sourceViews[0].operation, 0u);
    EXPECT_EQ(spec.sourceViews[0].source, 1u);
    EXPECT_EQ(spec.sourceViews[1].operation, 1u);
    EXPECT_EQ(spec.sourceViews[1].view, NamedView::Posterior);
    // A RAS volume, whose views differ from the identity frame's.
    Volume ras;
    ras.orientationKnown = true;
    ras.axes = {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};
    EXPECT_EQ(resolveNamedViews(spec, ras), "");
    const EditRequest& req = spec.request;
    Camera zoomed;
    zoomed.zoom = 1.4;
    const Camera front = viewCamera(ras, NamedView::Anterior, zoomed);
    EXPECT_DOUBLE_EQ(req.camera.azimuth, front.azimuth);
    EXPECT_DOUBLE_EQ(req.camera.elevation, front.elevation);
    EXPECT_DOUBLE_EQ(req.camera.roll, front.roll);
    EXPECT_EQ(req.camera.zoom, 1.4);
    EXPECT_FALSE(req.operations[0].sources[0].camera);  // none given: the target view
    const Camera left = viewCamera(ras, NamedView::Left);
    EXPECT_DOUBLE_EQ(req.operations[0].sources[1].camera->azimuth, left.azimuth);
    EXPECT_DOUBLE_EQ(req.operations[0].sources[1].camera->roll, left.roll);
    EXPECT_EQ(req.operations[1].sources[0].camera->zoom, 2);
    EXPECT_DOUBLE_EQ(req.operations[1].sources[0].camera->azimuth,
                     viewCamera(ras, NamedView::Posterior).azimuth);
    // Without a patient frame: the notice.
    EditSpec plain = parse(R"({"op":"fuse","sources":[{"tf":"a.json"}]})",
                           R"(, "camera": {"view": "superior"})");
    Volume unknown;
    unknown.source = "v.nhdr";
    EXPECT_NE(resolveNamedViews(plain, unknown).find("no patient orientation"), std::string::npos);
}

TEST_F(EditSpecTest, AnUnknownViewNamesTheFieldPath) {
    expectError(
        R"({"op":"fuse","sources":[{"tf":"a.json"},{"tf":"b.json","camera":{"view":"top"}}]})",
        "spec.json: operations[0].sources[1].camera.view: unknown view 'top'");
    expectError(R"({"op":"fuse","sources":[{"tf":"a.json"}]})",
                "spec.json: camera.view: unknown view 'frontal'",
                R"(, "camera": {"view": "frontal"})");
    expectError(R"({"op":"fuse","sources":[{"tf":"a.json"}]})", "camera.view: must be a view name",
                R"(, "camera": {"view": 3})");
}

}  // namespace
}  // namespace tfs
