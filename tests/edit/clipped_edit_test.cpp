// Clipping is part of the view of an edit: sources, candidates and the result are rendered
// clipped, so the edit is scored on the clipped image; specs carry it as "clipping".
#include <gtest/gtest.h>

#include "phantoms.h"
#include "test_paths.h"
#include "tfs/core/atomic_file.h"
#include "tfs/core/error.h"
#include "tfs/edit/edit.h"
#include "tfs/edit/edit_spec.h"

namespace tfs {
namespace {

TransferFunction1D band(double lo, double hi, Rgb rgb) {
    TransferFunction1D tf;
    tf.color = {{lo, rgb}, {hi, rgb}};
    tf.opacity = {{lo, 0.0}, {lo + 50, 0.9}, {hi - 50, 0.9}, {hi, 0.0}};
    return tf;
}

std::size_t litLeftHalf(const Image& img) {
    std::size_t n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width / 2; ++x) {
            const auto* p = img.pixel(x, y);
            n += p[0] || p[1] || p[2];
        }
    return n;
}

TEST(ClippedEdit, SourcesAndResultAreRenderedClipped) {
    // The 64^3 phantom (centre 31.5 mm) cut by x >= 31.5: the left half of every image the
    // edit renders is background, and the fuse still finds both materials in the kept half.
    const PreparedVolume volume(test::sphereRows(64));
    EditRequest r;
    r.render.width = r.render.height = 96;
    r.render.clipping.planes.push_back(makePlane({1, 0, 0}, 31.5, "test"));
    r.optimizerSettings.seed = 7;
    r.optimizerSettings.maxGenerations = 20;
    EditSource a, b;
    a.label = "A";
    a.tf = band(300, 900, {1.0f, 0.6f, 0.4f});
    b.label = "B";
    b.tf = band(1100, 1700, {0.7f, 0.8f, 1.0f});
    r.operations.push_back({EditOp::Fuse, {a, b}});
    const EditResult res = runEdit(volume, r);
    ASSERT_EQ(2u, res.sourceImages.size());
    for (const Image& s : res.sourceImages) EXPECT_EQ(0u, litLeftHalf(s));
    EXPECT_EQ(0u, litLeftHalf(res.image));
    for (const auto& t : res.terms) EXPECT_GE(t.similarity, 0.8);
}

TEST(ClippedEdit, SpecsCarryClippingAndRefuseBadOnes) {
    const auto dir = test::scratchDir();
    writeFileAtomic(
        dir / "a.json",
        R"([{"Name":"a","RGBPoints":[0,1,1,1,10,1,1,1],"Points":[0,0,0.5,0,10,1,0.5,0]}])");
    auto spec = [&](const std::string& clipping) {
        return R"({"volume": "v.nhdr", "size": 64, "clipping": )" + clipping +
               R"(, "operations": [{"op": "blend", "sources": [{"tf": "a.json", "alpha": 0.5},
                  {"tf": "a.json", "alpha": 0.5}]}]})";
    };
    const EditSpec s = parseEditSpec(
        spec(R"({"crop": [0, 10, 0, 20, 0, 30], "planes": [[0, 0, 2, 4]], "cap": true})"), dir,
        "spec.json");
    const Clipping& c = s.request.render.clipping;
    ASSERT_TRUE(c.box);
    EXPECT_DOUBLE_EQ(20.0, c.box->bounds[3]);
    ASSERT_EQ(1u, c.planes.size());
    EXPECT_DOUBLE_EQ(1.0, c.planes[0].normal[2]);
    EXPECT_DOUBLE_EQ(2.0, c.planes[0].d);
    EXPECT_TRUE(c.cap);
    for (const char* bad :
         {R"({"planes": [[0, 0, 0, 1]]})", R"({"crop": [5, 1, 0, 1, 0, 1]})",
          R"({"planes": [[0, 0, 1]]})", R"({"box": [0, 1, 0, 1, 0, 1]})", R"({"cap": 1})"}) {
        try {
            parseEditSpec(spec(bad), dir, "spec.json");
            ADD_FAILURE() << "no error for " << bad;
        } catch (const InputError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find("spec.json: clipping"), std::string::npos) << m;
            EXPECT_EQ(m.find('\n'), std::string::npos) << m;
        }
    }
}

}  // namespace
}  // namespace tfs
